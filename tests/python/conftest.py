# SPDX-License-Identifier: GPL-3.0-or-later
"""What the Python module's tests share: accelcal-cli (the reference every answer is
checked against), the real recordings in ../shared/data, and simulated recordings with a
known truth. CTest sets ACCELCAL_CLI and ACCELCAL_SHARED_DIR (tests/CMakeLists.txt)."""

import os
import pathlib
import subprocess

import pytest


def _required_path(variable):
    value = os.environ.get(variable)
    if not value or not os.path.exists(value):
        pytest.exit("{} must name an existing path (it is {!r})".format(variable, value), returncode=2)
    return pathlib.Path(value)


@pytest.fixture(scope="session")
def cli():
    return _required_path("ACCELCAL_CLI")


@pytest.fixture(scope="session")
def shared_data():
    return _required_path("ACCELCAL_SHARED_DIR") / "data"


def run_cli(cli, *arguments):
    return subprocess.run([str(cli), *map(str, arguments)], capture_output=True, text=True)


def cli_result(cli, recording, out, *options):
    """accelcal-cli's JSON result for recording (text), or its error line (None, line)."""
    done = run_cli(cli, "calibrate", recording, "--out", out, "--quiet", *options)
    results = sorted(pathlib.Path(out).glob("*.calibration.json"))
    if done.returncode == 0:
        assert len(results) == 1, done.stderr
        return results[0].read_text(), None
    assert done.returncode == 1, done.stderr
    assert not results
    return None, done.stderr.strip()


@pytest.fixture(scope="session")
def simulated(cli, tmp_path_factory):
    """Two days at 10 Hz with the simulator's default miscalibration, and its truth."""
    folder = tmp_path_factory.mktemp("simulated")
    path = folder / "two-days.csv"
    done = run_cli(cli, "simulate", "--days", 2, "--rate", 10, "--seed", 7, "--quiet", path)
    assert done.returncode == 0, done.stderr
    return path


@pytest.fixture(scope="session")
def refused_by_offset(cli, tmp_path_factory):
    """A recording fitted and then refused for one rule alone: its 0.45 g offset."""
    folder = tmp_path_factory.mktemp("refused")
    path = folder / "offset.csv"
    done = run_cli(cli, "simulate", "--days", 2, "--rate", 10, "--offset", "0.45,0.01,-0.02", "--quiet", path)
    assert done.returncode == 0, done.stderr
    return path
