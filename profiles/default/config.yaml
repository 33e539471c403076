# Local runs: `snakemake --profile profiles/default`
cores: 2
printshellcmds: true
rerun-incomplete: true
keep-going: false
