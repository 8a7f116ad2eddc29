"""Tracked snapshots of studies (``report/snapshots/study_<name>/``): made from a clean commit, checked at every build.

A study too long for every build (the 1,000-car study, the reading search) is run on demand and its output
copied into the repository, where the report quotes it. So that a quoted snapshot can be trusted:

* :func:`make` refuses a tree with uncommitted changes (the snapshot's provenance then names the commit that
  reproduces it), runs the study and copies its output;
* :func:`status` compares the input files a snapshot's provenance recorded (path and SHA-256) with today's
  files: a snapshot whose inputs changed is *stale*, and the report says so.

``python -m halfcar.glue.snapshots NAME`` is :func:`make` (``make study``, ``make diagnosis``, ``make fronts``).
"""

from __future__ import annotations

import json
import shutil
import subprocess
import sys
from pathlib import Path
from typing import Any, Mapping

from .provenance import sha256

SNAPSHOTS = Path("report/snapshots")
STUDIES = Path("report/studies")


def folder(name: str, root: Path = Path(".")) -> Path:
    return root / SNAPSHOTS / f"study_{name}"


def dirty_files(root: Path = Path(".")) -> list[str]:
    """Tracked files with uncommitted changes and untracked files that are not ignored (``git status``)."""
    proc = subprocess.run(["git", "status", "--porcelain"], cwd=root, capture_output=True, text=True, check=True)
    return [line[3:] for line in proc.stdout.splitlines() if line.strip()]


def status(snapshot: Path, root: Path = Path(".")) -> dict[str, Any]:
    """``{"name", "commit", "dirty", "current", "changed", "missing"}`` of a snapshot folder: ``changed`` lists the
    recorded inputs whose SHA-256 differs today, ``missing`` those no longer there; ``current`` is neither."""
    record = json.loads((snapshot / "provenance.json").read_text())
    changed, missing = [], []
    for key, entry in record.get("data_files", {}).items():
        path = root / entry["path"]
        if not path.is_file():
            missing.append(key)
        elif sha256(path) != entry["sha256"]:
            changed.append(key)
    git = record.get("git", {})
    return {"name": snapshot.name, "commit": git.get("commit"), "dirty": bool(git.get("dirty")),
            "current": not changed and not missing and not git.get("dirty"), "changed": changed, "missing": missing}


def statuses(root: Path = Path(".")) -> list[dict[str, Any]]:
    """The status of every snapshot of the checkout, by folder name."""
    base = root / SNAPSHOTS
    return [status(p, root) for p in sorted(base.glob("study_*")) if (p / "provenance.json").is_file()]


def describe(s: Mapping[str, Any], commit: bool = True) -> str:
    """One sentence for the report: where the snapshot comes from and whether it is current (``commit``: naming
    the commit; the report's body leaves it to the provenance appendix)."""
    at = f" at commit {(s['commit'] or 'an unknown commit')[:10]}" if commit else ""
    if s["current"]:
        return f"made{at} from a clean tree; its input files are today's"
    why = []
    if s["dirty"]:
        why.append("it was made from a tree with uncommitted changes")
    if s["changed"]:
        why.append("these inputs have changed since: " + ", ".join(s["changed"]))
    if s["missing"]:
        why.append("these inputs are gone: " + ", ".join(s["missing"]))
    return f"STALE (made{at}; " + "; ".join(why) + ")"


def make(name: str, cores: int = 2, python: str = sys.executable, root: Path = Path(".")) -> Path:
    """Run study ``name`` from a clean tree and copy its output into the tracked snapshot folder."""
    dirty = dirty_files(root)
    if dirty:
        shown = ", ".join(dirty[:8]) + (" ..." if len(dirty) > 8 else "")
        raise SystemExit(f"halfcar: a snapshot is made from a clean commit; commit or stash these first: {shown}")
    cmd = [python, "-m", "snakemake", f"-c{cores}", f"study_{name}"]
    subprocess.run(cmd, cwd=root, check=True)
    target = folder(name, root)
    if target.exists():
        shutil.rmtree(target)
    shutil.copytree(root / STUDIES / name, target)
    print(f"halfcar: snapshot {target} ({describe(status(target, root))}); commit it to update the report")
    return target


if __name__ == "__main__":
    make(sys.argv[1], int(sys.argv[2]) if len(sys.argv) > 2 else 2)
