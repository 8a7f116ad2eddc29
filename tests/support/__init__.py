"""Helpers shared by the tests (independent references built on tests/independent.py)."""
