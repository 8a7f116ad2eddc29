"""Workflow glue: settings validation, runs and provenance, the job wrapper and atomic output files. May import
every other wing; nothing else imports it."""

# The shell's status of a command ended by Ctrl-C (128 + SIGINT): a job's (halfcar.glue.job) and make's step's
# (halfcar.glue.step). Here, where both already import from, so that neither adds the other to a rule's code inputs.
INTERRUPTED = 130
