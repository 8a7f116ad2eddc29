"""What the tests share, apart from the tests themselves: the scratch project and Snakemake runner (project), the
hand-typed implementation of the paper's models (independent) and what is built on it (handmade, engine_reference),
the ledger recomputed without the package (ledger_check), and the drivers of `make bench`, `make repro` and
`make test-slurm` (bench, repro, slurm_check)."""
