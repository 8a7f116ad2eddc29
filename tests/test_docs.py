"""The API reference (docs/, `make docs`): its Python API page runs as written, and the entry points it documents
carry numpydoc sections (Parameters, Returns, Attributes), which Sphinx renders through numpydoc."""

from __future__ import annotations

import doctest
import inspect
import re

import pytest
from numpydoc.docscrape import ClassDoc, FunctionDoc

import halfcar
from support.project import ROOT

REFERENCE = (ROOT / "docs/reference.rst").read_text()
DOCUMENTED = re.findall(r"^\.\. auto(function|class):: halfcar\.(\w+)$", REFERENCE, flags=re.M)


def test_the_python_api_page_runs_as_written(monkeypatch):
    monkeypatch.chdir(ROOT)  # the page's paths are the project's, as a reader in its folder types them
    result = doctest.testfile(str(ROOT / "docs/python-api.rst"), module_relative=False, report=True,
                              optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    assert result.failed == 0 and result.attempted >= 12, result


def test_the_reference_documents_the_main_entry_points():
    names = {name for _, name in DOCUMENTED}
    assert {"design", "evaluate", "spectra", "Case", "OperatingPoint", "Vehicle", "Road", "Weights", "RoadMode"} <= names
    assert all(name in dir(halfcar) for name in names)  # public names of the package
    at = FunctionDoc(halfcar.Case.at)  # where a case meets a speed: documented with the case's members
    assert at["Parameters"] and at["Returns"] and at["Raises"]


@pytest.mark.parametrize("kind,name", DOCUMENTED)
def test_each_documented_entry_point_has_numpydoc_sections(kind, name):
    obj = getattr(halfcar, name)
    if kind == "function":
        doc = FunctionDoc(obj)
        if inspect.signature(obj).parameters:
            assert doc["Parameters"], f"{name}: no Parameters section"
        assert doc["Returns"], f"{name}: no Returns section"
    else:
        doc = ClassDoc(obj)
        assert doc["Parameters"] or doc["Attributes"], f"{name}: no Parameters or Attributes section"
    assert doc["Summary"], f"{name}: no summary line"
