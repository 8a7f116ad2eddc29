"""Sphinx configuration of the API reference (``make docs``: ``sphinx-build -W``, every warning an error)."""

import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1] / "src"))  # the checkout's package, as the pipeline's jobs use it

project = "halfcar-preview"
author = "The halfcar-preview developers"
extensions = ["sphinx.ext.autodoc", "numpydoc"]
# The user guide is the Markdown beside these pages (method.md, studies.md, ...): read as it is, not built here.
exclude_patterns = ["_build", "*.md"]
root_doc = "index"
autodoc_member_order = "bysource"
autodoc_typehints = "none"  # the numpydoc sections carry the types, in words and units
numpydoc_show_class_members = False  # each class lists the members it documents itself
numpydoc_class_members_toctree = False
html_theme = "alabaster"
html_static_path = []
