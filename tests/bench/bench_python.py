#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""What calling accelcal from Python costs against accelcal-cli, per file: prints
figures (medians of paired runs), not a timed test.

    PYTHONPATH=build/bindings/python tests/bench/bench_python.py build/app/cli/accelcal-cli [--files N] [--quick]

The same one-day 10 Hz simulated recordings are calibrated
  a) by accelcal.calibrate(path) in one Python process (import included),
  b) by one accelcal-cli calibrate process over all of them (its tables included),
  c) by one accelcal-cli process per file, as a Python loop over subprocess would.
"""

import argparse
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time


def timed(command):
    start = time.perf_counter()
    subprocess.run(command, check=True)
    return time.perf_counter() - start


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("cli")
    parser.add_argument("--files", type=int, default=20)
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--quick", action="store_true", help="2 files, 1 run: keeps the script from rotting")
    args = parser.parse_args()
    files, runs = (2, 1) if args.quick else (args.files, args.runs)
    with tempfile.TemporaryDirectory() as scratch:
        scratch = pathlib.Path(scratch)
        recordings = []
        for i in range(files):
            path = scratch / "day{:03d}.csv".format(i)
            subprocess.run([args.cli, "simulate", "--days", "1", "--rate", "10", "--seed", str(i + 1), "--quiet",
                            str(path)], check=True)
            recordings.append(str(path))
        python_loop = "import accelcal, sys\nfor path in sys.argv[1:]:\n    accelcal.calibrate(path)\n"
        figures = {"python": [], "cli_once": [], "cli_per_file": []}
        for run in range(runs):
            # Paired: the three in each run, their order turned each time.
            jobs = [
                ("python", lambda: timed([sys.executable, "-c", python_loop, *recordings])),
                ("cli_once", lambda: timed([args.cli, "calibrate", *recordings, "--out",
                                            str(scratch / "once{}".format(run)), "--quiet"])),
                ("cli_per_file", lambda: sum(timed([args.cli, "calibrate", r, "--out",
                                                    str(scratch / "each{}".format(run)), "--quiet"])
                                             for r in recordings)),
            ]
            for name, job in jobs[run % 3:] + jobs[:run % 3]:
                figures[name].append(job())
        median = {name: statistics.median(times) for name, times in figures.items()}
        print("{} one-day 10 Hz recordings, {} runs (medians):".format(files, runs))
        for name, label in (("python", "accelcal.calibrate, one Python process"),
                            ("cli_once", "accelcal-cli, one process for all"),
                            ("cli_per_file", "accelcal-cli, one process a file")):
            print("  {:40s} {:7.3f} s  {:6.1f} ms a file  {:5.2f}x accelcal-cli once".format(
                label, median[name], 1000 * median[name] / files, median[name] / median["cli_once"]))


if __name__ == "__main__":
    main()
