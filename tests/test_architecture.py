"""The wings of src/halfcar and the direction of their imports, read from the source (not from an import)."""

import ast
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
                if not node.module:
                    out |= {f"{name}.{a.name}" for a in node.names}
            else:
                out.add(node.module)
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
    bad = tmp_path / "halfcar" / "models.py"
    bad.parent.mkdir()
    bad.write_text("from .evidence.claims import check_claims\n")
    targets = imported("halfcar.models", bad)
    assert "halfcar.evidence.claims" in targets and wing_of("halfcar.evidence.claims") not in ALLOWED["science"]


def test_benchmark_driver_is_not_in_the_package():
    assert not (PACKAGE / "bench.py").exists()
    assert (PACKAGE.parents[1] / "tests" / "bench.py").exists()


def test_nothing_imports_the_entry_point():
    for module, path in MODULES.items():
        assert "halfcar.__main__" not in imported(module, path), module
    assert imported("halfcar.__main__", MODULES["halfcar.__main__"]) == {"halfcar.glue.cli"}


def test_the_eom_route_shares_no_model_assembly_with_the_psd_chain():
    """halfcar.eom writes the equations of motion itself: it imports none of the modules that assemble the PSD
    chain's closed loop (design objects and parameters come in as values)."""
    assembly = {"halfcar.linear", "halfcar.models", "halfcar.augment", "halfcar.engine", "halfcar.psd"}
    assert not imported("halfcar.eom", MODULES["halfcar.eom"]) & assembly
