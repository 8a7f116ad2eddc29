"""The pipeline end to end, in scratch copies of the project."""

import hashlib
import json
import os
import re
import shutil
import subprocess
import sys
from dataclasses import asdict
from pathlib import Path

import numpy as np
import pandas as pd
import pytest
import yaml

from support import independent as ind
from conftest import ROOT, copy_project, snakemake
from support.project import dry_run
from halfcar.evidence.claims import Tables, check_claims
from halfcar.evidence.wording import load_rules
from halfcar.glue.dag import Plan
from halfcar.glue.provenance import sha256
from halfcar.glue.settings import DATA_FILE_KEYS
from halfcar.model.systems import parse_table

pytestmark = pytest.mark.workflow
CONFIG = yaml.safe_load(Path("workflow/config.yaml").read_text()) if Path("workflow/config.yaml").exists() else None


def outputs(root: Path) -> dict:
    files = sorted(root.glob("report/tables/*")) + sorted(root.glob("figures/*.p*")) + \
        [root / "report/report.md", root / "report/report.tex", root / "report/provenance.json"] + sorted(root.glob("report/report.pdf"))
    return {str(p.relative_to(root)): hashlib.sha256(p.read_bytes()).hexdigest() for p in files}


def figure_size(png: Path, pdf: Path) -> tuple[tuple[int, int], tuple[float, float], int]:
    """The PNG's pixels (its IHDR chunk), the PDF's page size in points (its MediaBox) and its page count."""
    import re
    import struct

    head = png.read_bytes()[:24]
    assert head[:8] == b"\x89PNG\r\n\x1a\n" and head[12:16] == b"IHDR", png
    body = pdf.read_bytes()
    assert body.startswith(b"%PDF-"), pdf
    box = re.search(rb"/MediaBox\s*\[\s*0\s+0\s+([\d.]+)\s+([\d.]+)\s*\]", body)
    return struct.unpack(">II", head[16:24]), (float(box.group(1)), float(box.group(2))), len(re.findall(rb"/Type\s*/Page\b", body))


def test_full_build_produces_every_output(built_project):
    """Every figure of the figure table as a PNG and a one-page PDF of the same figure: the report's text width of
    7.2 in (1080 px at 150 dpi, 518.4 pt), the PNG's height the PDF's at 150 dpi; the report and its provenance, which
    names every data file with its SHA-256; and the tables' columns."""
    config = yaml.safe_load((built_project / "workflow/config.yaml").read_text())
    plan = Plan(config, str(built_project / "workflow/figures.yaml"))
    assert len(plan.figures) >= 13
    for f in plan.figures:
        png, pdf = (built_project / p for p in plan.figure_paths(f))
        (width, height), (points_w, points_h), pages = figure_size(png, pdf)
        assert (width, points_w, pages) == (1080, 518.4, 1) and abs(height - points_h * 150 / 72) <= 1, (f.file, height, points_h)
    assert (built_project / "report/report.md").read_text().startswith("# halfcar-preview")
    assert (built_project / "report/report.tex").read_text().startswith("\\documentclass")
    prov = json.loads((built_project / "report/provenance.json").read_text())
    assert prov["run"] == "paper" and set(prov["data_files"]) == set(DATA_FILE_KEYS)
    for key, entry in prov["data_files"].items():
        assert entry == {"path": config[key], "sha256": sha256(built_project / config[key])}, key
    t = built_project / "report/tables"
    assert list(pd.read_csv(t / "table4_passive_modes.csv").columns) == ["mode", "wn_rad_s", "zeta", "real", "imag"]
    t5 = pd.read_csv(t / "table5_passive_rms.csv")
    assert list(t5.columns) == ["criterion", "unit", "rms"] and list(t5.criterion) == ["FTD", "RTD", "FSD", "RSD", "HPA"]
    rms = pd.read_csv(t / "rms_v20.csv")
    assert set(rms["mode"]) == {"paper", "pade", "exact"} and len(rms) == 3 * len(plan.systems)
    assert list(rms.columns[:3]) == ["system", "mode", "preview_s"]
    ep = pd.read_csv(t / "exact_preview_v20.csv")
    assert set(ep["mode"]) == {"exact", "pade"} and set(ep.preview_s) == {0.0, 0.2}
    assert {"sa_ic_crx", "sa_ic_crx_la", "fa_ic_crx", "fa_ic_crx_la"} <= set(ep.system)
    mc = pd.read_csv(t / "monte_carlo_v20.csv")
    assert list(mc.columns[:6]) == ["system", "criterion", "rms_frequency", "rms_time", "ci_low", "ci_high"]
    assert {"seed", "replicates", "duration_s", "dt_s", "rms_eom", "eom_ci_low", "eom_ci_high", "eom_replicates", "eom_duration_s",
            "eom_dt_s", "rms_design_road", "design_road_gap", "design_road_gap_eom"} <= set(mc.columns)
    assert list(pd.read_csv(t / "monte_carlo_replicates_v20.csv").columns) == \
        ["system", "criterion", "route", "replicate", "seed", "rms", "ci_low", "ci_high", "inside"]
    assert set(pd.read_csv(t / "monte_carlo_coverage_v20.csv").route) == {"main", "eom"}
    ac = pd.read_csv(t / "actuator_cost_v20.csv")
    assert set(ac.system) == {s for s, v in plan.systems.items() if v.controlled}
    assert {"force_rms_N", "stroke_rms_m", "stroke_rate_rms_m_s", "power_mean_W", "power_rms_W"} <= set(ac.columns)
    po = pd.read_csv(t / "pade_order_v20.csv")
    assert set(po.pade_order) == set(range(0, 7))


def test_monte_carlo_intervals_hold_the_frequency_values(built_project):
    """Both routes: every pooled half-width within the target; every frequency value within 1.8 pooled half-widths
    (about a 99.9 % interval for 32 paths: 130 intervals at 95 % leave some outside by chance, the table says how many); the
    replicates' coverage consistent with the nominal level (its Wilson interval, which takes the five criteria of a
    replicate as independent and so is a little too narrow, within a percentage point of it); seeds one per system."""
    mc = pd.read_csv(built_project / "report/tables/monte_carlo_v20.csv")
    settings = yaml.safe_load((built_project / "workflow/config.yaml").read_text())["monte_carlo"]
    for est, low, high in (("rms_time", "ci_low", "ci_high"), ("rms_eom", "eom_ci_low", "eom_ci_high")):
        half = (mc[high] - mc[low]) / 2
        assert (half / mc[est]).max() <= settings["target_halfwidth"]
        assert ((mc.rms_frequency - mc[est]).abs() <= 1.8 * half).all(), mc
    coverage = pd.read_csv(built_project / "report/tables/monte_carlo_coverage_v20.csv")
    assert ((coverage.wilson_low - 0.01 <= coverage.confidence) & (coverage.confidence <= coverage.wilson_high + 0.01)).all(), coverage
    replicates = pd.read_csv(built_project / "report/tables/monte_carlo_replicates_v20.csv")
    assert replicates.groupby(["system", "route"]).replicate.nunique().min() >= settings["replicates"]
    seeds = mc.groupby("system").seed.first()
    assert seeds.nunique() == len(seeds) and all(s.startswith(f"{settings['seed']}/") for s in seeds)


def test_the_second_route_differs_from_a_pade_designs_own_road_by_the_pade_error(built_project, systems):
    """The Padé designs on the true delay (issue 32): the second route's difference from the design's own road (mode
    paper) against the frequency domain's, exact minus paper, within 1.8 pooled half-widths (as above); where that
    difference exceeds the interval's width, the interval excludes zero (the route sees the Padé error). Measured at
    the build's seeds: 20 of 20 hold, 8 of 8 large ones excluded from zero. The design road is mode paper of the RMS
    table, and the gap columns are the RMS columns' differences."""
    mc = pd.read_csv(built_project / "report/tables/monte_carlo_v20.csv")
    rms = pd.read_csv(built_project / "report/tables/rms_v20.csv")
    paper = rms[rms["mode"] == "paper"].set_index("system")
    for r in mc.itertuples():
        assert r.rms_design_road == pytest.approx(paper.loc[r.system, r.criterion], rel=1e-6)
        assert r.design_road_gap == pytest.approx(r.rms_frequency - r.rms_design_road, rel=1e-6, abs=1e-12)
        assert r.design_road_gap_eom == pytest.approx(r.rms_eom - r.rms_design_road, rel=1e-6, abs=1e-12)
    pade = mc[mc.system.isin([sid for sid, s in systems.items() if s.wheelbase == "pade"])]
    half = (pade.design_road_gap_eom_high - pade.design_road_gap_eom_low) / 2
    assert ((pade.design_road_gap - pade.design_road_gap_eom).abs() <= 1.8 * half).all()
    large = pade[pade.design_road_gap.abs() > 2 * half]
    assert len(large) == 8 and ((large.design_road_gap_eom_low > 0) | (large.design_road_gap_eom_high < 0)).all(), large


def test_exact_preview_table_agrees_with_an_independent_implementation(built_project):
    """exact_preview_v20.csv, fully active family (exact road), against tests/support/independent.py's exact-preview law
    (its own design and preview, 2000 points over 0.1-30 Hz against the pipeline's 4000): each RMS to 1e-6 relative.
    Measured: about 1e-10 between the computations (halfcar.analysis.evaluation.evaluate against independent.exact_preview_rms)
    and at most 4e-10 from the table, whose 10 significant digits (FLOAT_FORMAT) round by up to 5e-10."""
    root = built_project
    car = yaml.safe_load((root / "data/paper/vehicle.yaml").read_text())
    road = yaml.safe_load((root / "data/paper/road.yaml").read_text())
    w = yaml.safe_load((root / "data/paper/weights.yaml").read_text())["fully_active"]
    ep = pd.read_csv(root / "report/tables/exact_preview_v20.csv").set_index(["system", "mode", "preview_s"])
    for sid, tp in (("fa_ic_crx", 0.0), ("fa_ic_crx_la", 0.0), ("fa_ic_crx_la", 0.2)):
        theirs = ind.exact_preview_rms(car, w, road["alpha"], road["sigma2"], 20.0, tp)
        for c, value in theirs.items():
            assert ep.loc[(sid, "exact", tp), c] == pytest.approx(value, rel=1e-6), (sid, tp, c)


def test_a_second_clean_build_with_the_profile_is_byte_identical(built_project, tmp_path):
    """The shared build is plain `snakemake -c2` (as make runs it); a second clean build with the local profile
    (workflow/profiles/default, which sets the cores and a shorter output only) gives the same bytes, and each tree
    is up to date for the other way of running: the profile changes nothing but what is printed."""
    other = copy_project(tmp_path / "again")
    proc = snakemake(other, "--workflow-profile", "workflow/profiles/default", "all")
    assert "Using workflow specific profile workflow/profiles/default" in proc.stdout + proc.stderr
    a, b = outputs(built_project), outputs(other)
    assert a.keys() == b.keys() and len(a) > 40
    differing = [k for k in a if a[k] != b[k]]
    assert not differing, differing
    for tree, profile in ((other, []), (built_project, ["--workflow-profile", "workflow/profiles/default"])):
        dry = snakemake(tree, "-c2", "-n", *profile)
        assert "Nothing to be done" in dry.stdout + dry.stderr, (dry.stdout + dry.stderr)[-2000:]


# Imported at every Python start in the child processes: records each Riccati solve in $HALFCAR_RICCATI_LOG.
RICCATI_SPY = """
import os, scipy.linalg
_solve = scipy.linalg.solve_continuous_are
def _recorded(*args, **kwargs):
    with open(os.environ["HALFCAR_RICCATI_LOG"], "a") as log:
        log.write("solve_continuous_are\\n")
    return _solve(*args, **kwargs)
scipy.linalg.solve_continuous_are = _recorded
"""


def test_no_op_rerun_does_nothing_and_solves_nothing(built_project, tmp_path):
    """On an up-to-date tree neither the parse nor anything else solves a Riccati equation (the preflight is a job)."""
    spy = tmp_path / "spy"
    spy.mkdir()
    (spy / "sitecustomize.py").write_text(RICCATI_SPY)
    log = tmp_path / "riccati.log"
    env = {"PYTHONPATH": str(spy), "HALFCAR_RICCATI_LOG": str(log)}
    # The spy sees a solve when there is one: the package's design routine goes through it.
    probe = ("import sys; sys.path.insert(0, 'tests'); from conftest import DATA; from halfcar.model.case import Case; "
             "from halfcar.model.params import load_road, load_vehicle, load_weights; from halfcar.control.synthesis import design; "
             "design('sa_ic', Case(load_vehicle(DATA / 'vehicle.yaml'), load_road(DATA / 'road.yaml'), "
             "load_weights(DATA / 'weights.yaml')).at(20.0))")
    subprocess.run([sys.executable, "-c", probe], cwd=ROOT, check=True,
                   env={**os.environ, **env, "PYTHONPATH": f"{spy}{os.pathsep}{ROOT / 'src'}"})
    assert log.read_text().count("solve_continuous_are") >= 1, "the spy missed a solve"
    log.unlink()

    proc = snakemake(built_project, "-c2", env=env)
    assert "Nothing to be done" in proc.stdout + proc.stderr
    assert not log.exists(), f"a no-op run solved {log.read_text().count(chr(10))} Riccati equations"


@pytest.mark.parametrize("config", [[], ["--config", "fanout=per_system"]])
def test_snakemake_lint_is_clean(tmp_path, config):
    """`snakemake --lint` finds nothing, for the local and the cluster fan-out (no absolute paths, the rules'
    helpers in common.smk, ...)."""
    root = copy_project(tmp_path / "lint")
    proc = snakemake(root, "--lint", *config, check=False)
    assert proc.returncode == 0 and "Congratulations" in proc.stdout + proc.stderr, (proc.stdout + proc.stderr)[-3000:]


def test_one_figure_needs_only_its_own_inputs(tmp_path):
    """A figure's job reads only the tables of the jobs it needs: Fig 6 needs the speed sweeps (their job also writes
    the preview sweeps) and what they need, not Fig 8's RMS table, and its job draws the other figure of the speed
    sweeps beside it; Fig 9 needs the bump simulation, not the Monte Carlo."""
    root = copy_project(tmp_path / "fig6")
    jobs, text = dry_run(root, "figures/fig6_rsd_vs_speed.png", "-c2")
    assert jobs == {"passive", "sweeps", "figures_sweeps"}, jobs
    assert "figures fig6_rsd_vs_speed, fig_exact_preview_speed" in text
    jobs, _ = dry_run(root, "figures/fig9_bump_response.png", "-c2")
    assert jobs == {"passive", "simulate", "figures_simulate"}, jobs
    jobs, _ = dry_run(root, "figures/fig6_rsd_vs_speed.png", "-c2", "--config", "fanout=per_system")
    assert jobs == {"passive", "speed_sweep", "figure_fig6"}, jobs  # on a cluster: a job a figure


def test_a_new_system_row_reaches_the_rms_table_and_changes_no_paper_claim(built_project, tmp_path):
    """A new variant is one row of the systems table: it is designed and evaluated like the others, it is drawn
    in no figure until a figure row names it, and the paper's claims, which name their systems, stay as they are."""
    root = copy_project(tmp_path / "newrow")
    table = root / "src/halfcar/model/systems.yaml"
    table.write_text(table.read_text() + "- {id: sa_ic_cr_copy, label: SA+IC+Cr (copy), plant: slow_active, wheelbase: pade, "
                     "look_ahead: false}\n")
    jobs, _ = dry_run(root, "report/tables/rms_v20.csv", "-c2")
    assert jobs == {"passive", "nominal"}
    snakemake(root, "report/tables/rms_v20.csv", "-c2")
    rms = pd.read_csv(root / "report/tables/rms_v20.csv").set_index(["system", "mode"])
    for mode in ("paper", "pade", "exact"):
        assert np.allclose(rms.loc[("sa_ic_cr_copy", mode)].to_numpy(float), rms.loc[("sa_ic_cr", mode)].to_numpy(float))
    # the ledger of the paper's claims on the new RMS table: the same rows, values and verdicts as the built one
    systems = parse_table(yaml.safe_load(table.read_text()), str(table))
    built = built_project / "report/tables"
    sweeps = {kind: sorted(str(p) for p in (built_project / "data/derived/sweeps").glob(f"{kind}_*.csv")) for kind in ("speed", "preview")}
    tables = Tables.from_files(systems, built / "table4_passive_modes.csv", built / "table5_passive_rms.csv",
                               root / "report/tables/rms_v20.csv", built_project / "data/derived/spectra/psd_v20.npz",
                               sweeps["speed"], sweeps["preview"], built / "bump_peaks.csv")
    ledger = check_claims(yaml.safe_load((ROOT / "data/paper/claims.yaml").read_text()), tables,
                          load_rules(ROOT / "data/paper/wording_rules.yaml"))
    before = pd.read_csv(built / "claims.csv")
    assert list(ledger.id) == list(before.id) and "sa_ic_cr_copy" not in " ".join(ledger.note.astype(str))
    assert list(ledger.verdict) == list(before.verdict) and list(ledger.reproduced_value.astype(str)) == list(before.reproduced_value.astype(str))


def test_a_changed_setting_reruns_the_rules_that_read_it_and_no_other(built_project, tmp_path):
    """Snakemake's params trigger: the rho_R search grid is read by the calibration alone (and by the report, which
    records every setting): those two rerun, then the PDF; set back, nothing is left to do, and nothing was written
    by the dry runs."""
    root = tmp_path / "setting"
    shutil.copytree(built_project, root, symlinks=True)
    config = root / "workflow/config.yaml"
    config.write_text(config.read_text().replace("search_n_freq: 600", "search_n_freq: 500", 1))
    ours = lambda: sorted(p.relative_to(root) for p in root.rglob("*") if p.relative_to(root).parts[0] != ".snakemake")  # noqa: E731
    before = ours()
    jobs, _ = dry_run(root, "-c2")
    assert jobs - {"pdf"} == {"calibration", "report", "all"}, jobs
    config.write_text(config.read_text().replace("search_n_freq: 500", "search_n_freq: 600", 1))
    jobs, text = dry_run(root, "-c2")
    assert not jobs and "Nothing to be done" in text, text[-2000:]
    assert ours() == before and not (root / ".snakemake/halfcar").exists()  # Snakemake's own records aside


def test_a_colour_edit_reruns_the_rules_that_import_the_styles(built_project, tmp_path):
    """styles.yaml is a code input of the rules whose scripts import halfcar.presentation.styles, directly or inside a
    function (halfcar.glue.code): the figures, then the PDF. No computation, and neither the report nor the fair
    comparison, which draw nothing (the studies' figures are drawn by halfcar.glue.study_reports, apart)."""
    from halfcar.glue.code import reached

    root = tmp_path / "colour"
    shutil.copytree(built_project, root, symlinks=True)
    styles = root / "src/halfcar/presentation/styles.yaml"
    styles.write_text(styles.read_text().replace('{id: sa_ic, colour: "#1f77b4"', '{id: sa_ic, colour: "#123456"', 1))
    everything, _ = dry_run(root, "-c2", "--forceall")
    jobs, text = dry_run(root, "-c2")
    importers = {s for s in ("report", "fair_comparison", "nominal", "passive", "sweeps", "simulate", "calibration", "monte_carlo")
                 if "halfcar.presentation.styles" in reached(root / f"workflow/scripts/{s}.py", str(root))}
    assert importers == set()
    assert jobs == {j for j in everything if j.startswith("figures_")} | {"pdf", "all"}, jobs


def test_a_comment_in_a_module_reruns_only_the_rules_that_import_it(built_project, tmp_path):
    """The rules' code inputs follow their scripts' imports (halfcar.glue.code): a comment in analysis/fronts.py reruns
    the fair comparison and the report, whose scripts import it, the figure job that draws the fair comparison's
    table (it needs the rerun's outputs), then the PDF; no computation of the passive car, the designs, the sweeps,
    the bump or the Monte Carlo, and no other figure. A comment in model/params.py, which every job imports, reruns
    every job."""
    root = tmp_path / "comment"
    shutil.copytree(built_project, root, symlinks=True)
    everything, _ = dry_run(root, "-c2", "--forceall")
    with open(root / "src/halfcar/analysis/fronts.py", "a") as fh:
        fh.write("# a comment\n")
    jobs, _ = dry_run(root, "-c2")
    assert jobs == {"fair_comparison", "figures_fair_comparison", "report", "pdf", "all"}, jobs
    assert jobs < everything and not {j for j in jobs if "passive" in j}
    with open(root / "src/halfcar/model/params.py", "a") as fh:
        fh.write("# a comment\n")
    jobs, _ = dry_run(root, "-c2")
    assert jobs == everything, everything - jobs


def test_a_new_snapshot_reruns_its_readers_and_a_fresh_clone_s_dates_do_not(built_project, tmp_path):
    """The tracked snapshots are ancient() inputs (a fresh clone's file dates rerun nothing) whose SHA-256 are their
    readers' params: new content in the weights study's snapshot reruns the fair comparison and what reads it; a
    new reading-search snapshot (its provenance) reruns the report; newer dates alone rerun nothing."""
    root = tmp_path / "snap"
    shutil.copytree(built_project, root, symlinks=True)
    snapshots = root / "report/snapshots"
    if not (snapshots / "study_fronts/resolution.csv").is_file():
        pytest.skip("no weights-study snapshot in this checkout (make fronts)")
    for f in snapshots.rglob("*"):
        os.utime(f)  # every snapshot file newer than every output
    jobs, _ = dry_run(root, "-c2")
    assert jobs == set(), jobs
    resolution = snapshots / "study_fronts/resolution.csv"
    resolution.write_text(resolution.read_text() + "\n")
    jobs, _ = dry_run(root, "-c2")
    assert jobs == {"fair_comparison", "figures_fair_comparison", "report", "pdf", "all"}, jobs
    resolution.write_text(resolution.read_text()[:-1])
    provenance = snapshots / "study_readings/provenance.json"
    provenance.write_text(provenance.read_text() + " ")
    jobs, _ = dry_run(root, "-c2")
    assert jobs == {"report", "pdf", "all"}, jobs


def test_one_system_s_own_weights_rerun_only_what_that_system_feeds(built_project, tmp_path):
    """Each rule's params hold the weights of the systems its jobs design (the weights file is no input of theirs):
    fa_ic_crx's own rho_R reruns the nominal tables, the sweeps (Crx is swept for a figure), the Monte Carlo, their
    figures and the report (which records every data file), and not the passive car and its preflight (sa_ic and
    fa_ic), the bump, the calibration or the fair comparison's snapshot; sa_ic_cr_la's reruns the bump too."""
    root = tmp_path / "own"
    shutil.copytree(built_project, root, symlinks=True)
    weights = root / "data/paper/weights.yaml"
    paper = weights.read_text()
    weights.write_text(paper + "systems:\n  fa_ic_crx: {rhoR: 2.0e-4}\n")
    jobs, _ = dry_run(root, "-c2")
    assert jobs == {"nominal", "sweeps", "monte_carlo", "report", "figures_nominal", "figures_sweeps", "figures_nominal_sweeps",
                    "figures_monte_carlo", "pdf", "all"}, jobs
    weights.write_text(paper + "systems:\n  sa_ic_cr_la: {rho1: 1.0e-2}\n")
    jobs, _ = dry_run(root, "-c2")
    assert {"simulate", "figures_simulate"} <= jobs and not jobs & {"passive", "calibration", "figures_passive"}, jobs


POLE_MAP = '''

@figure("pole_map")
def pole_map(data, systems, params):
    """Closed-loop poles of the systems shown, in the complex plane."""
    eigs = data["eigenvalues"]
    fig, axes = grid(1, 1, 3.0, params)
    for s in systems:
        sub = eigs[(eigs.system == s.id)]
        axes[0, 0].plot(sub.real, sub.imag, "x", color=style(s.id).colour, label=s.label)
    axes[0, 0].set_xlabel("real part, 1/s")
    axes[0, 0].set_ylabel("imaginary part, rad/s")
    legend_below(fig, axes[0, 0], len(systems))
    return fig
'''


def test_a_new_figure_of_an_existing_table_is_three_files(built_project, tmp_path):
    """A pole map of closed_loop_eigenvalues.csv: a figure-table row, a plotting function and a caption."""
    root = tmp_path / "poles"
    shutil.copytree(built_project, root, symlinks=True)
    before = {p.relative_to(root): p.read_bytes() for p in root.rglob("*") if p.is_file() and "data/derived" not in str(p)}
    (root / "workflow/figures.yaml").open("a").write(
        "- id: poles\n  file: fig_pole_map\n  function: pole_map\n  inputs: [eigenvalues]\n  section: beyond\n"
        "  systems: [sa_ic, fa_ic]\n  params: {title: \"Closed-loop poles at {speed:g} m/s\"}\n")
    (root / "src/halfcar/presentation/figures.py").open("a").write(POLE_MAP)
    (root / "workflow/report/fig_pole_map.rst").write_text("Closed-loop poles of SA+IC and FA+IC.\n")
    changed = {p.relative_to(root) for p in root.rglob("*") if p.is_file() and "data/derived" not in str(p)
               and before.get(p.relative_to(root)) != p.read_bytes()}
    assert changed == {Path("workflow/figures.yaml"), Path("src/halfcar/presentation/figures.py"),
                       Path("workflow/report/fig_pole_map.rst")}
    jobs, text = dry_run(root, "figures/fig_pole_map.png", "-c2")
    assert jobs == {"figures_nominal"}, jobs  # drawn with the other figures of the nominal tables; its table is there
    assert "fig_pole_map" in text
    snakemake(root, "figures/fig_pole_map.png", "-c2")
    assert (root / "figures/fig_pole_map.png").stat().st_size > 0 and (root / "figures/fig_pole_map.pdf").stat().st_size > 0
    # the report takes it up with the rest, in its section
    jobs, _ = dry_run(root, "report/report.md", "-c2")
    assert "report" in jobs
    assert "fig_pole_map" in [f.file for f in Plan(CONFIG, str(root / "workflow/figures.yaml")).figures if f.section == "beyond"]


def test_a_named_run_with_another_car_leaves_the_paper_run_untouched(built_project, tmp_path, vehicle, road):
    root = tmp_path / "named"
    shutil.copytree(built_project, root, symlinks=True)
    before = outputs(root)
    car = vehicle.replace(m=700.0, I=820.0, m1=35.0, m2=48.0, a=1.2, b=1.35, k1=24000.0, c1=520.0, d=0.25)
    (root / "my_car.yaml").write_text(yaml.safe_dump(asdict(car)))
    proc = snakemake(root, "-c2", "--config", "vehicle=my_car.yaml", "run=my_car", "--", "report/runs/my_car/tables/table4_passive_modes.csv",
                     "report/runs/my_car/tables/table5_passive_rms.csv", "report/runs/my_car/report.md")
    assert "1 of" in proc.stdout + proc.stderr and (root / "data/derived/runs/my_car/logs/passive.log").exists()
    assert outputs(root) == before  # the paper run's figures, tables and report: byte for byte
    run = root / "report/runs/my_car"
    t4 = pd.read_csv(run / "tables/table4_passive_modes.csv")
    for (wn, z), (wn_i, z_i) in zip(sorted(zip(t4.wn_rad_s, t4.zeta)), ind.passive_modes(asdict(car)), strict=True):
        assert wn == pytest.approx(wn_i, rel=1e-6) and z == pytest.approx(z_i, rel=1e-6)
    A, _, D, rows = ind.augmented(asdict(car), road.alpha, 20.0)
    theirs = ind.rms_exact_delay(A, D, rows, road.alpha, road.sigma2, 20.0, car.wheelbase, np.geomspace(0.1, 30, 8000))
    t5 = pd.read_csv(run / "tables/table5_passive_rms.csv").set_index("criterion")
    for c, value in theirs.items():
        assert t5.loc[c, "rms"] == pytest.approx(value, rel=1e-6), c
    prov = json.loads((run / "provenance.json").read_text())
    assert prov["run"] == "my_car" and prov["data_files"]["vehicle"] == {"path": "my_car.yaml", "sha256": sha256(root / "my_car.yaml")}
    # its report speaks of this car: its own title, what differs, the paper car beside it, conclusions that hold or not
    text = (run / "report.md").read_text()
    assert text.startswith("# halfcar-preview run my_car: my_car.yaml") and "Replication report" not in text
    assert "| vehicle (`my_car.yaml`) | `m` | 505.1 | 700.0 |" in text
    conclusions = text.split("## Which of the paper's conclusions change for your car")[1].split("## Provenance")[0]
    assert "does not hold" in conclusions and "reproduced" not in conclusions
    paper_t5 = pd.read_csv(run / "tables/paper_car_table5.csv").set_index("criterion")
    ours_t5 = pd.read_csv(built_project / "report/tables/table5_passive_rms.csv").set_index("criterion")
    assert np.allclose(paper_t5.rms, ours_t5.rms, rtol=1e-12)  # the paper car beside it is the replication's own
    # on the paper's road at the paper's speed, the paper car's ledger (the studies' route, one job) is the paper run's
    # (the pipeline's route, a job per stage), and the conclusions the report lists are exactly those whose verdicts differ
    paper_ledger = pd.read_csv(run / "tables/paper_car_claims.csv").set_index("id")
    replication = pd.read_csv(built_project / "report/tables/claims.csv").set_index("id")
    assert (paper_ledger.verdict == replication.verdict.loc[paper_ledger.index]).all()
    mine = pd.read_csv(run / "tables/claims.csv").set_index("id")
    conclusions_ids = replication.index[replication.rule != "printed_value"]
    differ = sorted({i.split("@")[0] for i in conclusions_ids if mine.verdict[i] != replication.verdict[i]})
    listed = conclusions.split("Every conclusion, for your car")[0]
    assert differ and sorted(set(re.findall(r"^\| \*\*([\w.-]+)\*\*\.", listed, flags=re.M))) == differ, listed
    # and the paper run is still up to date: nothing of it reruns
    dry = snakemake(root, "-c2", "-n")
    assert "Nothing to be done" in dry.stdout + dry.stderr


def test_a_build_from_edited_paper_data_is_labelled_in_the_title_and_on_the_terminal(built_project, tmp_path):
    """An edit of data/paper/ in place (uncommitted) still builds the paper run, which says so: one warning line at the
    start, and the report's title names the edited file; the edit undone, the title is the paper's again."""
    root = tmp_path / "edited"
    shutil.copytree(built_project, root, symlinks=True)
    git = lambda *args: subprocess.run(["git", "-c", "user.name=t", "-c", "user.email=t@t", *args], cwd=root, check=True,  # noqa: E731
                                       capture_output=True)
    git("init", "-q")
    git("add", "data/paper")
    git("commit", "-q", "-m", "the paper's data")
    vehicle = root / "data/paper/vehicle.yaml"
    vehicle.write_text(vehicle.read_text().replace("m: 505.1 ", "m: 505.2 ", 1))
    dry = snakemake(root, "-n", "-c1")
    warnings = [line for line in dry.stderr.splitlines() if line.startswith("halfcar: warning")]
    assert len(warnings) == 1 and "data/paper/vehicle.yaml differs from the commit" in warnings[0], dry.stderr[-2000:]
    assert '"run paper, modified: vehicle.yaml"' in warnings[0]
    git("checkout", "--", "data/paper/vehicle.yaml")
    # a cheap edit to build for real (the vehicle would rerun everything): the ambiguity register, which only the
    # report's job reads
    register = root / "data/paper/ambiguities.yaml"
    register.write_text(register.read_text() + "# an edit\n")
    snakemake(root, "-c2", "report/report.md")
    title = (root / "report/report.md").read_text().splitlines()[0]
    assert title.endswith("(run paper, modified: ambiguities.yaml)"), title
    assert json.loads((root / "report/provenance.json").read_text())["git"]["edited"] == ["data/paper/ambiguities.yaml"]
    git("checkout", "--", "data/paper/ambiguities.yaml")
    snakemake(root, "-c2", "report/report.md")
    assert (root / "report/report.md").read_text().splitlines()[0] == (built_project / "report/report.md").read_text().splitlines()[0]


def test_snakemake_html_report_carries_figures_tables_and_provenance(built_project):
    snakemake(built_project, "--report", "report/snakemake-report.html")
    html = (built_project / "report/snakemake-report.html").read_text(errors="ignore")
    for item in ("fig6_rsd_vs_speed", "claims.csv", "rms_v20.csv", "table4_passive_modes.csv", "table5_passive_rms.csv",
                 "provenance.json"):
        assert item in html, item


def test_a_non_editable_install_does_not_hide_an_edit_of_the_plotting_code(tmp_path):
    """With a non-editable copy of the package installed (pip install, not -e), the jobs still run the checkout:
    an edit of the plotting code changes the figure."""
    root = copy_project(tmp_path / "project")
    shutil.copy2(ROOT / "README.md", root / "README.md")  # pyproject.toml names it
    site = tmp_path / "site"
    subprocess.run([sys.executable, "-m", "pip", "install", "--quiet", "--disable-pip-version-check", "--no-deps",
                    "--no-build-isolation", "--target", str(site), str(root)], check=True, capture_output=True)
    assert (site / "halfcar/presentation/figures.py").is_file() and not (site / "halfcar").is_symlink()
    env = {"PYTHONPATH": str(site)}
    figure = root / "figures/fig_passive_psd.png"
    snakemake(root, "-c2", str(figure.relative_to(root)), env=env)
    before = figure.read_bytes()
    plotting = root / "src/halfcar/presentation/figures.py"
    plotting.write_text(plotting.read_text().replace('"font.size": 8.0,', '"font.size": 9.0,'))
    snakemake(root, "-c2", str(figure.relative_to(root)), env=env)
    assert figure.read_bytes() != before, "the job ran the installed copy, not the edited checkout"


def test_a_job_running_another_copy_of_the_package_refuses(tmp_path):
    from halfcar.glue.job import WrongCheckout, check_checkout

    (tmp_path / "src" / "halfcar").mkdir(parents=True)
    with pytest.raises(WrongCheckout) as info:
        check_checkout(tmp_path)  # a project whose src/halfcar is not the package this process imported
    message = str(info.value)
    assert str(tmp_path / "src" / "halfcar") in message and "pip uninstall halfcar" in message
    assert check_checkout(ROOT) == (ROOT / "src" / "halfcar").resolve()


def test_a_named_run_on_a_rough_iso_road_off_the_sweep_grid(tmp_path):
    """An ISO 8608 class C road (about 19 times the paper's road variance) at 15.3 m/s, a speed the sweeps do not hold,
    through every rule up to the run's report: the ledger and the register (which says which readings cannot be
    computed on this road), the nominal tables named by the run's speed, and the comparison, whose paper car is on
    this run's road at this run's speed (against a hand-typed model of it)."""
    root = copy_project(tmp_path / "rough")
    (root / "class_c.yaml").write_text("alpha: 0.15\niso8608_class: C\n")
    assert 15.3 not in CONFIG["speeds"]
    proc = snakemake(root, "-c2", "report/runs/rough/report.md", "--config", "road=class_c.yaml", "speed=15.3", "run=rough")
    assert "Traceback" not in proc.stdout + proc.stderr and "warning" not in proc.stderr  # 15.3 m/s is in the paper's range
    assert not (root / "report/tables").exists()  # the paper run's outputs: not built, not touched
    tables = root / "report/runs/rough/tables"
    register = pd.read_csv(tables / "ambiguities.csv").set_index("id")
    assert "No seat distance 0-2 m behind the CG matches Table 5's HPA in this run" in register.loc["A9", "effect"]
    claims = pd.read_csv(tables / "claims.csv")
    assert len(claims) > 100 and set(claims.verdict) <= {"reproduced", "partly", "not reproduced"}
    # the paper's car, by hand, at 15.3 m/s on the paper's road and on class C (RMS in m, HPA in g)
    p = yaml.safe_load((ROOT / "data/paper/vehicle.yaml").read_text())
    A, _, D, rows = ind.augmented(p, 0.15, 15.3)
    sigma2 = np.pi**2 * 256e-6 * 0.1**2 / 0.15
    by_hand = {road: pd.Series(ind.rms_exact_delay(A, D, rows, 0.15, s2, 15.3, p["a"] + p["b"], np.geomspace(0.1, 30, 8000)))
               for road, s2 in (("paper", 9.0e-6), ("class_c", sigma2))}
    for table in ("table5_passive_rms.csv", "paper_car_table5.csv"):  # this run's car is the paper's
        rms = pd.read_csv(tables / table).set_index("criterion").rms
        assert np.allclose(rms[by_hand["class_c"].index], by_hand["class_c"], rtol=1e-6), table
    for table in ("rms_v15.3.csv", "paper_car_rms_v15.3.csv"):  # the nominal point at the run's own speed
        passive = pd.read_csv(tables / table).set_index(["system", "mode"]).loc[("passive", "exact")]
        assert np.allclose(passive[by_hand["class_c"].index], by_hand["class_c"], rtol=1e-6), table
    # the road's own effect: the paper's car on the paper's road against this one, every RMS by the same factor
    effect = pd.read_csv(tables / "road_effect.csv").set_index("criterion")
    assert np.allclose(effect.reference_road[by_hand["paper"].index], by_hand["paper"], rtol=1e-6)
    assert np.allclose(effect.ratio, np.sqrt(sigma2 / 9.0e-6), rtol=1e-6)
    # only the road and the speed change: the two cars are one, and the report says why no verdict differs
    assert (pd.read_csv(tables / "paper_car_claims.csv").verdict == claims.verdict).all()
    text = (root / "report/runs/rough/report.md").read_text()
    assert "This run changes no part of the car" in text and "None, as it must be" in text
    assert "differs from the paper's in $\\sigma^2$ only" in text


def test_a_named_run_on_a_rough_iso_road_builds_its_ledger_and_register(built_project, tmp_path):
    """An ISO 8608 class C road (alpha as the paper's, about 19 times its variance) through every computing rule up to
    the claims ledger and the ambiguity register. The road only scales: every RMS and PSD grows by one factor, the
    LQR gains do not depend on the road's variance, and so every row of the ledger that compares systems (or reads
    Table 4, the speeds of a sweep, the bump) has the paper run's verdict and value; only Table 5's levels (m, g)
    move. The register says which readings cannot be computed on this road."""
    root = tmp_path / "rough"
    shutil.copytree(built_project, root, symlinks=True)
    (root / "class_c.yaml").write_text("alpha: 0.15\niso8608_class: C\n")
    target = "report/runs/rough/tables/ambiguities.csv"
    proc = snakemake(root, "-c2", target, "--config", "road=class_c.yaml", "run=rough")
    assert "Traceback" not in proc.stdout + proc.stderr
    register = pd.read_csv(root / target).set_index("id")
    assert "No seat distance 0-2 m behind the CG matches Table 5's HPA in this run" in register.loc["A9", "effect"]
    t5 = pd.read_csv(root / "report/runs/rough/tables/table5_passive_rms.csv").set_index("criterion").rms
    paper = pd.read_csv(ROOT / "tests/test_golden/table5_passive_rms.csv").set_index("criterion").rms
    ratio = np.sqrt(np.pi**2 * 256e-6 * 0.1**2 / 0.15 / 9.0e-6)  # RMS scale with the road's standard deviation
    assert np.allclose(t5 / paper, ratio, rtol=1e-6), (t5 / paper).to_dict()
    rough = pd.read_csv(root / "report/runs/rough/tables/claims.csv").set_index("id")
    ours = pd.read_csv(built_project / "report/tables/claims.csv").set_index("id")
    assert list(rough.index) == list(ours.index)
    levels = rough.unit.isin(["m", "g"])
    assert set(rough.index[levels]) == {"T5-FTD", "T5-RTD", "T5-FSD", "T5-RSD", "T5-HPA"}
    same = ~levels
    assert (rough.verdict[same] == ours.verdict[same]).all() and (rough.reproduced_value[same] == ours.reproduced_value[same]).all()
    assert np.allclose(rough.margin[same].astype(float), ours.margin[same].astype(float), rtol=1e-6, atol=1e-9, equal_nan=True)
    assert np.allclose(rough.reproduced_value[levels].astype(float) / ours.reproduced_value[levels].astype(float), ratio, rtol=1e-3)
    assert outputs(root) == outputs(built_project)  # the paper run's outputs, byte for byte
