"""The report a reader finishes: one document model for both formats, a summary on page 1, a short body, tables
that fit the page, units and labels, a data dictionary that validates."""

from __future__ import annotations

import re
import shutil
import subprocess

import pandas as pd
import pytest
import yaml

from conftest import ROOT
from halfcar.presentation.document import Blocks, Column, Table, outline, parse, to_latex, to_markdown

BODY_PAGES = 12


def test_one_body_renders_both_formats_with_the_same_content():
    blocks = Blocks()
    table = Table(pd.DataFrame({"a": ["$\\rho_R$", "x_1"], "b": [1.5, 2.0]}), (Column("a", "name"), Column("b", "value, m")))
    text = ("## First {#first}\n\nA *word*, `code/path_x`, $\\alpha v$ and [a link](#first).\n\n- one\n- two\n\n"
            + blocks.table(table) + "\n$$\nJ = E[x^2]\n$$\n")
    doc = parse(text, blocks.objects)
    md, tex = to_markdown(doc, "T"), to_latex(doc, "T", "\\documentclass{article}")
    assert "## First" in md and "\\section{First}\\label{first}" in tex
    assert "\\emph{word}" in tex and "$\\alpha v$" in tex and "\\hyperref[first]{a link}" in tex
    assert "x\\_1" in tex and "| x_1 | 2 |" in md
    kinds = [k for k, _ in outline(doc)]
    assert kinds == ["heading", "text", "item", "item", "table"]


def headings_md(text):
    return [re.sub(r"\s+", " ", line.lstrip("#").strip()) for line in text.splitlines() if re.match(r"^#{2,4} ", line)]


def headings_tex(text):
    out = []
    for m in re.finditer(r"\\(?:sub){0,2}section\{(.*?)\}(?:\\label\{[^}]*\})?\n", text):
        out.append(m.group(1).replace("\\'e", "é").replace("\\_", "_").replace("\\%", "%"))
    return out


@pytest.mark.workflow
def test_markdown_and_latex_carry_the_same_sections(built_project):
    md = (built_project / "report/report.md").read_text()
    tex = (built_project / "report/report.tex").read_text()
    plain = lambda h: re.sub(r"\$\\?([A-Za-z_]+)\$", r"\1", h).replace("$", "")  # noqa: E731  math as its letters
    assert [plain(h) for h in headings_md(md)] == [plain(h) for h in headings_tex(tex)]
    assert len(headings_md(md)) >= 15
    # The same tables with the same rows: the LaTeX splits a long or wide table into side-by-side parts, which add up to
    # the Markdown's; the first is the verdict matrix, a row per statement of the ledger.
    md_rows, tex_rows = table_rows_md(md), table_rows_tex(tex)
    merged = []
    for rows in tex_rows:
        if merged and sum(merged[-1]) < md_rows[len(merged) - 1]:
            merged[-1].append(rows)
        else:
            merged.append([rows])
    assert [sum(parts) for parts in merged] == md_rows and len(md_rows) >= 15
    claims = pd.read_csv(built_project / "report/tables/claims.csv")
    assert md_rows[0] == claims.id.str.split("@").str[0].nunique()


def table_rows_md(text: str) -> list[int]:
    """The body rows of each Markdown table (a run of lines starting with |, less the header and its rule)."""
    out, rows = [], 0
    for line in text.splitlines() + [""]:
        if line.startswith("|"):
            rows += 1
        elif rows:
            out.append(rows - 2)
            rows = 0
    return out


def table_rows_tex(text: str) -> list[int]:
    """The body rows (lines ending in \\\\ after the head) of each tabular or longtable."""
    out = []
    for m in re.finditer(r"\\begin\{(tabular|longtable)\}.*?\\end\{\1\}", text, re.S):
        body = m.group(0)
        body = body.split("\\endfoot")[-1] if "\\endfoot" in body else body.split("\\midrule", 1)[1]
        out.append(sum(1 for line in body.splitlines() if line.rstrip().endswith("\\\\")))
    return out


@pytest.mark.workflow
def test_the_pdf_has_a_summary_page_a_short_body_and_no_overfull_lines(built_project):
    pdf = built_project / "report/report.pdf"
    if not pdf.exists() or shutil.which("pdftotext") is None:
        pytest.skip("no pdflatex or poppler on this machine")
    log = (built_project / "report/build/report.log").read_text(errors="ignore")
    assert "Overfull \\hbox" not in log, [line for line in log.splitlines() if "Overfull" in line][:5]
    pages = []
    for k in range(1, 200):
        proc = subprocess.run(["pdftotext", "-f", str(k), "-l", str(k), str(pdf), "-"], capture_output=True, text=True)
        if proc.returncode != 0 or (not proc.stdout.strip() and k > 1 and not pages[-1].strip()):
            break
        pages.append(proc.stdout)
    first = pages[0]
    assert "Headline." in first and "Abbreviations." in first and "SA: slow-active" in first and "Main findings." in first
    appendix = next(k for k, text in enumerate(pages, 1) if re.search(r"^A\s+The claims ledger", text, flags=re.M))
    assert appendix - 1 <= BODY_PAGES, f"the body runs to page {appendix - 1}"


@pytest.mark.workflow
def test_no_internal_id_in_the_prose(built_project):
    """System ids, reading values and column names stay in the tables' data, never in sentences or table cells."""
    md = (built_project / "report/report.md").read_text()
    prose = "\n".join(line for line in md.splitlines() if not line.startswith(("<a id", "![")))
    prose = re.sub(r"`[^`]*`", "", prose)  # file names and settings in code spans are named as such
    for pattern in (r"\b(?:sa|fa)_ic\w*", r"eq56_literal", r"_impr_pct", r"closed_loop_transpose", r"weighted_acceleration",
                    r"driver_side", r"slow_active\.", r"\bnan\b"):
        hits = re.findall(pattern, prose)
        assert not hits, (pattern, hits[:5])


def body_prose(md: str) -> str:
    """The report's sentences before the appendices: its paragraphs and bullets, no table rows, anchors or figures."""
    body = md.split('<a id="ledger"></a>')[0]
    return "\n".join(line for line in body.splitlines() if not line.startswith(("|", "<a id", "![")))


@pytest.mark.workflow
def test_no_claim_id_or_commit_hash_in_the_body_prose(built_project):
    md = (built_project / "report/report.md").read_text()
    prose = body_prose(md)
    ids = [c["id"] for c in yaml.safe_load((ROOT / "data/paper/claims.yaml").read_text())["claims"]]
    assert not [i for i in ids if re.search(rf"(?<![\w-]){re.escape(i)}(?![\w-])", prose)]
    assert "@paper" not in prose and "@exact" not in prose
    hashes = [h for h in re.findall(r"\b[0-9a-f]{7,40}\b", prose) if re.search(r"[a-f]", h) and re.search(r"[0-9]", h)]
    assert not hashes, hashes
    assert md.count("](#claim-") >= len(ids)  # every statement's name links to its ledger row


@pytest.mark.workflow
def test_the_summary_s_numbers_are_the_tables(built_project):
    """The headline counts statements as statements.csv classes them; the readings tried for the HPA gap are the same
    number on page 1 and in the register."""
    md = (built_project / "report/report.md").read_text()
    st = pd.read_csv(built_project / "report/tables/statements.csv", keep_default_na=False)
    counted = st[st["class"] != "calibrated"]
    n = {c.split()[0]: int((counted["class"] == c).sum()) for c in ("reproduced", "ambiguous", "contradicts the paper's model")}
    are = lambda k, verb: f"{verb if k == 1 else {'is': 'are', 'contradicts': 'contradict'}[verb]}"  # noqa: E731
    assert (f"**{n['reproduced']} of the paper's {len(counted)} checkable statements are reproduced**, **{n['ambiguous']} "
            f"{are(n['ambiguous'], 'is')} ambiguous**") in md.replace("\n", " ")
    assert f"**{n['contradicts']} {are(n['contradicts'], 'contradicts')} the paper's own model**" in md.replace("\n", " ")
    assert f"{int((st['class'] == 'calibrated').sum())} more are calibrated" in md
    reproduced = counted[counted["class"] == "reproduced"]
    roads = reproduced[reproduced.verdict_exact != ""]
    assert (f"{int((roads.verdict_exact == 'reproduced').sum())} of the {len(roads)} reproduced statements that depend on the road "
            "still hold") in md
    hpa = pd.read_csv(built_project / "report/tables/hpa_readings.csv")
    tried = int((hpa.reading != "seat distance").sum())
    register = pd.read_csv(built_project / "report/tables/ambiguities.csv").set_index("id")
    assert f"none of the {tried} readings tried" in md and f"Of {tried} readings tried" in register.loc["A9", "effect"]


@pytest.mark.workflow
def test_the_data_dictionary_describes_and_validates_every_table(built_project):
    frictionless = pytest.importorskip("frictionless")
    folder = built_project / "report/tables"
    package = frictionless.Package(str(folder / "datapackage.json"))
    described = {r.path for r in package.resources}
    assert described == {p.name for p in folder.glob("*.csv")}
    for resource in package.resources:
        for field in resource.schema.fields:
            assert field.to_descriptor().get("unit"), (resource.path, field.name)  # a unit, or "-" for dimensionless
    report = frictionless.validate(str(folder / "datapackage.json"))
    assert report.valid, report.flatten(["rowNumber", "fieldName", "type", "note"])[:10]


def test_the_report_names_the_commit_its_benchmarks_were_measured_at():
    from halfcar.presentation.report import bench_commit

    at = lambda sha, dirty=False: {"environment": {"git": {"commit": sha, "dirty": dirty}}, "summary": "..."}  # noqa: E731
    assert bench_commit({"engine": at("0123456789ab"), "pipeline": at("0123456789ab")}) == "commit 0123456"
    assert bench_commit({"engine": at("0123456789ab", True)}) == "commit 0123456 with uncommitted changes"
    assert bench_commit({"engine": at("0123456789ab"), "pipeline": at("fedcba987654")}) == "an unrecorded commit"
    assert bench_commit({"engine": {"summary": "an older snapshot"}}) == bench_commit({}) == "an unrecorded commit"


def _mc_paragraph(md: str) -> str:
    start = md.index("### The time-domain Monte Carlo")
    return md[start:md.index("\n\n|", start)]


@pytest.mark.workflow
def test_the_monte_carlo_paragraph_counts_what_the_tables_hold(built_project):
    """The rendered paragraph against monte_carlo_v20.csv: each route's simulated seconds are its per-system totals
    summed once per system (a system's five criterion rows repeat them), its replicate counts the least and most per
    system, and its intervals the rows that hold the frequency value."""
    import re

    md = (built_project / "report/report.md").read_text()
    text = _mc_paragraph(md)
    mc = pd.read_csv(built_project / "report/tables/monte_carlo_v20.csv")
    systems = mc.drop_duplicates("system")
    for replicates, seconds, low, high in (("replicates", "duration_s", "ci_low", "ci_high"),
                                           ("eom_replicates", "eom_duration_s", "eom_ci_low", "eom_ci_high")):
        counts = f"{systems[replicates].min()} to {systems[replicates].max()} "
        total = f"{systems[seconds].sum():,.0f} s simulated"
        inside = ((mc.rms_frequency >= mc[low]) & (mc.rms_frequency <= mc[high])).sum()
        assert counts in text and total in text and f"{inside} of {len(mc)} pooled intervals" in text, (counts, total, inside)
    both = systems.duration_s.sum() + systems.eom_duration_s.sum()
    assert f"({both:,.0f} s by both routes)" in text
    assert not re.search(r"\b8 independent replicates each\b", text) and f"{mc.duration_s.sum():,.0f}" not in text


def test_the_monte_carlo_summary_counts_each_system_once():
    """Five criterion rows per system carry the system's replicate count and seconds: summed once, not five times."""
    from halfcar.presentation.report import monte_carlo_summary

    rows = []
    for system, reps, seconds in (("a", 8, 100.0), ("b", 47, 900.0)):
        for c in ("FTD", "RTD", "FSD", "RSD", "HPA"):
            rows.append({"system": system, "criterion": c, "seed": f"1/{system}", "rms_frequency": 1.0, "rms_time": 1.0,
                         "ci_low": 0.99, "ci_high": 1.01, "replicates": reps, "duration_s": seconds, "dt_s": 0.007,
                         "rms_eom": 1.02, "eom_ci_low": 1.01, "eom_ci_high": 1.03, "eom_replicates": reps + 1,
                         "eom_duration_s": seconds + 10, "eom_dt_s": 0.005})
    out = monte_carlo_summary(pd.DataFrame(rows), None)
    assert out["main"]["seconds"] == "1,000" and out["eom"]["seconds"] == "1,020" and out["total_s"] == "2,020"
    assert out["main"]["replicates"] == "8 to 47" and out["eom"]["replicates"] == "9 to 48"
    assert out["main"]["inside"] == 10 and out["eom"]["inside"] == 0 and out["n"] == 10 and out["seeds"] == 2
    assert out["main"]["dt"] == "7.00 ms" and out["pade"] is None
