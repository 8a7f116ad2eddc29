"""The wording rules (``data/paper/wording_rules.yaml``): a class of the paper's words becomes a test.

Each rule turns our value (or one value per case the sentence covers) into a
verdict, a tolerance text and a margin: the signed distance from the value to
the nearest boundary of the reproduced band, in the claim's unit (positive
inside). "Partly" has one meaning for every rule, the one written in the rules
file: the claim fails as stated, but the same test made half as demanding
passes in every case the sentence covers (:func:`combine`). A case is one
application of the rule's test: one pair of systems and one criterion, or, for
``frequency_range``, one system's coverage of the band together with its edges.

The rules file's ``history`` numbers its revisions; :class:`Rules` applies the latest, and
:meth:`Rules.previous` the one before, so that a revision's effect on every row can be stated.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field, replace
from pathlib import Path
from typing import Any, Mapping, Sequence

from ..model.params import InputError, check_keys, read_yaml_document, unknown_key

REPRODUCED, PARTLY, NOT = "reproduced", "partly", "not reproduced"
VERDICTS = (REPRODUCED, PARTLY, NOT)
COMMON_KEYS = {"words", "test", "reason"}
RULE_PARAMETERS = {
    "printed_value": {"tolerance_rel"},
    "about": {"tolerance_rel", "floor"},
    "up_to": {"tolerance_rel", "floor"},
    "in_range": set(),
    "more_than": set(),
    "significant": {"threshold_pct"},
    "negligible": {"tolerance_pct"},
    "comparable": {"tolerance_pct"},
    "marginally_greater": {"tolerance_pct"},
    "better_than": set(),
    "better_than_all": set(),
    "limited_to": {"tolerance_rel", "floor"},
    "mainly": set(),
    "frequency_range": {"min_fraction", "edge_factor"},
    "peak_count": {"min_prominence_db"},
}
TOP_KEYS = {"partly", "tie_pct", "named_bands_hz", "rules", "history"}
HISTORY_KEYS = {"date", "revision", "change", "known", "why"}
# The revision from which the plots are read as a reader reads them: the visible relation of frequency_range,
# peaks counted over the analysis band (the rules file's history, 2026-12-23).
PLOTS_AS_READ = 3


@dataclass(frozen=True)
class Rules:
    """The rules file, checked: parameters by rule, the tie tolerance (%), the named bands (Hz) and the revision
    applied (the latest of the file's history, or an earlier one: :meth:`previous`)."""

    params: Mapping[str, Mapping[str, Any]]
    tie_pct: float
    bands: Mapping[str, tuple[float, float]]
    partly: str
    source: str = ""
    revision: int = PLOTS_AS_READ

    def __getitem__(self, rule: str) -> Mapping[str, Any]:
        return self.params[rule]

    def previous(self) -> "Rules":
        """The same file under the revision before the one applied (its verdicts state what a revision moved)."""
        return replace(self, revision=self.revision - 1)

    @property
    def plots_as_read(self) -> bool:
        """Whether the revision reads the plots as a reader does (revision 3 and later)."""
        return self.revision >= PLOTS_AS_READ

    def visibility_pct(self, significant: bool = False) -> float:
        """How far apart two amplitude spectra must be for a reader to see one below or above the other (%): the
        negligible tolerance, or the significant threshold where the sentence says significant; 0 before revision 3."""
        if not self.plots_as_read:
            return 0.0
        return self.params["significant"]["threshold_pct"] if significant else self.params["negligible"]["tolerance_pct"]


def _history(entries: Any, source: str) -> int:
    """The latest revision of a checked history (entries with a date, a whole revision number, rising, and the change)."""
    if not (isinstance(entries, list) and entries):
        raise InputError(source, "history", entries, "must list the rules' revisions, each {date, revision, change, known}")
    last = 0
    for i, entry in enumerate(entries):
        where = f"history[{i}]"
        if not isinstance(entry, Mapping):
            raise InputError(source, where, entry, "must be a mapping {date, revision, change, known}")
        check_keys(entry, source, where, HISTORY_KEYS, ("date", "revision", "change", "known"))
        revision = entry["revision"]
        if not (isinstance(revision, int) and not isinstance(revision, bool) and revision == last + 1):
            raise InputError(source, f"{where}.revision", revision, f"must be {last + 1}: revisions are numbered 1, 2, ... in order")
        last = revision
    return last


def load_rules(path: str | Path) -> Rules:
    """Read and check the wording rules; unknown or missing keys are an :class:`InputError` naming the file and key."""
    source = str(path)
    data = read_yaml_document(path, "wording rules")
    if not isinstance(data, Mapping):
        raise InputError(source, "<file>", type(data).__name__, "must be a mapping with keys " + ", ".join(sorted(TOP_KEYS)))
    for key in data:
        if key not in TOP_KEYS:
            raise InputError(source, str(key), data[key], unknown_key(key, TOP_KEYS))
    for key in sorted(TOP_KEYS):
        if key not in data:
            raise InputError(source, key, "<missing>", "required key is missing")
    rules = data["rules"]
    if not isinstance(rules, Mapping):
        raise InputError(source, "rules", rules, "must map rule names to their parameters")
    for name in rules:
        if name not in RULE_PARAMETERS:
            raise InputError(source, f"rules.{name}", "<rule>", unknown_key(name, RULE_PARAMETERS, "rule"))
    params = {}
    for name, allowed in RULE_PARAMETERS.items():
        if name not in rules:
            raise InputError(source, f"rules.{name}", "<missing>", "every rule the ledger knows must be written down")
        entry = rules[name]
        if not isinstance(entry, Mapping):
            raise InputError(source, f"rules.{name}", entry, "must be a mapping of the rule's words, test, reason and parameters")
        for key, value in entry.items():
            if key not in allowed | COMMON_KEYS:
                raise InputError(source, f"rules.{name}.{key}", value, unknown_key(key, allowed | COMMON_KEYS))
            if key in allowed and not (isinstance(value, (int, float)) and not isinstance(value, bool) and value > 0):
                raise InputError(source, f"rules.{name}.{key}", value, "must be a number > 0")
        for key in sorted(allowed | {"reason"}):
            if key not in entry:
                raise InputError(source, f"rules.{name}.{key}", "<missing>", "required key is missing (every rule states its reason)")
        params[name] = {k: float(v) for k, v in entry.items() if k in allowed}
    bands = {}
    for name, edges in (data["named_bands_hz"] or {}).items():
        if not (isinstance(edges, list) and len(edges) == 2 and all(isinstance(e, (int, float)) for e in edges) and 0 < edges[0] < edges[1]):
            raise InputError(source, f"named_bands_hz.{name}", edges, "must be [low, high] in Hz with 0 < low < high")
        bands[name] = (float(edges[0]), float(edges[1]))
    tie = data["tie_pct"]
    if not (isinstance(tie, (int, float)) and not isinstance(tie, bool) and tie >= 0):
        raise InputError(source, "tie_pct", tie, "must be a number >= 0 (%)")
    return Rules(params, float(tie), bands, str(data["partly"]), source, _history(data["history"], source))


@dataclass(frozen=True)
class Case:
    """One case a sentence covers: a label, our value (in ``unit``), its verdict and margin under the rule, the
    case in words (``text``, its value included) and what the rule needs of it (``need``).

    ``parts`` are the sub-tests of a case whose rule joins several tests into one (``frequency_range``: the
    band coverage and each stated edge).
    """

    label: str
    value: float
    verdict: str
    margin: float
    text: str = ""
    parts: tuple["Case", ...] = ()
    need: str = ""
    unit: str = ""

    def deciding(self) -> "Case":
        """The sub-test that decides the case: its worst part (the case itself when it has none)."""
        return min(self.parts, key=lambda p: p.margin) if self.parts else self


@dataclass(frozen=True)
class Judgement:
    """The verdict of a claim row."""

    verdict: str
    margin: float
    tolerance: str
    paper: str
    value: str
    cases: list[Case] = field(default_factory=list)

    @property
    def holding(self) -> str:
        """``k of n``: how many of the cases the sentence covers pass as stated (a single value is one case)."""
        cases = self.cases or [Case("", math.nan, self.verdict, self.margin)]
        return f"{sum(c.verdict == REPRODUCED for c in cases)} of {len(cases)}"

    def deciding(self) -> Case | None:
        """The case that decides the verdict, the one nearest to failing (or furthest from passing): the worst
        margin, down to its worst part."""
        return min(self.cases, key=lambda c: c.margin).deciding() if self.cases else None


def band_verdict(value: float, low: float, high: float, low2: float, high2: float) -> tuple[str, float]:
    """Verdict for a value against the reproduced band ``[low, high]`` and the half-as-demanding band, and the margin."""
    if not math.isfinite(value):
        return NOT, -math.inf
    margin = min(value - low, high - value)
    if low <= value <= high:
        return REPRODUCED, margin
    return (PARTLY if low2 <= value <= high2 else NOT), margin


def combine(cases: Sequence[Case]) -> tuple[str, float]:
    """A sentence's verdict over its cases, as the rules file defines it: reproduced when every case passes as
    stated; partly when every case passes the test made half as demanding (no case is ``not reproduced``);
    otherwise not reproduced. The margin is the worst case's."""
    verdicts = [c.verdict for c in cases]
    margin = min(c.margin for c in cases)
    if all(v == REPRODUCED for v in verdicts):
        return REPRODUCED, margin
    if all(v != NOT for v in verdicts):
        return PARTLY, margin
    return NOT, margin


def fmt(x: float, spec: str = ".4g") -> str:
    if not math.isfinite(x):
        return "inf" if x > 0 else "-inf"
    return format(x, spec)


def _interval_rule(rules: Rules, rule: str, paper: float) -> tuple[float, float, float, float, str]:
    p = rules[rule]
    if rule == "printed_value":
        t = p["tolerance_rel"] * abs(paper)
        text = f"+-{100 * p['tolerance_rel']:g} %"
    else:
        t = max(p["tolerance_rel"] * abs(paper), p["floor"])
        text = f"+-max({100 * p['tolerance_rel']:g} %, {p['floor']:g})"
    return paper - t, paper + t, paper - 2 * t, paper + 2 * t, text


def judge_value(rules: Rules, rule: str, value: float, paper: float | Sequence[float] | None = None,
                one_sided: str | None = None) -> tuple[str, float, str, str]:
    """Verdict, margin, tolerance text and the paper's value text of one value under a numeric rule.

    ``value`` is in the claim's unit: the quantity itself for ``printed_value``,
    ``about``, ``up_to``, ``limited_to``, ``in_range`` and ``more_than``; an
    improvement (%) for ``significant``; a change (%) for ``negligible`` (with
    ``one_sided="worse"`` only increases count, ``"better"`` only
    improvements) and ``comparable``.
    """
    p = rules.params.get(rule, {})
    if rule in ("printed_value", "about", "up_to", "limited_to"):
        low, high, low2, high2, text = _interval_rule(rules, rule, float(paper))
        return (*band_verdict(value, low, high, low2, high2), text, f"{'up to ' if rule in ('up_to', 'limited_to') else ''}{paper:g}")
    if rule == "in_range":
        a, b = float(paper[0]), float(paper[1])
        w = b - a
        return (*band_verdict(value, a, b, a - w / 2, b + w / 2), f"{a:g}..{b:g}", f"{a:g}-{b:g}")
    if rule == "more_than":
        x = float(paper)
        return (*band_verdict(value, x, math.inf, x / 2, math.inf), f"> {x:g}", f"> {x:g}")
    if rule == "significant":
        s = p["threshold_pct"]
        return (*band_verdict(value, s, math.inf, s / 2, math.inf), f">= {s:g} %", "significant")
    if rule in ("negligible", "comparable"):
        t = p["tolerance_pct"]
        if one_sided == "worse":  # only a change for the worse counts against the claim
            return (*band_verdict(value, -math.inf, t, -math.inf, 2 * t), f"<= +{t:g} %", "negligible")
        if one_sided == "better":  # only a further improvement counts against it
            return (*band_verdict(value, -math.inf, t, -math.inf, 2 * t), f"gain <= {t:g} %", "no further gain")
        return (*band_verdict(value, -t, t, -2 * t, 2 * t), f"+-{t:g} %", "negligible" if rule == "negligible" else "comparable")
    if rule in ("better_than", "better_than_all", "mainly"):
        tie = rules.tie_pct
        return (*band_verdict(value, tie, math.inf, tie / 2, math.inf), f"> {tie:g} % (tie)", "holds")
    if rule == "marginally_greater":
        t, tie = p["tolerance_pct"], rules.tie_pct
        return (*band_verdict(value, tie, t, tie / 2, 2 * t), f"{tie:g}..{t:g} %", "marginal")
    raise ValueError(f"rule {rule!r} does not judge a single value")


def requirement(rules: Rules, rule: str, paper: float | Sequence[float] | None = None, one_sided: str | None = None,
                unit: str = "") -> str:
    """What a numeric rule needs of a value, in words (``needed 8.8 to 13.2 %``), ``unit`` the value's."""
    u = f" {unit}" if unit and unit != "-" else ""
    p = rules.params.get(rule, {})
    if rule in ("printed_value", "about", "up_to", "limited_to"):
        low, high, *_ = _interval_rule(rules, rule, float(paper))
        return f"needed {low:.4g} to {high:.4g}{u}"
    if rule == "in_range":
        return f"needed {float(paper[0]):g} to {float(paper[1]):g}{u}"
    if rule == "more_than":
        return f"needed more than {float(paper):g}{u}"
    if rule == "significant":
        return f"needed at least {p['threshold_pct']:g}{u}"
    if rule in ("negligible", "comparable"):
        t = p["tolerance_pct"]
        return f"needed at most +{t:g}{u}" if one_sided in ("worse", "better") else f"needed within +-{t:g}{u}"
    if rule in ("better_than", "better_than_all", "mainly"):
        return f"needed more than {rules.tie_pct:g}{u} (a tie below)"
    if rule == "marginally_greater":
        return f"needed {rules.tie_pct:g} to {p['tolerance_pct']:g}{u}"
    raise ValueError(f"rule {rule!r} does not judge a single value")


def judge_cases(rules: Rules, rule: str, cases: Sequence[tuple[str, float]], paper=None, one_sided: str | None = None,
                value_spec: str = "+.1f", unit: str = "%") -> Judgement:
    """A sentence covering several cases (pairs of systems, criteria): each judged, then combined; ``unit``: the
    values' (percent for every relative difference)."""
    judged = []
    tolerance, paper_text = "", ""
    need = requirement(rules, rule, paper, one_sided, unit)
    u = f" {unit}" if unit and unit != "-" else ""
    for label, value in cases:
        verdict, margin, tolerance, paper_text = judge_value(rules, rule, value, paper, one_sided)
        judged.append(Case(label, value, verdict, margin, f"{label} {fmt(value, value_spec)}{u}", need=need, unit=unit))
    verdict, margin = combine(judged)
    value = ", ".join(fmt(c.value, value_spec) for c in judged)
    return Judgement(verdict, margin, tolerance, paper_text, value, judged)
