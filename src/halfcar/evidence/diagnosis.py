"""Why a statement fails, and how firmly one holds: the reading search over the ambiguity register.

Trying many readings until one passes is not evidence, so the search is bounded, counted and judged on
the whole ledger:

* the alternatives tried are those the register lists as plausible (``search`` of each entry of
  ``data/paper/ambiguities.yaml``), each reviewed against the text: one the text contradicts is not
  plausible;
* the alternatives of a calibration (the claims file's ``calibrations``: the slow-active rho_R over the
  run's candidate grid, the seat side) are tried one at a time to *profile* the calibration, never to
  explain a statement: they are not *eligible*;
* the eligible variants are every eligible alternative alone and every pair of two entries' ones;
* a reading *explains* a failing row when it reproduces it and its net effect on the whole ledger (rows it
  turns reproduced minus rows it turns away from reproduced, over every row, the calibrated ones included)
  is at least zero; a failing row no eligible variant explains is ``unexplained``;
* a reproduced row is *fragile* when some eligible variant turns it (``flips_under``): the base rate
  against which an explanation is read.

The search runs as a study (``data/studies/readings.yaml``): its variants fan out in chunks like cars.
"""

from __future__ import annotations

import itertools
import math
from dataclasses import dataclass, fields
from typing import TYPE_CHECKING, Any, Iterable, Mapping, Sequence

from ..model.params import FAMILIES, InputError, Weights, check_keys
from ..model.readings import Readings
from .claims_file import SYSTEM_KEYS, calibrations, id_list
from .wording import NOT, PARTLY, REPRODUCED

if TYPE_CHECKING:  # the variants are generated at the pipeline's start: no numerics imported for them
    import pandas as pd

    from ..model.case import Case

BASE = "base"
SEARCH_KEYS = {"reading", "weight", "value", "values", "plausible", "why"}
GRIDS = ("rho_r_candidates",)  # the run settings a search entry may take its values from
MOVE_TOL = 1e-9  # relative change of a margin that counts as moving a row (rounding is far below it)
EXPLAINED, UNEXPLAINED = "explained by a reading", "unexplained"


@dataclass(frozen=True, order=True)
class Alternative:
    """One alternative of one register entry: ``target`` is ``readings.<field>`` or ``weights.<family>.<key>``."""

    entry: str
    target: str
    value: Any
    why: str = ""

    @property
    def key(self) -> str:
        return self.target.split(".", 1)[1]

    @property
    def label(self) -> str:
        """``A3=weighted_acceleration:a_d``, ``A1=slow_active.rhoR:0.001``: the entry and the reading, as the
        diagnosis table lists them."""
        value = f"{self.value:g}" if isinstance(self.value, float) else str(self.value)
        return f"{self.entry}={self.key}:{value}"

    @property
    def text(self) -> str:
        """The reading in words, for a report: ``A3: rho_1 on the raw driver acceleration (eq 73)``."""
        return f"{self.entry}: {alternative_text(self.target, self.value)}"


# In the report's markup ($...$ is mathematics).
WEIGHT_TEXT = {"rhoR": "$\\rho_R$", "rho1": "$\\rho_1$", "rho2": "$\\rho_2$", "rho3": "$\\rho_3$", "rho4": "$\\rho_4$"}
WEIGHT_UNITS = {("slow_active", "rhoR"): " m$^{-2}$", ("fully_active", "rhoR"): " N$^{-2}$"}
FAMILY_TEXT = {"slow_active": "slow-active", "fully_active": "fully active"}


def alternative_text(target: str, value: Any) -> str:
    """An alternative in words: ``seat in front of the CG``, ``slow-active rho_R = 0.01 m^-2``."""
    from ..model.readings import reading_text

    if target.startswith("readings."):
        return reading_text(target.split(".", 1)[1], value)
    _, family, key = target.split(".")
    shown = f"{value:g}" if isinstance(value, (int, float)) else str(value)
    return f"{FAMILY_TEXT.get(family, family)} {WEIGHT_TEXT.get(key, key)} = {shown}{WEIGHT_UNITS.get((family, key), '')}"


def label_text(label: str) -> str:
    """The words of a diagnosis label list (``A1=slow_active.rhoR:0.01; A2=driver_side:front``)."""
    out = []
    for part in filter(None, (p.strip() for p in str(label or "").split(";"))):
        entry, _, rest = part.partition("=")
        key, _, value = rest.rpartition(":")
        target = f"weights.{key}" if key.count(".") == 1 and key.split(".")[0] in FAMILIES else f"readings.{key}"
        try:
            parsed: Any = float(value) if target.startswith("weights.") or key == "settling_fraction" else (int(value) if value.isdigit() else value)
        except ValueError:
            parsed = value
        out.append(f"{entry}: {alternative_text(target, parsed)}")
    return "; ".join(out)


def _entry_alternatives(entry: Mapping[str, Any], source: str, settings: Mapping[str, Any]):
    """``(plausible, excluded)`` alternatives of one register entry, checked."""
    plausible, excluded = [], []
    readings = {f.name for f in fields(Readings)}
    weight_keys = {f.name for f in fields(Weights)}
    for i, item in enumerate(entry.get("search", []) or []):
        where = f"{entry['id']}.search[{i}]"
        if not isinstance(item, Mapping):
            raise InputError(source, where, item, "must be a mapping: {reading: ..., value: ...} or {weight: ..., value: ...}")
        check_keys(item, source, where, SEARCH_KEYS, {"plausible", "why"})
        if ("reading" in item) == ("weight" in item):
            raise InputError(source, where, dict(item), "names exactly one of reading or weight")
        if ("value" in item) == ("values" in item):
            raise InputError(source, where, dict(item), "gives exactly one of value or values")
        if "reading" in item:
            if item["reading"] not in readings:
                raise InputError(source, f"{where}.reading", item["reading"], f"must be a reading: one of {sorted(readings)}")
            target = f"readings.{item['reading']}"
        else:
            family, _, key = str(item["weight"]).partition(".")
            if family not in FAMILIES or key not in weight_keys:
                raise InputError(source, f"{where}.weight", item["weight"], f"must be <family>.<key>: {list(FAMILIES)} and {sorted(weight_keys)}")
            target = f"weights.{family}.{key}"
        if "values" in item:
            if item["values"] not in GRIDS:
                raise InputError(source, f"{where}.values", item["values"], f"must be a grid of the run's settings: one of {list(GRIDS)}")
            values = [float(v) for v in settings[item["values"]]]
        else:
            values = [item["value"]]
        if not isinstance(item["plausible"], bool):
            raise InputError(source, f"{where}.plausible", item["plausible"], "must be true or false")
        for v in values:
            (plausible if item["plausible"] else excluded).append(Alternative(entry["id"], target, v, str(item["why"])))
    return plausible, excluded


def check_search(entries: Sequence[Mapping[str, Any]], source: str, settings: Mapping[str, Any]) -> None:
    """The register's search entries are well formed (an :class:`InputError` names the file, entry and key)."""
    for e in entries:
        _entry_alternatives(e, source, settings)


def current_value(case: Case, alt: Alternative) -> Any:
    """The value ``alt``'s target has in ``case``."""
    if alt.target.startswith("readings."):
        return getattr(case.readings, alt.key)
    _, family, key = alt.target.split(".")
    return getattr(case.weights[family], key)


def alternatives(entries: Sequence[Mapping[str, Any]], source: str, settings: Mapping[str, Any],
                 case: Case) -> tuple[list[Alternative], list[Alternative]]:
    """The plausible alternatives the search tries (those equal to the reading in use left out) and the ones the
    register excludes, each in register order."""
    tried, excluded = [], []
    for e in entries:
        p, x = _entry_alternatives(e, source, settings)
        tried += [a for a in p if current_value(case, a) != a.value]
        excluded += x
    return tried, excluded


Variant = tuple[Alternative, ...]


def variants(tried: Sequence[Alternative], calibration_entries: Iterable[str] = ()) -> list[Variant]:
    """The base (no change), every single alternative, and every pair of alternatives of two different entries
    that are no calibration's (a calibration's alternatives profile it alone: :func:`eligible`)."""
    profiled = set(calibration_entries)
    singles = [(a,) for a in tried]
    pairs = [(a, b) for a, b in itertools.combinations(tried, 2) if a.entry != b.entry and not {a.entry, b.entry} & profiled]
    return [()] + singles + pairs


def eligible(entries: Sequence[str], calibration_entries: Iterable[str]) -> bool:
    """Whether a variant (its register entries) may explain a statement: it changes something, and no
    calibration (a calibration re-fitted explains nothing)."""
    return bool(entries) and not set(entries) & set(calibration_entries)


def calibration_entries(document: Mapping[str, Any]) -> set[str]:
    """The register entries the claims ``document`` declares calibrations of (A1's rho_R, A2's seat side)."""
    return {c["entry"] for c in calibrations(document)}


def variant_name(variant: Variant) -> str:
    return "; ".join(a.label for a in variant) if variant else BASE


def apply(case: Case, variant: Variant) -> Case:
    """``case`` under the alternatives of ``variant``."""
    for alt in variant:
        if alt.target.startswith("readings."):
            case = case.replace(readings=case.readings.replace(**{alt.key: alt.value}))
        else:
            _, family, key = alt.target.split(".")
            case = case.with_weight(family, **{key: alt.value})
    return case


def variant_record(variant: Variant) -> dict:
    """A variant as the study's files write it: its name, the entries it changes, its changes as
    ``target=value`` (:func:`parse_changes` reads them back) and its size."""
    return {"variant": variant_name(variant), "entries": " ".join(a.entry for a in variant),
            "changes": "; ".join(f"{a.target}={a.value!r}" for a in variant), "size": len(variant)}


def parse_changes(text: str) -> list[tuple[str, Any]]:
    """The changes of a variant written by :func:`variants_table` (``target=repr(value)``)."""
    import ast

    out = []
    for part in filter(None, (p.strip() for p in str(text or "").split(";"))):
        target, _, value = part.partition("=")
        out.append((target, ast.literal_eval(value)))
    return out


def apply_changes(case: Case, changes: Iterable[tuple[str, Any]]) -> Case:
    return apply(case, tuple(Alternative("", target, value) for target, value in changes))


# --------------------------------------------------------------------------- the diagnosis


def _frame(verdicts: pd.DataFrame) -> pd.DataFrame:
    """Long verdicts (variant, id, verdict, margin, basis) as a table indexed by (variant, id)."""
    return verdicts.set_index(["variant", "id"]).sort_index()


def _moves(base_margin: float, margin: float, base_verdict: str, verdict: str) -> bool:
    if verdict != base_verdict:
        return True
    if not (math.isfinite(base_margin) and math.isfinite(margin)):
        return base_margin != margin
    return abs(margin - base_margin) > MOVE_TOL * max(1.0, abs(base_margin))


@dataclass(frozen=True)
class Diagnosis:
    """The search's results: per validated row, per variant's whole-ledger effect, the best joint reading."""

    rows: pd.DataFrame  # diagnosis.csv
    effects: pd.DataFrame  # diagnosis_readings.csv
    joint: Mapping[str, Any]
    tried: int  # eligible variants, tried on every row
    excluded: int  # alternatives the register lists as not plausible, not tried


FLIPS_SEPARATOR = " | "  # between variants in flips_under and passes_under (a pair's name holds "; ")


def is_statement_row(rid: str) -> bool:
    """Whether a ledger row is its statement's verdict: the paper-mode row, or the only row of a claim without a road."""
    return "@" not in rid or rid.endswith("@paper")


def diagnose(verdicts: pd.DataFrame, variant_rows: pd.DataFrame, document: Mapping[str, Any], excluded: int = 0) -> Diagnosis:
    """Classify every validated row of the base ledger (variant ``base``) from the search's long verdict table
    (columns variant, id, verdict, margin, basis) and the variants table (variant, entries, size): a failing row
    explained by an eligible variant of net effect at least zero, or unexplained; a reproduced row with the
    eligible variants that turn it."""
    v = _frame(verdicts)
    entries = dict(zip(variant_rows.variant, variant_rows.entries.fillna("").str.split()))
    base = v.loc[BASE]
    profiled = calibration_entries(document)
    singles = [n for n, e in entries.items() if len(e) == 1]
    tried = [n for n, e in entries.items() if eligible(e, profiled) and n in v.index.get_level_values(0)]
    effects = _effects(v, base, entries, profiled)
    net = effects.set_index("variant")["net"]
    rows = []
    for rid in dict.fromkeys(verdicts[verdicts.variant == BASE].id):  # in ledger order
        b = base.loc[rid]
        if b.basis != "validated":
            continue
        movers = [n for n in singles if (n, rid) in v.index and _moves(b.margin, v.loc[(n, rid), "margin"], b.verdict, v.loc[(n, rid), "verdict"])]
        depends = sorted({entries[n][0] for n in movers if entries[n][0] in profiled and v.loc[(n, rid), "verdict"] != b.verdict})
        under = [(n, v.loc[(n, rid)]) for n in tried if (n, rid) in v.index]
        record = {"id": rid, "verdict": b.verdict, "margin": b.margin, "class": REPRODUCED, "explained_by": "",
                  "verdict_under_best": b.verdict, "margin_under_best": b.margin, "best_net_rows": 0, "best_reading": "",
                  "readings_tried": len(tried), "movers": len(movers), "depends_on": " ".join(depends),
                  "flips_under": "", "passes_under": ""}
        if b.verdict == REPRODUCED:
            record["flips_under"] = FLIPS_SEPARATOR.join(n for n, r in under if r.verdict != REPRODUCED)
        else:
            passing = [(n, r) for n, r in under if r.verdict == REPRODUCED]
            explaining = [(n, r) for n, r in passing if net[n] >= 0]
            record["passes_under"] = FLIPS_SEPARATOR.join(n for n, _ in passing)
            if explaining:
                name, best = max(explaining, key=lambda nr: (net[nr[0]], -len(entries[nr[0]]), nr[1].margin))
                record.update({"class": EXPLAINED, "explained_by": name, "best_net_rows": int(net[name])})
            elif under:
                name, best = max(under, key=lambda nr: (nr[1].margin, -len(entries[nr[0]])))
                record["class"] = UNEXPLAINED
            else:
                name, best = "", b
                record["class"] = UNEXPLAINED
            record.update({"verdict_under_best": best.verdict, "margin_under_best": best.margin, "best_reading": name})
        rows.append(record)
    import pandas as pd

    table = pd.DataFrame(rows)
    # among the eligible variants: the most statements reproduced, then the most rows; among equals the smaller
    # change, then the better net effect, then file order
    pool = effects[effects.eligible | (effects.variant == BASE)]
    best_joint = pool.sort_values(["statements_reproduced", "reproduced", "size", "net"], ascending=[False, False, True, False],
                                  kind="stable").iloc[0]
    at_base = effects.set_index("variant").loc[BASE]
    joint = {"variant": best_joint.variant, "reproduced": int(best_joint.reproduced), "partly": int(best_joint.partly),
             "not_reproduced": int(best_joint.not_reproduced), "base_reproduced": int(at_base.reproduced),
             "statements_reproduced": int(best_joint.statements_reproduced),
             "statements_partly": int(best_joint.statements_partly),
             "statements_not_reproduced": int(best_joint.statements_not_reproduced),
             "base_statements_reproduced": int(at_base.statements_reproduced),
             "fixes": best_joint.fixes, "breaks": best_joint.breaks, "net": int(best_joint.net)}
    return Diagnosis(table, effects, joint, tried=len(tried), excluded=excluded)


def _effects(v: pd.DataFrame, base: pd.DataFrame, entries: Mapping[str, list], profiled: set[str]) -> pd.DataFrame:
    """Each variant's effect on the ledger: its verdict counts over the validated rows and over the validated
    statements (paper-mode and road-free rows), and the rows it turns reproduced (``fixes``) and away from
    reproduced (``breaks``) over every row, the calibrated ones included; ``net`` is their difference, and
    ``eligible`` whether the variant may explain a statement (:func:`eligible`)."""
    import pandas as pd

    out = []
    every = base.index
    validated = base[base.basis == "validated"].index
    statements = [r for r in validated if is_statement_row(r)]
    base_ok = set(base[base.verdict == REPRODUCED].index)
    for name, e in entries.items():
        if name not in v.index.get_level_values(0):
            continue  # a variant whose evaluation failed: no verdicts
        rows = v.loc[name].reindex(every)
        ok = set(rows[rows.verdict == REPRODUCED].index)
        fixes, breaks = sorted(ok - base_ok), sorted(base_ok - ok)
        counted, said = rows.loc[validated], rows.loc[statements]
        out.append({"variant": name, "entries": " ".join(e), "size": len(e), "eligible": eligible(e, profiled),
                    "reproduced": int((counted.verdict == REPRODUCED).sum()), "partly": int((counted.verdict == PARTLY).sum()),
                    "not_reproduced": int((counted.verdict == NOT).sum()),
                    "statements_reproduced": int((said.verdict == REPRODUCED).sum()),
                    "statements_partly": int((said.verdict == PARTLY).sum()),
                    "statements_not_reproduced": int((said.verdict == NOT).sum()),
                    "fixes_n": len(fixes), "breaks_n": len(breaks), "net": len(fixes) - len(breaks),
                    "fixes": " ".join(fixes), "breaks": " ".join(breaks)})
    return pd.DataFrame(out)


def slow_active_claims(document: Mapping[str, Any], systems: Mapping[str, Any]) -> list[str]:
    """Ids of the claims that name a slow-active system."""
    out = []
    for c in document["claims"]:
        named = [s for key in SYSTEM_KEYS for s in id_list(c.get(key))]
        if any(systems[s].plant == "slow_active" for s in named if s in systems):
            out.append(c["id"])
    return out


def rho_r_profile(verdicts: pd.DataFrame, variant_rows: pd.DataFrame, document: Mapping[str, Any], systems: Mapping[str, Any],
                  rho_in_use: float) -> pd.DataFrame:
    """Every slow-active row's verdict and margin at each rho_R candidate (the base run at the value in use):
    ``id, claim, mode, rhoR, verdict, margin, basis``."""
    v = verdicts.copy()
    v["claim"] = v.id.str.split("@").str[0]
    v = v[v.claim.isin(slow_active_claims(document, systems))]
    rho = {BASE: float(rho_in_use)}
    for r in variant_rows.itertuples(index=False):
        if r.size == 1 and str(r.changes).startswith("weights.slow_active.rhoR="):
            rho[r.variant] = float(parse_changes(r.changes)[0][1])
    v = v[v.variant.isin(rho)]
    order = {cid: k for k, cid in enumerate(c["id"] for c in document["claims"])}
    v = v.assign(rhoR=v.variant.map(rho), mode=v.id.str.split("@").str[1].fillna(""), order=v.claim.map(order))
    v = v.sort_values(["order", "id", "rhoR"], kind="stable")  # claims in file order
    return v[["id", "claim", "mode", "rhoR", "verdict", "margin", "basis"]].reset_index(drop=True)


def joint_rho_r(profile: pd.DataFrame, groups: Mapping[str, Sequence[str]]) -> pd.DataFrame:
    """For each mode and each group of claims (``{"Fig 6": [ids], "conclusion 1": [ids]}``): the rho_R
    candidates at which every row of the group is reproduced, and at which every group is at once."""
    import pandas as pd

    rows = []
    wanted = {i for ids in groups.values() for i in ids}
    for mode, sub in profile.groupby("mode", sort=False):
        if not sub.claim.isin(wanted).any():
            continue  # rows without a mode (tables, the bump): no claim of the groups
        ok = {}
        for name, ids in groups.items():
            part = sub[sub.claim.isin(ids)]
            per_rho = part.groupby("rhoR").verdict.apply(lambda s: bool((s == REPRODUCED).all()))
            ok[name] = set(per_rho[per_rho].index)
            rows.append({"mode": mode, "group": name, "rows": int(part.id.nunique()), "rhoR_all_reproduced": " ".join(f"{r:g}" for r in sorted(ok[name]))})
        together = set.intersection(*ok.values()) if ok else set()
        rows.append({"mode": mode, "group": " and ".join(groups), "rows": int(sub[sub.claim.isin([i for g in groups.values() for i in g])].id.nunique()),
                     "rhoR_all_reproduced": " ".join(f"{r:g}" for r in sorted(together))})
    return pd.DataFrame(rows)



def calibration_groups(document: Mapping[str, Any]) -> dict[str, list[str]]:
    """The claims whose joint fit by one rho_R the report answers: the calibration's fit and held-out claims."""
    from .claims_file import searched_calibration

    cal = searched_calibration(document)
    return {"fit": list(cal.get("fit", [])), "held out": list(cal.get("held_out", []))}


def search_results(verdicts: pd.DataFrame, members: pd.DataFrame, document: Mapping[str, Any],
                   register: Sequence[Mapping[str, Any]], register_source: str, settings: Mapping[str, Any],
                   systems: Mapping[str, Any]) -> dict:
    """Everything the reading search writes, from its chunks' long verdicts (variant, id, ...) and members
    (variant, entries, changes, size, status, reason): the diagnosis of every validated row, each variant's
    effect on the ledger, the rho_R profile and its joint fits, and a summary. ``settings``: the run's
    (vehicle, road and weights files, readings, rho_r_candidates)."""
    from ..model.case import Case

    base = Case.from_files(settings["vehicle"], settings["road"], settings["weights"],
                           Readings.from_mapping(settings.get("readings"), "config"))
    entries = set(" ".join(members["entries"].fillna("")).split())
    _, excluded = alternatives([e for e in register if e["id"] in entries or "search" not in e], register_source, settings, base)
    members = members.copy()
    members["entries"] = members["entries"].fillna("")
    ok = members[members.status == "ok"]
    d = diagnose(verdicts, ok, document, len(excluded))
    profile = rho_r_profile(verdicts, ok, document, systems, base.weights["slow_active"].rhoR)
    joint = joint_rho_r(profile, calibration_groups(document))
    rows = d.rows
    failing = rows[rows.verdict != REPRODUCED]
    reproduced = rows[rows["class"] == REPRODUCED]
    summary = {"variants": len(members), "failed": int((members.status != "ok").sum()), "alternatives": int((members["size"] == 1).sum()),
               "eligible": d.tried, "excluded": [f"{a.text} ({a.why})" for a in excluded],
               "validated": len(rows), "reproduced": len(reproduced),
               "fragile": int((reproduced.flips_under.fillna("") != "").sum()),
               "explained": int((rows["class"] == EXPLAINED).sum()), "unexplained": int((rows["class"] == UNEXPLAINED).sum()),
               "passing_under_some": int((failing.passes_under.fillna("") != "").sum()),
               "failing": len(failing), "joint": dict(d.joint), "rho_in_use": float(base.weights["slow_active"].rhoR)}
    return {"diagnosis": rows, "effects": d.effects, "profile": profile, "joint": joint, "variants": members,
            "verdicts": verdicts, "summary": summary}


NOT_DIAGNOSED = "not diagnosed"


def matched_to_ledger(diagnosis: pd.DataFrame, ledger: pd.DataFrame) -> pd.DataFrame:
    """The snapshot's diagnosis of today's ledger: one row per validated ledger row, in ledger order. A row that
    is reproduced today is ``reproduced``; a failing row takes the snapshot's diagnosis when the snapshot judged
    it the same way, and is ``not diagnosed`` otherwise (the snapshot predates the verdict: it is stale)."""
    snap = diagnosis.set_index("id")
    out = []
    for r in ledger[ledger.basis == "validated"].itertuples(index=False):
        base = {"id": r.id, "verdict": r.verdict, "margin": float(r.margin)}
        if r.id in snap.index and snap.loc[r.id, "verdict"] == r.verdict:
            out.append({**snap.loc[r.id].to_dict(), **base})
        elif r.verdict == REPRODUCED:
            out.append({**base, "class": REPRODUCED})
        else:
            out.append({**base, "class": NOT_DIAGNOSED})
    import pandas as pd

    return pd.DataFrame(out, columns=list(dict.fromkeys(["id", "verdict", "margin", "class", *diagnosis.columns])))
