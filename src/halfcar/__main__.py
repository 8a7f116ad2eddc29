"""``python -m halfcar``: the command line (:mod:`halfcar.glue.cli`)."""

from halfcar.glue.cli import main

main()
