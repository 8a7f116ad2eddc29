"""Presentation: figures (one registered function per figure) and the report. Imports the science, never the
evidence or the workflow glue: what it shows arrives as tables."""
