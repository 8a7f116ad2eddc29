"""The wings of src/halfcar and the direction of their imports, read from the source (not from an import)."""

import ast
import re
from pathlib import Path

import pytest

PACKAGE = Path(__file__).resolve().parents[1] / "src" / "halfcar"
WINGS = ("evidence", "presentation", "glue")
# Who may import whom: science imports none of the other wings; evidence and
# presentation import the science (not each other); the glue may import all.
ALLOWED = {
    "science": {"science"},
    "evidence": {"science", "evidence"},
    "presentation": {"science", "presentation"},
    "glue": {"science", "evidence", "presentation", "glue"},
}
HEAVY_FOR_SCIENCE = {"matplotlib", "snakemake", "jinja2"}
# `python -m halfcar` needs src/halfcar/__main__.py, which Python places at the top of the package (so it reads as
# science); it only starts the command line, which is glue. No module imports it, so no science code depends on
# the glue through it: this one entry point, and nothing else, may import halfcar.glue.cli.
ENTRY_POINTS = {"halfcar.__main__": {"halfcar.glue.cli"}}


def wing_of(module: str) -> str:
    parts = module.split(".")
    return parts[1] if len(parts) > 1 and parts[1] in WINGS else "science"


def modules():
    for path in sorted(PACKAGE.rglob("*.py")):
        rel = path.relative_to(PACKAGE.parent).with_suffix("")
        parts = list(rel.parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        yield ".".join(parts), path


def imported(module: str, path: Path) -> set[str]:
    """Every module ``module`` imports, top level or inside a function, absolute names."""
    tree = ast.parse(path.read_text())
    package = module if path.name == "__init__.py" else module.rsplit(".", 1)[0]
    out = set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            out |= {a.name for a in node.names}
        elif isinstance(node, ast.ImportFrom):
            if node.level:
                base = package.split(".")
                base = base[: len(base) - node.level + 1]
                name = ".".join(base + ([node.module] if node.module else []))
                out.add(name)
                out |= {f"{name}.{a.name}" for a in node.names if not node.module or f"{name}.{a.name}" in MODULES}
            else:
                out.add(node.module)
                out |= {f"{node.module}.{a.name}" for a in node.names if f"{node.module}.{a.name}" in MODULES}
    return out


MODULES = dict(modules())


@pytest.mark.parametrize("module", sorted(MODULES))
def test_imports_point_one_way(module):
    wing = wing_of(module)
    for target in imported(module, MODULES[module]):
        if target == "halfcar" or not target.startswith("halfcar.") or target in ENTRY_POINTS.get(module, ()):
            continue
        assert wing_of(target) in ALLOWED[wing], f"{module} ({wing}) imports {target} ({wing_of(target)})"


@pytest.mark.parametrize("module", sorted(m for m in MODULES if wing_of(m) == "science"))
def test_science_does_not_plot_or_run_the_workflow(module):
    for target in imported(module, MODULES[module]):
        assert target.split(".")[0] not in HEAVY_FOR_SCIENCE, f"{module} imports {target}"


def test_the_test_sees_a_violation(tmp_path):
    """The checker is not vacuous: a science module importing the evidence is caught."""
    bad = tmp_path / "halfcar" / "model" / "models.py"
    bad.parent.mkdir(parents=True)
    bad.write_text("from ..evidence.claims import check_claims\nfrom ..control import synthesis\n")
    targets = imported("halfcar.model.models", bad)
    assert "halfcar.evidence.claims" in targets and wing_of("halfcar.evidence.claims") not in ALLOWED["science"]
    assert "halfcar.control.synthesis" in targets and layer_of("halfcar.control.synthesis") not in LAYERS["model"]


def test_test_helpers_live_in_tests_support():
    """The benchmark driver is not in the package, and no helper sits among the tests: every tests/*.py but the
    conftest is a test module."""
    tests = PACKAGE.parents[1] / "tests"
    assert not (PACKAGE / "bench.py").exists() and (tests / "support" / "bench.py").exists()
    assert {p.name for p in tests.glob("*.py") if not p.name.startswith("test_")} == {"conftest.py"}


def test_nothing_imports_the_entry_point():
    for module, path in MODULES.items():
        assert "halfcar.__main__" not in imported(module, path), module
    assert imported("halfcar.__main__", MODULES["halfcar.__main__"]) == {"halfcar.glue.cli"}


def reachable(module: str, modules=None) -> set[str]:
    """Every module of the package that importing ``module`` runs, transitively (its packages' ``__init__`` too)."""
    modules = MODULES if modules is None else modules
    seen, todo = set(), [module]
    while todo:
        name = todo.pop()
        parts = name.split(".")
        for k in range(1, len(parts) + 1):  # importing a.b.c runs a and a.b first
            parent = ".".join(parts[:k])
            if parent in modules and parent not in seen:
                seen.add(parent)
                todo += [t for t in imported(parent, modules[parent]) if t.startswith("halfcar")]
    return seen


# The modules the Monte Carlo's second route may not reach (issue 32): the chain's model assembly and the rest of
# halfcar.analysis.
CHAIN = {"halfcar.model.road", "halfcar.model.linear", "halfcar.model.models", "halfcar.model.readings",
         "halfcar.control.augment"} | {m for m in MODULES if m.startswith("halfcar.analysis.") and m != "halfcar.analysis.eom"}


def test_the_second_monte_carlo_route_imports_nothing_of_the_chain():
    """halfcar.analysis.eom writes the equations of motion itself: importing it runs no module of halfcar but itself
    and its two packages (whose __init__ import nothing), so none of the chain's modules, transitively."""
    assert reachable("halfcar.analysis.eom") == {"halfcar", "halfcar.analysis", "halfcar.analysis.eom"}
    assert not reachable("halfcar.analysis.eom") & CHAIN and "halfcar.analysis.montecarlo" in CHAIN
    third_party = {t.split(".")[0] for t in imported("halfcar.analysis.eom", MODULES["halfcar.analysis.eom"])}
    assert third_party <= {"__future__", "math", "dataclasses", "typing", "numpy", "scipy"}, third_party


def test_the_reachability_check_sees_an_indirect_import(tmp_path):
    """Not vacuous: a module importing only the case reaches the road model through it (case -> readings -> road)."""
    bad = tmp_path / "halfcar" / "analysis" / "eom.py"
    bad.parent.mkdir(parents=True)
    bad.write_text("from ..model.case import OperatingPoint\n")
    modules = {**MODULES, "halfcar.analysis.eom": bad}
    assert {"halfcar.model.readings", "halfcar.model.road", "halfcar.model.models"} <= reachable("halfcar.analysis.eom", modules)


def test_the_second_route_runs_in_an_interpreter_that_loads_nothing_else_of_halfcar():
    """The same check at run time: a fresh interpreter that imports the route has loaded no other halfcar module."""
    import subprocess
    import sys

    code = "import sys, halfcar.analysis.eom; print(sorted(m for m in sys.modules if m.split('.')[0] == 'halfcar'))"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == str(["halfcar", "halfcar.analysis", "halfcar.analysis.eom"])


# The modules that design controllers or assemble closed loops: the glue calls the science's entry points
# (halfcar.analysis.evaluation, halfcar.analysis.replicate's job tables through the scripts) and never these.
SYNTHESIS = {m for m in MODULES if m.startswith("halfcar.control")} | {
    f"halfcar.analysis.{m}" for m in ("engine", "psd", "covariance", "moments", "eom", "simulate", "montecarlo", "wheelbase")}
SCRIPTS = sorted((PACKAGE.parents[1] / "workflow" / "scripts").glob("*.py"))
SCRIPT_LINES = 30


@pytest.mark.parametrize("module", sorted(m for m in MODULES if wing_of(m) == "glue"))
def test_the_glue_imports_no_synthesis(module):
    assert not imported(module, MODULES[module]) & SYNTHESIS, module


def test_the_synthesis_list_names_real_modules():
    assert SYNTHESIS <= set(MODULES) and "halfcar.control.synthesis" in SYNTHESIS


# The science's own layers: the car and its road, then control synthesis, then the evaluation.
LAYERS = {"model": {"model"}, "control": {"model", "control"}, "analysis": {"model", "control", "analysis"}}


def layer_of(module: str) -> str | None:
    parts = module.split(".")
    return parts[1] if len(parts) > 2 and parts[1] in LAYERS else None


def test_the_science_is_grouped_in_its_layers():
    """No science module sits at the top of the package but the package's own entry points."""
    loose = {m for m in MODULES if wing_of(m) == "science" and layer_of(m) is None}
    assert loose == {"halfcar", "halfcar.__main__", "halfcar.model", "halfcar.control", "halfcar.analysis"}, loose


@pytest.mark.parametrize("module", sorted(m for m in MODULES if layer_of(m)))
def test_the_science_layers_import_downwards(module):
    for target in imported(module, MODULES[module]):
        layer = layer_of(target)
        if layer is not None:
            assert layer in LAYERS[layer_of(module)], f"{module} ({layer_of(module)}) imports {target} ({layer})"


@pytest.mark.parametrize("package", sorted(LAYERS))
def test_each_layer_says_what_belongs_there(package):
    doc = ast.get_docstring(ast.parse((PACKAGE / package / "__init__.py").read_text()))
    assert doc and len(doc) > 200, package


@pytest.mark.parametrize("script", SCRIPTS, ids=lambda p: p.name)
def test_scripts_only_adapt(script):
    """A workflow script is a thin adapter: at most SCRIPT_LINES lines, no plan of the pipeline, and only the job's
    input, output, params and log (no config, no wildcards: what a job needs reaches it as its rule declares)."""
    text = script.read_text()
    assert len(text.splitlines()) <= SCRIPT_LINES, f"{script.name}: {len(text.splitlines())} lines"
    assert "halfcar.glue.dag" not in imported("script", script) and "Plan(" not in text
    used = set(re.findall(r"\bsm\.(\w+)", text))
    assert used <= {"input", "output", "params"}, used
    assert re.findall(r"\bsnakemake\b(?:\.\w+)?", text) == ["snakemake"], "snakemake is only handed to job()"


def test_the_speed_is_checked_where_a_case_meets_it():
    """halfcar.model.case.Case.at is the one caller of check_speed: every layer below takes the operating point."""
    callers = set()
    for module, path in MODULES.items():
        tree = ast.parse(path.read_text())
        if any(isinstance(n, ast.Call) and getattr(n.func, "id", getattr(n.func, "attr", None)) == "check_speed"
               for n in ast.walk(tree)):
            callers.add(module)
    assert callers == {"halfcar.model.case"}, callers


# --- the rules' code inputs (halfcar.glue.code) ------------------------------------------------------


def test_the_code_inputs_see_every_import_this_test_sees():
    """The pipeline's line scanner (halfcar.glue.code, fast enough for every start of Snakemake) against ast, module by
    module: the same modules of the package, no more, no fewer."""
    from halfcar.glue.code import import_graph

    graph = import_graph(str(PACKAGE.parents[1]))
    assert set(graph) == set(MODULES)
    for module, path in MODULES.items():
        assert set(graph[module]) == {m for m in imported(module, path) if m in MODULES}, module


def test_the_scanner_reads_every_form_of_import():
    """Parenthesised lists over lines, aliases, relative imports of a package's modules, imports inside functions; and
    not a word that only looks like one."""
    from halfcar.glue.code import imports_of

    known = {"halfcar", "halfcar.model", "halfcar.model.params", "halfcar.model.case", "halfcar.glue", "halfcar.glue.io"}
    text = ("from ..model import (\n    params,\n    case as c,\n)\n"
            "def f():\n    import halfcar.glue.io as io\n"
            "x = 'imported from elsewhere'  # import nothing\n")
    assert imports_of(text, "halfcar.glue.dag", False, known) == {"halfcar.model", "halfcar.model.params",
                                                                    "halfcar.model.case", "halfcar.glue.io"}
    assert imports_of("from . import io\n", "halfcar.glue", True, known) == {"halfcar.glue", "halfcar.glue.io"}


def test_each_data_file_is_an_input_of_the_rules_that_import_its_reader():
    """Every data file the package ships or reads from data/standards is listed (halfcar.glue.code.READS) for each
    module whose code names it in a string (the schemas by their suffix; docstrings aside), and for no other: a rule
    importing the module has the file among its inputs."""
    from fnmatch import fnmatch

    from halfcar.glue.code import READS, code_inputs

    def strings(path):  # the module's string constants, f-strings' parts included, docstrings left out
        tree = ast.parse(path.read_text())
        docs = {id(n.body[0].value) for n in ast.walk(tree) if isinstance(n, (ast.Module, ast.FunctionDef, ast.ClassDef))
                and n.body and isinstance(n.body[0], ast.Expr) and isinstance(n.body[0].value, ast.Constant)}
        return [n.value for n in ast.walk(tree) if isinstance(n, ast.Constant) and isinstance(n.value, str) and id(n) not in docs]

    root = PACKAGE.parents[1]
    data = [p.relative_to(root) for p in sorted(PACKAGE.rglob("*")) if p.suffix in (".yaml", ".json")]
    data += [p.relative_to(root) for p in sorted((root / "data/standards").glob("*.yaml"))]
    assert len(data) > 8
    for path in data:
        name = ".schema.json" if path.name.endswith(".schema.json") else path.name
        readers = {m for m, source in MODULES.items() if m != "halfcar.glue.code" and any(name in s for s in strings(source))}
        listed = {m for m, patterns in READS.items() if any(fnmatch(str(path), p) for p in patterns)}
        assert readers and listed == readers, (str(path), readers, listed)
    passive = code_inputs(root / "workflow/scripts/passive.py", str(root))
    assert {"data/standards/iso8608.yaml", "src/halfcar/model/systems.yaml", "src/halfcar/model/schemas/vehicle.schema.json"} \
        <= set(passive) and "src/halfcar/presentation/styles.yaml" not in passive
    assert "src/halfcar/presentation/styles.yaml" in code_inputs(root / "workflow/scripts/figure.py", str(root))
