"""The code a job runs, read from its script's imports: the code inputs of the rules (workflow/rules/common.smk).

A rule lists as inputs the modules of ``src/halfcar`` its script imports, directly or through other modules (at a
module's top or inside a function: both run when the job needs them), the ``__init__.py`` of every package those
imports pass through, and the data files the modules read (:data:`READS`). An edit of a module then reruns exactly
the rules whose scripts reach it: a comment in ``analysis/fronts.py`` reruns the report and the figures that import
it, and no passive-car job.

The imports are read from the source text by a line scanner, not by importing the modules or parsing them with
:mod:`ast`: the scanner reads the whole package in a few milliseconds at every start of Snakemake, ``ast`` in a
quarter of a second. It reads ``import a.b`` and ``from .x import y`` statements at the start of a line (a
parenthesised name list may span lines); ``tests/test_architecture.py`` checks, module by module, that it finds the
package's imports exactly as :mod:`ast` does. Imports by name at run time (``importlib``, the lazy names of
``halfcar/__init__.py``) are not seen: the package's modules do not use them.
"""

from __future__ import annotations

import re
from functools import lru_cache
from pathlib import Path

PACKAGE = "halfcar"
SOURCE = Path("src")  # where the package lives, relative to the project folder
# The data files each module reads (project-relative paths or glob patterns): inputs of every rule that imports it.
READS = {
    "halfcar.model.params": ("src/halfcar/model/schemas/*.schema.json", "data/standards/iso8608.yaml"),
    "halfcar.model.iso2631": ("data/standards/iso2631_wk.yaml",),
    "halfcar.model.systems": ("src/halfcar/model/systems.yaml",),
    "halfcar.presentation.styles": ("src/halfcar/presentation/styles.yaml",),
}
_STATEMENT = re.compile(
    r"^[ \t]*(?:from[ \t]+(?P<base>\.*[\w.]*)[ \t]+import[ \t]+(?P<names>\([^)]*\)|[^\n#;]*)|import[ \t]+(?P<modules>[^\n#;]+))",
    re.M)


@lru_cache(maxsize=None)
def module_files(root: str = ".") -> dict[str, str]:
    """Every module of the package under ``root`` (the project folder): dotted name -> its file, relative to ``root``
    (a package is its ``__init__.py``)."""
    base = Path(root) / SOURCE
    out = {}
    for path in sorted((base / PACKAGE).rglob("*.py")):
        parts = list(path.relative_to(base).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts.pop()
        out[".".join(parts)] = str(path.relative_to(root))
    return out


def _names(text: str) -> list[str]:
    """The imported names of ``a as b, c`` or ``(a, b,\n c)``: ``["a", "c"]``."""
    return [item.split()[0] for item in text.strip("()\n ").replace("\n", " ").split(",") if item.strip()]


def imports_of(text: str, module: str, is_package: bool, known) -> set[str]:
    """The modules of ``known`` (dotted names) that the source ``text`` of ``module`` imports: ``from x import y`` is
    ``x.y`` when that is a module, else ``x``; relative names are resolved from ``module`` (a package when
    ``is_package``)."""
    package = module.split(".") if is_package else module.split(".")[:-1]
    found = set()
    for m in _STATEMENT.finditer(text):
        if m["modules"] is not None:
            found |= set(_names(m["modules"]))
            continue
        base = m["base"]
        level = len(base) - len(base.lstrip("."))
        name = base[level:]
        if level:
            name = ".".join(package[: len(package) - level + 1] + ([name] if name else []))
        found.add(name)
        found |= {f"{name}.{n}" for n in _names(m["names"]) if f"{name}.{n}" in known}
    return {f for f in found if f in known}


@lru_cache(maxsize=None)
def import_graph(root: str = ".") -> dict[str, frozenset[str]]:
    """Each module of the package under ``root`` -> the package's modules it imports (read once per process)."""
    files = module_files(root)
    return {module: frozenset(imports_of(Path(root, path).read_text(), module, path.endswith("__init__.py"), files))
            for module, path in files.items()}


def reached(script: str | Path, root: str = ".") -> set[str]:
    """The package's modules a run of ``script`` imports, directly or not, with the packages they are part of."""
    graph = import_graph(root)
    todo = list(imports_of(Path(script).read_text(), "__script__", False, graph))
    seen: set[str] = set()
    while todo:
        module = todo.pop()
        if module in seen:
            continue
        seen.add(module)
        parts = module.split(".")
        todo += [".".join(parts[:i]) for i in range(1, len(parts))] + list(graph[module])
    return seen


@lru_cache(maxsize=None)  # the figure rules share one script
def code_inputs(script: str | Path, root: str = ".") -> tuple[str, ...]:
    """The files a job of ``script`` runs or reads: every module it reaches (:func:`reached`) and their data files
    (:data:`READS`), as sorted paths relative to ``root`` (the project folder)."""
    files, modules = module_files(root), reached(script, root)
    data = {str(p.relative_to(root)) for m in modules for pattern in READS.get(m, ()) for p in Path(root).glob(pattern)}
    return tuple(sorted({files[m] for m in modules} | data))
