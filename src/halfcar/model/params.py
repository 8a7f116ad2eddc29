"""Parameters of the vehicle, the road, the bump and the LQR weights.

Values come from YAML files (``data/paper/*.yaml`` for the paper's car) and are
checked against the JSON schemas shipped with the package, so the library API
and the Snakemake pipeline refuse the same bad inputs with the same message:
``<file>: <key> = <value>: <what is allowed>``. Besides the schemas' types and
bounds, every number must be finite, a key may not be written twice in a file,
and a number YAML read as text (``1e-4``) is pointed out as such.
"""

from __future__ import annotations

import difflib
import json
import math
import numbers
from dataclasses import asdict, dataclass, field
from functools import lru_cache
from importlib import resources
from pathlib import Path
from typing import Any, Iterable, Mapping

import yaml


class InputError(ValueError):
    """Bad input: the message, ``<source>: <key> = <value>: <allowed>``, names the source, the key and the value.

    Parameters
    ----------
    source : str
        Where the value comes from: a file's path, a command-line option, a function's argument.
    key : str
        The key (``m``, ``monte_carlo.dt``, ``row 3 (sa_ic).plant``).
    value : object
        The value refused.
    allowed : str
        What would be allowed, and why.
    """

    def __init__(self, source: str, key: str, value: Any, allowed: str):
        self.source, self.key, self.value, self.allowed = str(source), key, value, allowed
        super().__init__(f"{source}: {key} = {value!r}: {allowed}")


class ComputationError(RuntimeError):
    """A car, road or weights the computation cannot handle, found while computing (no stabilising LQR design,
    an unbounded spectrum): bad input, not a bug, but one no schema can catch."""


def did_you_mean(word: Any, choices: Iterable[Any]) -> str:
    """`` did you mean 'kt2'?`` for the choice closest to a misspelt ``word`` (difflib), or ``""`` if none is close."""
    names = {str(c): c for c in choices}
    close = difflib.get_close_matches(str(word), list(names), n=1, cutoff=0.6)
    return f" did you mean {names[close[0]]!r}?" if close else ""


def unknown_key(key: Any, allowed: Iterable[Any], what: str = "key") -> str:
    """The 'what is allowed' text for an unknown ``key``: the closest allowed key first, then all of them."""
    allowed = sorted(allowed, key=str)
    hint = did_you_mean(key, allowed)
    return f"unknown {what};{hint} allowed {what}s are {allowed}" if hint else f"unknown {what}; allowed {what}s are {allowed}"


@lru_cache(maxsize=None)
def schema(kind: str) -> dict:
    """The JSON schema of a data file kind (``vehicle``, ``road``, ``bump``, ``weights``)."""
    text = resources.files("halfcar.model").joinpath("schemas", f"{kind}.schema.json").read_text()
    return json.loads(text)


def is_number(value: Any) -> bool:
    """A real number (Python or NumPy), not a bool: what the schemas call ``number``."""
    return isinstance(value, numbers.Real) and not isinstance(value, bool)


def _looks_numeric(value: Any) -> bool:
    if not isinstance(value, str):
        return False
    try:
        float(value)
    except ValueError:
        return False
    return True


def _key(path) -> str:
    """``speeds[3]``, ``slow_active.rho4``: a readable key for a path of names and list indices."""
    out = ""
    for part in path:
        out += f"[{part}]" if isinstance(part, int) else (f".{part}" if out else str(part))
    return out


TYPE_WORDS = {"number": "a number", "integer": "a whole number", "string": "text (a file name or word)",
              "array": "a list [a, b, ...]", "object": "a mapping of keys to values", "boolean": "true or false"}


# How a bound or a list length is said: "must be > 0", "must be a list of at least 2 entries".
BOUND_WORDS = {"exclusiveMinimum": ">", "minimum": ">=", "maximum": "<=", "exclusiveMaximum": "<"}
LENGTH_WORDS = {"minItems": "at least", "maxItems": "at most"}


def _describe(error) -> str:
    """Turn a jsonschema error into 'what is allowed', with the unit if known."""
    s = error.schema
    unit = f" ({s['description']})" if isinstance(s, dict) and "description" in s else ""
    v = error.validator
    if v in BOUND_WORDS:
        return f"must be {BOUND_WORDS[v]} {error.validator_value}{unit}"
    if v == "type":
        expected = error.validator_value
        hint = ""
        if _looks_numeric(error.instance) and expected in ("number", "integer"):
            # PyYAML reads 1e-4 (no dot) as text: the usual cause of a quoted-looking number.
            hint = "; this value is text, not a number (YAML reads 1e-4 as text: write 1.0e-4)"
        what = TYPE_WORDS.get(expected, f"of type {expected}") if isinstance(expected, str) else f"of type {expected}"
        return f"must be {what}{unit}{hint}"
    if v in LENGTH_WORDS:
        exact = s.get("maxItems" if v == "minItems" else "minItems") == error.validator_value
        return f"must be a list of {'exactly' if exact else LENGTH_WORDS[v]} {error.validator_value} entries{unit}"
    if v == "enum":
        return f"must be one of {error.validator_value}{unit}"
    return error.message


def _non_finite(data: Any, path: tuple = ()) -> tuple[tuple, float] | None:
    """The first NaN or infinite number in nested mappings and lists, with its path."""
    if isinstance(data, Mapping):
        for key, value in data.items():
            found = _non_finite(value, path + (key,))
            if found:
                return found
    elif isinstance(data, (list, tuple)):
        for i, value in enumerate(data):
            found = _non_finite(value, path + (i,))
            if found:
                return found
    elif is_number(data) and not math.isfinite(float(data)):
        return path, data
    return None


@lru_cache(maxsize=None)
def _validator_class():
    """Draft 2020-12 with NumPy scalars accepted as numbers and integers (bools are never numbers)."""
    import jsonschema

    base = jsonschema.Draft202012Validator
    checker = base.TYPE_CHECKER.redefine_many({
        "number": lambda _, v: is_number(v),
        "integer": lambda _, v: is_number(v) and float(v).is_integer(),
    })
    return jsonschema.validators.extend(base, type_checker=checker)


def validate(data: Any, kind: str | Mapping, source: str) -> None:
    """Check ``data`` against the schema ``kind`` (a name or a schema); raise one :class:`InputError`.

    Order of the checks: the file must be a mapping; then missing and unknown
    keys (the usual typo); then NaN or infinity anywhere; then the first
    violated type or bound in key order. The key of a list entry is written
    ``speeds[3]``, of a nested entry ``slow_active.rho4``.
    """
    if not isinstance(data, Mapping):
        if data is None:
            raise InputError(source, "<file>", "<empty>", "must be a mapping of keys to values (key: value lines), not empty")
        shown = data if isinstance(data, (str, int, float, list)) and len(repr(data)) < 80 else type(data).__name__
        raise InputError(source, "<file>", shown, f"must be a mapping of keys to values (key: value lines), not a {type(data).__name__}")
    validator = _validator_class()(schema(kind) if isinstance(kind, str) else kind)
    errors = list(validator.iter_errors(data))
    structural = [e for e in errors if e.validator in ("required", "additionalProperties")]
    structural.sort(key=lambda e: (len(e.path), [str(p) for p in e.path]))
    if structural:
        raise schema_error(structural[0], source)
    for err in errors:
        if err.validator == "oneOf" and not err.path:
            raise schema_error(err, source)
    bad = non_finite_error(data, source)
    if bad:
        raise bad
    if not errors:
        return
    # The error on the first key in the schema's (or the file's) order, deepest cause first.
    order = {k: i for i, k in enumerate((schema(kind) if isinstance(kind, str) else kind).get("properties", {}))}
    errors.sort(key=lambda e: (order.get(e.path[0], len(order)) if e.path else -1, [str(p) for p in e.path]))
    raise schema_error(errors[0], source)


FINITE = "must be a finite number (not NaN or infinity)"


def non_finite_error(data: Any, source: str) -> InputError | None:
    """The :class:`InputError` of the first NaN or infinite number in ``data`` (nested mappings and lists), or ``None``:
    no JSON schema bound refuses them."""
    bad = _non_finite(data)
    return InputError(source, _key(bad[0]) or "<file>", bad[1], FINITE) if bad else None


def schema_error(err, source: str) -> InputError:
    """One JSON schema error (``jsonschema.ValidationError``) of the data of ``source`` as an :class:`InputError`
    naming the key, the value and what is allowed: a missing key, an unknown key (with the key it resembles), a
    choice of keys given twice or not at all, a type, a bound, a list length, a choice of values."""
    prefix = _key(err.path)
    if err.validator == "required":
        missing = [k for k in err.validator_value if k not in err.instance]
        return InputError(source, ".".join(filter(None, [prefix, missing[0]])), "<missing>", "required key is missing")
    if err.validator == "additionalProperties":
        allowed = set(err.schema.get("properties", {}))
        extra = sorted(set(err.instance) - allowed, key=str)
        return InputError(source, ".".join(filter(None, [prefix, str(extra[0])])), err.instance[extra[0]], unknown_key(extra[0], allowed))
    if err.validator == "oneOf" and not err.path:
        # A choice of keys ({"required": [key], "description": ...} each): exactly one must be given.
        alternatives = {a["required"][0]: a.get("description") for a in err.validator_value}
        keys = list(alternatives)
        given = [k for k in keys if k in err.instance]
        names = ", ".join(keys[:-1]) + f" or {keys[-1]}"
        if not given:
            described = [f"{k} ({d})" if d else k for k, d in alternatives.items()]
            return InputError(source, keys[0], "<missing>", f"required: exactly one of {', '.join(described[:-1])} or {described[-1]}")
        return InputError(source, given[1], err.instance[given[1]], f"give exactly one of {names}; "
                          f"this file also gives {given[0]} = {err.instance[given[0]]!r}")
    return InputError(source, prefix or "<file>", err.instance, _describe(err))


class _UniqueKeyLoader(getattr(yaml, "CSafeLoader", yaml.SafeLoader)):
    """A safe YAML loader that refuses a key written twice in one mapping (PyYAML keeps the last silently).
    On libyaml's parser where PyYAML has it: the data files are read at every pipeline start."""


def _construct_mapping(loader, node, deep=False):
    seen = []
    for key_node, _ in node.value:
        if key_node.tag == "tag:yaml.org,2002:merge":
            continue  # "<<: *anchor" entries may be overridden by the mapping's own keys
        key = loader.construct_object(key_node, deep=deep)
        if key in seen:
            raise _DuplicateKey(key, key_node.start_mark.line + 1)
        seen.append(key)
    return yaml.SafeLoader.construct_mapping(loader, node, deep)


class _DuplicateKey(Exception):
    def __init__(self, key, line):
        self.key, self.line = key, line


_UniqueKeyLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_mapping)


def read_yaml_document(path: str | Path, what: str) -> Any:
    """The parsed YAML of ``path`` (keys unique in every mapping); an :class:`InputError` names ``path``."""
    path = Path(path)
    if not path.exists():
        raise InputError(path, "<file>", str(path), f"{what} file does not exist")
    if not path.is_file():
        raise InputError(path, "<file>", str(path), f"{what} file must be a regular file")
    try:
        text = path.read_text(encoding="utf-8")
    except (OSError, UnicodeDecodeError) as exc:
        raise InputError(path, "<file>", str(path), f"cannot be read as UTF-8 text ({exc.__class__.__name__})") from None
    try:
        return yaml.load(text, Loader=_UniqueKeyLoader)
    except _DuplicateKey as dup:
        raise InputError(path, str(dup.key), f"<written twice, line {dup.line}>", "each key may appear only once") from None
    except yaml.YAMLError as exc:
        raise InputError(path, "<file>", "unparsable", f"is not valid YAML{yaml_error_place(exc)}") from None


def yaml_error_place(exc: yaml.YAMLError) -> str:
    """`` at line 2, column 1 (could not find expected ':', while scanning a simple key)`` for a YAML error.

    YAML notices some errors only on a later line: a key without its colon
    (``b 2``) or an unclosed ``[`` / ``{`` / quote is found when the next line
    does not fit. The error then carries a *context* mark where the unfinished
    key, quoted scalar or flow collection began, and that is the line to fix;
    for the other errors (``while parsing a block mapping``, a tab in the
    continuation of a plain scalar) the context is only where the enclosing
    construct began, and the problem mark is the line.
    """
    problem_mark, context_mark = getattr(exc, "problem_mark", None), getattr(exc, "context_mark", None)
    context = getattr(exc, "context", None) or ""
    unfinished = any(what in context for what in ("simple key", "quoted scalar", "flow"))
    mark = context_mark if context_mark is not None and unfinished else problem_mark
    problem = getattr(exc, "problem", None) or exc.__class__.__name__
    detail = f"{problem}, {context}" if context else problem
    if mark is None:
        return f" ({detail})"
    noticed = (f"; noticed at line {problem_mark.line + 1}" if mark is context_mark and problem_mark is not None
               and problem_mark.line != context_mark.line else "")
    return f" at line {mark.line + 1}, column {mark.column + 1} ({detail}{noticed})"


def read_yaml(path: str | Path, kind: str) -> dict:
    """Read a data file and check it against the schema ``kind``; the error names ``path``."""
    data = read_yaml_document(path, kind)
    validate(data, kind, str(path))
    return data


@dataclass(frozen=True)
class Vehicle:
    """Half-car parameters of Table 1, all scalars, checked on construction.

    :func:`load_vehicle` reads them from a file with these keys (``data/paper/vehicle.yaml``); a value out of
    its bounds raises an :class:`InputError` naming the key.

    Parameters
    ----------
    a, b : float
        Sprung-mass CG to the front and to the rear axle, m.
    k1, k2 : float
        Front and rear suspension springs, N/m.
    kt1, kt2 : float
        Front and rear tyre stiffnesses, N/m.
    m : float
        Sprung mass, kg.
    I : float
        Pitch inertia of the sprung mass, kg m^2.
    m1, m2 : float
        Front and rear unsprung masses, kg.
    d : float
        Driver's seat to the CG, m (the side is the reading ``driver_side``).
    c1, c2 : float
        Front and rear dampers, N s/m.
    omega_c_hz : float
        Cut-off of the slow-active actuator's low-pass filter (eqs 16-17), Hz.
    zeta_c : float
        Damping ratio of that filter.
    """

    a: float
    b: float
    k1: float
    k2: float
    kt1: float
    kt2: float
    m: float
    I: float
    m1: float
    m2: float
    d: float
    c1: float
    c2: float
    omega_c_hz: float
    zeta_c: float

    def __post_init__(self):
        validate(asdict(self), "vehicle", "Vehicle(...)")

    @property
    def wheelbase(self) -> float:
        """The wheelbase L = a + b, m."""
        return self.a + self.b

    @property
    def omega_c(self) -> float:
        """Actuator filter cut-off, rad/s."""
        return 2.0 * math.pi * self.omega_c_hz

    def replace(self, **changes) -> "Vehicle":
        """A copy with ``changes`` (keyword arguments of the parameters above), checked like a new vehicle.

        Returns
        -------
        Vehicle
        """
        return Vehicle(**{**asdict(self), **changes})


def check_keys(entry: Mapping[str, Any], source: str, where: str, allowed: Iterable[str], required: Iterable[str] = ()) -> None:
    """Unknown or missing keys of one mapping: an :class:`InputError` naming ``source`` and ``where.key``."""
    allowed = set(allowed)
    prefix = f"{where}." if where else ""
    for key in entry:
        if key not in allowed:
            raise InputError(source, f"{prefix}{key}", entry[key], unknown_key(key, allowed))
    for key in sorted(required):
        if key not in entry:
            raise InputError(source, f"{prefix}{key}", "<missing>", "required key is missing")


def table_rows(rows: Any, source: str, keys: Iterable[str], what: str = "rows", label: str = "row {n}",
               optional: Iterable[str] = ()):
    """The rows of a table file (a list of mappings with ``keys``, all required, maybe ``optional`` keys, and unique
    ids), checked, as ``(where, row)`` pairs; ``where`` names the row (``label`` with ``n`` from 1, and its id)
    for later messages."""
    keys = set(keys)
    allowed = keys | set(optional)
    if not isinstance(rows, list):
        raise InputError(source, "<file>", type(rows).__name__, f"must be a list of {what}")
    seen = set()
    for i, row in enumerate(rows):
        where = label.format(n=i + 1, i=i) + (f" ({row.get('id')})" if isinstance(row, Mapping) and row.get("id") else "")
        if not isinstance(row, Mapping):
            raise InputError(source, where, row, "must be a mapping")
        check_keys(row, source, where, allowed, keys)
        if row["id"] in seen:
            raise InputError(source, f"{where}.id", row["id"], "must be unique")
        seen.add(row["id"])
        yield where, row


@dataclass(frozen=True)
class Road:
    """The random road of eq 38 (Table 2), in the form the science uses.

    Its one-sided displacement PSD at speed v is :math:`\\phi(\\omega) = 2 \\alpha v \\sigma^2 / (\\pi (\\alpha^2 v^2 +
    \\omega^2))` in m^2 s/rad, whose integral over :math:`\\omega > 0` is :math:`\\sigma^2`. :func:`load_road` reads
    the three forms of a road file (``sigma2``, an ISO 8608 class, or ISO 8608's ``Gd_n0``).

    Parameters
    ----------
    alpha : float
        Road constant, 1/m: the shaping filter's corner is at :math:`\\alpha v` rad/s.
    sigma2 : float
        Variance of the road's irregularities, m^2.
    origin : str, optional
        How the road was given, for the report ("ISO 8608 class C ..."); not compared: two roads with the same
        ``alpha`` and ``sigma2`` are equal.
    """

    alpha: float
    sigma2: float
    origin: str = field(default="", compare=False)

    def __post_init__(self):
        validate({"alpha": self.alpha, "sigma2": self.sigma2}, "road", "Road(...)")

    @property
    def Gd_n0(self) -> float:
        """The ISO 8608 displacement PSD at n0 = 0.1 cycles/m (m^3) whose straight line the paper filter
        approaches above its corner: ``alpha sigma2 / (pi^2 n0^2)`` (the inverse of :func:`sigma2_from_Gd_n0`)."""
        return self.alpha * self.sigma2 / (math.pi**2 * ISO8608_N0**2)


# ISO 8608 roads (``iso8608_class`` or ``Gd_n0`` in a road file). The standard's one-sided spatial PSD
# Gd(n) = Gd(n0) (n / n0)^-2 (m^3, n in cycles/m, n0 = 0.1 cycles/m) seen at speed v (f = n v, omega = 2 pi f)
# is the one-sided temporal PSD S(omega) = Gd(n) / (2 pi v) = 2 pi v Gd(n0) n0^2 / omega^2 (m^2 s/rad). The
# paper's phi(omega) = 2 alpha v sigma2 / (pi (alpha^2 v^2 + omega^2)) tends to 2 alpha v sigma2 / (pi omega^2)
# above its corner omega >> alpha v; the two agree there when sigma2 = pi^2 Gd(n0) n0^2 / alpha. Below the
# corner the filter flattens to 2 sigma2 / (pi alpha v) while the ISO line keeps rising.
ISO8608_N0 = 0.1  # cycles/m
ISO8608_TABLE = Path(__file__).resolve().parents[3] / "data" / "standards" / "iso8608.yaml"


def sigma2_from_Gd_n0(Gd_n0: float, alpha: float) -> float:
    """The paper's sigma2 (m^2) whose filter matches ISO 8608's ``Gd(n0)`` (m^3) above its corner: pi^2 Gd(n0) n0^2 / alpha."""
    return math.pi**2 * Gd_n0 * ISO8608_N0**2 / alpha


@lru_cache(maxsize=None)
def iso8608_classes(path: str | Path = ISO8608_TABLE) -> dict[str, dict]:
    """The ISO 8608 road classes ``{"A": {"lower", "geometric_mean", "upper"}, ...}`` (Gd(n0) in m^3; ``None``
    where the standard gives no limit) of ``data/standards/iso8608.yaml``, checked."""
    return read_yaml(path, "iso8608")["classes"]


def iso8608_class_of(Gd_n0: float, path: str | Path = ISO8608_TABLE) -> str:
    """The ISO 8608 class whose limits hold ``Gd_n0`` (m^3); a value on a limit belongs to the rougher class."""
    for name, c in iso8608_classes(path).items():
        if (c["lower"] is None or Gd_n0 >= c["lower"]) and (c["upper"] is None or Gd_n0 < c["upper"]):
            return name
    raise ValueError(f"Gd(n0) = {Gd_n0!r} m^3 is in no ISO 8608 class")  # pragma: no cover - the classes tile (0, inf)


@dataclass(frozen=True)
class Bump:
    """Sine bump of eq 48-51 (Table 3): height h, length Lb, start distance Lb1 (m)."""

    h: float
    Lb: float
    Lb1: float

    def __post_init__(self):
        validate(asdict(self), "bump", "Bump(...)")


@dataclass(frozen=True)
class Weights:
    """The LQR weighting factors of eqs 73-74 for one family of designs (Table 6), checked on construction.

    :func:`load_weights` gives a :class:`WeightTable`: both families, and any system's own values.

    Parameters
    ----------
    rho1 : float
        Weight on the driver's acceleration (human-perceived under the default reading), per (m/s^2)^2; >= 0.
    rho2 : float
        Weight on the tyre deflections, per m^2; >= 0.
    rho3 : float
        Weight on the suspension deflections, per m^2; >= 0.
    rho4 : float
        Weight on the integrals of the suspension deflections, per (m s)^2; > 0.
    rhoR : float
        Weight on the inputs, per m^2 for the slow-active displacement demand, per N^2 for the fully active force; > 0.
    """

    rho1: float
    rho2: float
    rho3: float
    rho4: float
    rhoR: float

    def __post_init__(self):
        validate(asdict(self), schema("weights")["$defs"]["family"], "Weights(...)")

    def replace(self, **changes) -> "Weights":
        """A copy with ``changes`` (keyword arguments of the factors above), checked.

        Returns
        -------
        Weights
        """
        return Weights(**{**asdict(self), **changes})


FAMILIES = ("slow_active", "fully_active")


@dataclass(frozen=True)
class WeightTable(Mapping):
    """The weights of a weights file: each family's :class:`Weights` (``table["slow_active"]``: Table 6, the
    defaults) and, by system id, the values a system sets for itself (``systems``: any of rho1..rhoR, over its
    family's). :meth:`of` gives a system's weights in force."""

    families: Mapping[str, Weights]
    systems: Mapping[str, Mapping[str, float]] = field(default_factory=dict)
    source: str = "weights"  # the file, for messages
    # The systems whose own values are the file's (not changed since in code, as a weights study's members are):
    # a design of one that fails is the file's bad input.
    from_file: frozenset = frozenset()

    def __getitem__(self, family: str) -> Weights:
        return self.families[family]

    def __iter__(self):
        return iter(self.families)

    def __len__(self) -> int:
        return len(self.families)

    def of(self, system) -> Weights:
        """The weights of ``system`` (a :class:`halfcar.model.systems.System`): its family's, with its own values."""
        own = self.systems.get(system.id)
        return self.families[system.plant].replace(**own) if own else self.families[system.plant]

    def with_family(self, family: str, **changes) -> "WeightTable":
        """A copy whose ``family`` weights take ``changes`` (a system's own values still win)."""
        return WeightTable({**self.families, family: self.families[family].replace(**changes)}, self.systems, self.source,
                           self.from_file)

    def with_system(self, system_id: str, **values) -> "WeightTable":
        """A copy in which system ``system_id`` sets ``values`` (any of rho1..rhoR) for itself."""
        own = {**self.systems, system_id: {**self.systems.get(system_id, {}), **values}}
        return WeightTable(self.families, own, self.source, self.from_file - {system_id})

    def document(self, systems) -> dict:
        """What of this table the designs of ``systems`` read, in the weights file's form (plain numbers): their
        families' values and their own (a rule's params: an edit reruns the rules whose systems it touches)."""
        systems = list(systems)
        families = [f for f in FAMILIES if any(s.plant == f for s in systems)]
        own = {s.id: dict(self.systems[s.id]) for s in systems if s.id in self.systems}
        return {**{f: asdict(self.families[f]) for f in families}, **({"systems": own} if own else {})}


def load_vehicle(path: str | Path) -> Vehicle:
    """The car of a Table 1 file.

    Parameters
    ----------
    path : str or pathlib.Path
        A YAML file with the keys of ``data/paper/vehicle.yaml`` (SI units; ``omega_c_hz`` in Hz).

    Returns
    -------
    Vehicle

    Raises
    ------
    InputError
        A missing, misspelt (with the key it resembles) or out-of-bounds key, or invalid YAML (with its line).
    """
    return Vehicle(**read_yaml(path, "vehicle"))


def load_road(path: str | Path) -> Road:
    """The road of a road file.

    Parameters
    ----------
    path : str or pathlib.Path
        A YAML file with ``alpha`` (1/m) and exactly one of ``sigma2`` (m^2: the paper's form, Table 2,
        ``data/paper/road.yaml``), ``iso8608_class`` (``A`` to ``H``: an ISO 8608 class, standing for the geometric
        mean of its ``Gd(n0)``, ``data/standards/iso8608.yaml``) or ``Gd_n0`` (m^3: ISO 8608's displacement PSD at
        n0 = 0.1 cycles/m, waviness 2).

    Returns
    -------
    Road
        An ISO road as the paper's filter, with ``sigma2 = pi^2 Gd(n0) n0^2 / alpha``: the two PSDs agree above the
        filter's corner (omega >> alpha v), where the filter falls as 1/omega^2 like ISO's line; below it the filter
        flattens while the ISO line keeps rising (:func:`halfcar.model.road.road_psds`). ``origin`` records the form
        and the mapping, for the report.

    Raises
    ------
    InputError
        A missing, misspelt or out-of-bounds key, or not exactly one of the three forms.
    """
    data = read_yaml(path, "road")
    alpha = data["alpha"]
    if "sigma2" in data:
        return Road(alpha, data["sigma2"], f"alpha = {alpha:g} 1/m and sigma2 = {data['sigma2']:g} m^2 as given (the paper's form)")
    if "iso8608_class" in data:
        name = data["iso8608_class"]
        Gd_n0 = iso8608_classes()[name]["geometric_mean"]
        given = f"ISO 8608 class {name} (Gd(n0) = {Gd_n0:.6g} m^3, the class's geometric mean)"
    else:
        Gd_n0 = data["Gd_n0"]
        given = f"ISO 8608 Gd(n0) = {Gd_n0:.6g} m^3 (class {iso8608_class_of(Gd_n0)})"
    sigma2 = sigma2_from_Gd_n0(Gd_n0, alpha)
    return Road(alpha, sigma2, f"{given} at n0 = {ISO8608_N0:g} cycles/m with alpha = {alpha:g} 1/m: "
                               f"sigma2 = pi^2 Gd(n0) n0^2 / alpha = {sigma2:.4g} m^2")


def load_bump(path: str | Path) -> Bump:
    """The :class:`Bump` of a Table 3 file (``h``, ``Lb``, ``Lb1`` in m), checked."""
    return Bump(**read_yaml(path, "bump"))


def load_weights(path: str | Path) -> WeightTable:
    """The weights of a weights file: Table 6's values of both families, and a system's own values.

    Parameters
    ----------
    path : str or pathlib.Path
        A YAML file with the keys of ``data/paper/weights.yaml``: ``slow_active`` and ``fully_active``, and an
        optional ``systems`` section of a system's own values (any of rho1..rhoR, over its family's).

    Returns
    -------
    WeightTable
        Both families' :class:`Weights`, and each system's own values.

    Raises
    ------
    InputError
        A missing, misspelt or out-of-bounds key, or a system that is not a controlled system.
    """
    return weights_from_mapping(read_yaml(path, "weights"), str(path))


def weights_from_mapping(data: Mapping[str, Any], source: str) -> WeightTable:
    """The :class:`WeightTable` of a weights file's content, checked.

    Parameters
    ----------
    data : mapping
        A weights file's content, or :meth:`WeightTable.document`; the families it gives.
    source : str
        The file named in an error.

    Returns
    -------
    WeightTable
        The families' weights and each system's own values.

    Raises
    ------
    InputError
        A system of ``systems`` that is not a controlled system of the systems table.
    """
    from .systems import load_systems  # the systems table reads this module

    families = {fam: Weights(**{k: v for k, v in data[fam].items() if k != "source"}) for fam in FAMILIES if fam in data}
    known = load_systems()
    own = {}
    for sid, values in (data.get("systems") or {}).items():
        if sid not in known or not known[sid].controlled:
            raise InputError(source, f"systems.{sid}", values,
                             f"must be a controlled system of the systems table: {[s for s in known if known[s].controlled]}")
        own[sid] = {k: v for k, v in values.items() if k != "source"}
    return WeightTable(families, own, source, frozenset(own))


# The speeds the paper evaluates (Fig 6 sweeps 5-30 m/s; section 4 reads 10 and 20 m/s): the model's range of
# validity here. Outside it a speed is computed but earns a warning (:func:`speed_caveat`).
SPEED_RANGE_M_S = (5.0, 30.0)
# Below the range the warning quotes the frequency (Hz) up to which the paper's second-order Padé delay (eq 65)
# keeps its phase within this many degrees of the true delay's.
PADE_PHASE_DEG = 5.0


def pade_phase_error(x: float) -> float:
    """Phase error (rad) of the second-order Padé model of a delay tau at ``x`` = omega tau (rad): the delay's
    phase x less the model's, 2 atan2(x / 2, 1 - x^2 / 12)."""
    return x - 2.0 * math.atan2(x / 2.0, 1.0 - x * x / 12.0)


def speed_caveat(speed: float, wheelbase: float) -> str | None:
    """Why a speed (m/s) outside :data:`SPEED_RANGE_M_S` is doubtful for a car of ``wheelbase`` L (m), or ``None``
    inside the range. Below it the wheelbase delay L / v is long and the paper's second-order Padé model of it is
    accurate only at low frequencies; above it the paper says nothing, so no statement can be checked."""
    low, high = SPEED_RANGE_M_S
    if low <= speed <= high:
        return None
    if speed < low:
        from scipy.optimize import brentq  # only for a speed outside the range

        tau = wheelbase / speed
        x = brentq(lambda x: pade_phase_error(x) - math.radians(PADE_PHASE_DEG), 1e-6, math.pi)
        f_ok = x / (2.0 * math.pi * tau)
        return (f"below the speeds the paper evaluates ({low:g}-{high:g} m/s): the wheelbase delay L / v is {tau:.3g} s, and "
                f"the paper's second-order Padé model of it (eq 65) keeps its phase within {PADE_PHASE_DEG:g} degrees only "
                f"below {f_ok:.2g} Hz (the body modes lie near 1-2 Hz)")
    return (f"above the speeds the paper evaluates ({low:g}-{high:g} m/s): the results extrapolate its model, and none of "
            "its statements speaks of such a speed")


def check_speed(speed: float, source: str = "speed") -> float:
    """``speed`` (m/s) as a float; refuses anything that is not a finite number > 0."""
    if not (is_number(speed) and math.isfinite(float(speed)) and speed > 0):
        raise InputError(source, "speed", speed, "must be a finite number > 0 m/s (the wheelbase delay is L/v)")
    return float(speed)


def check_preview_time(preview_time: float, source: str = "preview_time") -> float:
    """``preview_time`` (s) as a float; refuses anything that is not a finite number >= 0."""
    if not (is_number(preview_time) and math.isfinite(float(preview_time)) and preview_time >= 0):
        raise InputError(source, "preview_time", preview_time, "must be a finite number >= 0 s")
    return float(preview_time)
