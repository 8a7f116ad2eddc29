"""`make repro`: two clean builds must give byte-identical outputs, and the
regenerated tables must equal the committed golden values within their tolerances.

Each build runs in a fresh copy of the working tree (what the pipeline needs,
no generated files), so nothing from an earlier run can leak in. Exit status 1
with a readable list of differences when anything differs.
"""

from __future__ import annotations

import hashlib
import shutil
import sys
import tempfile
import time
from pathlib import Path

import numpy as np
import pandas as pd
import yaml

TESTS = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(TESTS))  # run as a script (make repro): the tests' support package
from support.project import copy_project, snakemake  # noqa: E402

GOLDEN = TESTS / "test_golden"
TOLERANCES = yaml.safe_load((TESTS / "golden_tolerances.yaml").read_text())
# pipeline table -> (golden file, key columns identifying a row)
GOLDEN_TABLES = {
    "report/tables/table4_passive_modes.csv": ("table4_passive_modes", ["mode"]),
    "report/tables/table5_passive_rms.csv": ("table5_passive_rms", ["criterion"]),
    "report/tables/rms_v20.csv": ("rms_v20", ["system", "mode"]),
    "report/tables/bump_peaks.csv": ("bump_peaks", ["system", "signal"]),
}
OUTPUT_GLOBS = ("report/tables/*", "figures/*.png", "figures/*.pdf", "report/report.md", "report/report.tex", "report/report.pdf",
                "report/provenance.json")


def digest(root: Path) -> dict[str, str]:
    out = {}
    for pattern in OUTPUT_GLOBS:
        for path in sorted(root.glob(pattern)):
            out[str(path.relative_to(root))] = hashlib.sha256(path.read_bytes()).hexdigest()
    return out


def compare_golden(root: Path) -> list[str]:
    problems = []
    for table, (name, keys) in GOLDEN_TABLES.items():
        tol = TOLERANCES[name]
        built = pd.read_csv(root / table).set_index(keys)
        golden = pd.read_csv(GOLDEN / f"{name}.csv", index_col=0).set_index(keys)
        if list(built.index) != list(golden.index):
            problems.append(f"{table}: rows differ from golden {name}.csv: {sorted(set(built.index) ^ set(golden.index))}")
            continue
        for col in golden.columns:
            if col not in built.columns:
                problems.append(f"{table}: column {col} missing")
                continue
            g, b = golden[col], built[col]
            if not pd.api.types.is_numeric_dtype(g):
                for idx in g.index[g.astype(str) != b.astype(str)]:
                    problems.append(f"{table} {idx} {col}: golden {g[idx]!r}, built {b[idx]!r}")
                continue
            bad = ~np.isclose(b.to_numpy(float), g.to_numpy(float), rtol=tol["rtol"], atol=tol["atol"])
            for idx, gv, bv in zip(g.index[bad], g[bad], b[bad]):
                rel = abs(bv - gv) / max(abs(gv), 1e-300)
                problems.append(f"{table} {idx} {col}: golden {gv:.10g}, built {bv:.10g} (rel diff {rel:.2e} > rtol {tol['rtol']:g})")
    return problems


def main() -> int:
    work = Path(tempfile.mkdtemp(prefix="halfcar-repro-"))
    digests, times = [], []
    try:
        for k in (1, 2):
            root = copy_project(work / f"build{k}")
            start = time.perf_counter()
            snakemake(root, "-c2", "--quiet", "all", timeout=3600)
            times.append(time.perf_counter() - start)
            digests.append(digest(root))
            print(f"build {k}: {len(digests[-1])} outputs in {times[-1]:.1f} s")
        problems = []
        a, b = digests
        for path in sorted(set(a) | set(b)):
            if a.get(path) != b.get(path):
                problems.append(f"{path}: not byte-identical between the two builds")
        if "report/report.pdf" not in a:
            print("note: no PDF built (pdflatex/latexmk not installed); the Markdown and LaTeX were compared")
        problems += compare_golden(work / "build1")
    finally:
        shutil.rmtree(work, ignore_errors=True)
    if problems:
        print(f"make repro FAILED: {len(problems)} difference(s)")
        for line in problems[:200]:
            print("  " + line)
        return 1
    print(f"make repro passed: {len(a)} outputs byte-identical across two clean builds; "
          f"{len(GOLDEN_TABLES)} tables equal to the golden values within tolerance")
    return 0


if __name__ == "__main__":
    sys.exit(main())
