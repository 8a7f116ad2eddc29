"""Workflow glue: settings validation, runs and provenance, the job wrapper and atomic output files. May import
every other wing; nothing else imports it."""
