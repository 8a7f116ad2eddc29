# Local runs (picked up automatically by snakemake from workflow/profiles/default).
cores: 2
rerun-incomplete: true
printshellcmds: false
keep-going: false
latency-wait: 5
