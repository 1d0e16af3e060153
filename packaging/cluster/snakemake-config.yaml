# SPDX-License-Identifier: GPL-3.0-or-later
# The study for packaging/cluster/Snakefile: copy it, edit it, and give it with
#   snakemake -s .../Snakefile --configfile study.yaml --cores 2
# (any key can also be given on the command line: --config out=results2).

# The recordings: a folder (its files with the extensions below; not its subfolders
# unless recursive) and/or a list file (one path a line; blank lines and # comments
# skipped; relative paths are relative to the folder snakemake runs in).
# Each recording's id is its file name without the extension (P01.cwa -> P01): two
# recordings with one id are refused.
recordings: recordings
# list: all-files.txt
recursive: false
extensions: [gt3x, cwa, cwa.gz, bin, csv, csv.gz]

# Ids left out, e.g. a file that cannot be read, so that the tables can be built.
exclude: []

# Where the results and the tables go: OUT/{id}.calibration.json, OUT/logs/{id}.log,
# OUT/accelcal-summary.csv, OUT/accelcal-ggir-coefficients.csv,
# OUT/accelcal-biobank-files.csv.
out: results

# The program (default: $ACCELCAL_CLI, else accelcal-cli on PATH).
# cli: /usr/bin/accelcal-cli

# More accelcal-cli calibrate options, one list item per word, e.g. [--method, ggir].
options: []
# accelcal-cli summarize options, e.g. [--ggir-csv-accepted-only].
summary_options: []

# A failing calibration is tried again this many times; each attempt asks for
# mem_mb and runtime (minutes) times the attempt number (Slurm uses them).
retries: 2
mem_mb: 512
runtime: 60
