"""The reports of studies: what a population of cars or of readings says, in Markdown."""

from __future__ import annotations

from typing import Any, Mapping

from .tables import markdown_table


def diagnosis_markdown(name: str, results: Mapping[str, Any], record: Mapping[str, Any]) -> str:
    """The reading search's report: the classes of the failing rows, the best joint reading, the rho_R profile."""
    s = results["summary"]
    j = s["joint"]
    rows = results["diagnosis"]
    failing = rows[rows["class"] != "reproduced"]
    lines = [f"# Study {name}: the reading search", "",
             f"{s['variants']} variants of the ambiguity register's readings ({s['alternatives']} plausible alternatives, alone and "
             f"in pairs of two entries; {s['failed']} variants failed to evaluate), each a full ledger of the paper's car.", "",
             f"Of the {s['validated']} validated rows, {s['reproduced']} are reproduced, {s['explained']} are explained by an "
             f"alternative reading and {s['unexplained']} are unexplained.", "",
             "Not tried (the register's reasons): " + ("; ".join(s["excluded"]) or "none") + ".", "",
             f"Best joint reading: {j['variant']}, {j['reproduced']} validated rows reproduced (against {j['base_reproduced']}).", "",
             "## Failing rows", "",
             markdown_table(failing, ["id", "verdict", "class", "explained_by", "verdict_under_best", "margin_under_best", "readings_tried"],
                            spec=".3g"), "",
             "## Can one rho_R meet them together?", "", markdown_table(results["joint"]), "",
             "![rho_R profile](rho_r_profile.png)", "",
             f"Git commit {record['git']['commit']}{' with uncommitted changes' if record['git']['dirty'] else ''}.", ""]
    return "\n".join(lines)
