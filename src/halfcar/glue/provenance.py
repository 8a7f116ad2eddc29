"""Provenance of a run: the data files with their SHA-256, the effective settings, the git commit and the versions."""

from __future__ import annotations

import hashlib
import platform
import subprocess
from importlib import metadata
from pathlib import Path
from typing import Any, Mapping

KEY_PACKAGES = ("numpy", "scipy", "pandas", "matplotlib", "snakemake", "jinja2", "PyYAML", "jsonschema")


def sha256(path: str | Path) -> str:
    h = hashlib.sha256()
    with open(path, "rb") as fh:
        for chunk in iter(lambda: fh.read(1 << 16), b""):
            h.update(chunk)
    return h.hexdigest()


def git_state(root: str | Path = ".") -> dict:
    """``{"commit": sha or None, "dirty": bool or None}``: tracked files changed since the commit make it dirty."""
    try:
        commit = subprocess.run(["git", "rev-parse", "HEAD"], cwd=root, capture_output=True, text=True, timeout=10)
        if commit.returncode != 0:
            return {"commit": None, "dirty": None}
        status = subprocess.run(["git", "status", "--porcelain", "--untracked-files=no"], cwd=root, capture_output=True,
                                text=True, timeout=10)
        return {"commit": commit.stdout.strip(), "dirty": bool(status.stdout.strip())}
    except (OSError, subprocess.SubprocessError):
        return {"commit": None, "dirty": None}


def edited_files(root: str | Path, paths) -> list[str]:
    """Of ``paths`` (relative to ``root``, a git checkout), those whose content differs from the commit, staged or not,
    as git names them; empty outside a git checkout. A build from edited ``data/paper/`` files says so (its report's
    title names them), because its outputs are then not the paper's."""
    paths = [str(p) for p in paths]
    if not paths:
        return []
    try:
        proc = subprocess.run(["git", "diff", "--name-only", "HEAD", "--", *paths], cwd=root, capture_output=True, text=True,
                              timeout=10)
    except (OSError, subprocess.SubprocessError):
        return []
    return sorted(proc.stdout.split()) if proc.returncode == 0 else []


def versions() -> dict:
    out = {"python": platform.python_version()}
    for pkg in KEY_PACKAGES:
        try:
            out[pkg] = metadata.version(pkg)
        except metadata.PackageNotFoundError:
            out[pkg] = "not installed"
    return out


def provenance(run: str, data_files: Mapping[str, str], settings: Mapping[str, Any], git: Mapping[str, Any]) -> dict:
    """The machine-readable record of a run (``provenance.json``)."""
    return {
        "run": run,
        "data_files": {key: {"path": str(path), "sha256": sha256(path)} for key, path in data_files.items()},
        "settings": dict(settings),
        "git": dict(git),
        "versions": versions(),
    }
