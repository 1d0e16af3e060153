# SPDX-License-Identifier: GPL-3.0-or-later
"""accelcal.calibrate(path) gives accelcal-cli's JSON to the byte, and its error line
when the file cannot be used, on every real recording in ../shared/data."""

import csv
import io
import json
import pathlib

import numpy as np
import pytest

import accelcal
from conftest import cli_result, run_cli

SHARED = pathlib.Path(__import__("os").environ.get("ACCELCAL_SHARED_DIR", "/nonexistent")) / "data"
REAL_FILES = sorted(p for p in SHARED.glob("*/*") if p.is_file())


def test_the_real_recordings_are_there():
    assert len(REAL_FILES) >= 30, "expected the real recordings in " + str(SHARED)


@pytest.mark.parametrize("recording", REAL_FILES, ids=lambda p: p.parent.name + "/" + p.name)
def test_real_recording_same_json_or_same_error(recording, cli, tmp_path):
    expected, error_line = cli_result(cli, recording, tmp_path / "out")
    if expected is not None:
        assert accelcal.calibrate(recording).to_json() == expected
    else:
        with pytest.raises(accelcal.Error) as raised:
            accelcal.calibrate(recording)
        assert error_line == "accelcal-cli: error: " + str(raised.value)
        assert raised.value.file == str(recording)


@pytest.mark.parametrize("recording", REAL_FILES, ids=lambda p: p.parent.name + "/" + p.name)
def test_real_recording_reads_as_many_samples_as_the_cli_calibrates(recording, cli, tmp_path):
    expected, _ = cli_result(cli, recording, tmp_path / "out")
    if expected is None:
        with pytest.raises(accelcal.Error):
            accelcal.read(recording)
        return
    result = json.loads(expected)
    recording_read = accelcal.read(recording)
    assert len(recording_read) == result["samples"]
    assert recording_read.info["format"] == result["format"]
    assert recording_read.info["serial"] == result["serial"]
    assert (recording_read.temperature is not None) == result["temperature_available"]
    assert np.all(np.diff(recording_read.time_s) > 0)


OPTION_SETS = [
    ({}, []),
    ({"threshold": 8, "window": 20}, ["--threshold", "8", "--window", "20"]),
    ({"method": "ggir", "ggir_windows": True}, ["--method", "ggir", "--ggir-windows"]),
    ({"temperature": False, "accept_mg": 3.5}, ["--no-temperature", "--accept-mg", "3.5"]),
    ({"min_still": 100000, "keep_repeated": True}, ["--min-still", "100000", "--keep-repeated"]),
    ({"columns": {"time": 1, "x": 2, "y": 3, "z": 4, "temperature": "none"}, "units": "g"},
     ["--columns", "time=1,x=2,y=3,z=4,temperature=none", "--units", "g"]),
    # Any number of threads gives the same bytes.
    ({"threads": 1}, ["--threads", "2"]),
    ({"threads": 3}, ["--threads", "1"]),
]


@pytest.mark.parametrize("keywords,arguments", OPTION_SETS, ids=lambda v: repr(v))
def test_options_mean_what_the_command_line_options_mean(keywords, arguments, simulated, cli, tmp_path):
    expected, error_line = cli_result(cli, simulated, tmp_path / "out", *arguments)
    assert error_line is None
    assert accelcal.calibrate(simulated, **keywords).to_json() == expected


def test_ggir_row_is_the_study_tables_row(simulated, cli, tmp_path):
    cli_result(cli, simulated, tmp_path / "out")
    table = (tmp_path / "out" / "accelcal-ggir-coefficients.csv").read_text()
    result = accelcal.calibrate(simulated)
    assert result.to_ggir_csv() == table
    row = next(csv.DictReader(io.StringIO(table)))
    assert result.to_ggir()["offset.x"] == float(row["offset.x"])
    assert result.to_ggir()["n.10sec.windows"] == int(row["n.10sec.windows"])


def test_apply_gives_the_corrected_export(simulated, cli, tmp_path):
    done = run_cli(cli, "calibrate", simulated, "--out", tmp_path, "--corrected", "--quiet")
    assert done.returncode == 0, done.stderr
    corrected = np.loadtxt(next(tmp_path.glob("*.corrected.csv")), delimiter=",", skiprows=1)
    recording = accelcal.read(simulated)
    result = accelcal.calibrate(recording)
    x, y, z = result.apply(recording.x, recording.y, recording.z, recording.temperature)
    assert len(x) == len(corrected)
    np.testing.assert_array_equal(recording.time_s.round(6), corrected[:, 0].round(6))
    # The export writes the input's 5 decimals: equal to half its last digit.
    for axis, column in ((x, 1), (y, 2), (z, 3)):
        assert np.max(np.abs(axis - corrected[:, column])) <= 0.5e-5 + 1e-9


def test_the_refusal_is_never_applied(refused_by_offset, cli, tmp_path):
    expected, _ = cli_result(cli, refused_by_offset, tmp_path / "out")
    result = accelcal.calibrate(refused_by_offset)
    assert result.to_json() == expected
    assert not result.accepted
    # Fitted (offset_g is the fit's: 0.455 g on x), refused for that offset alone ...
    assert result.fitted and result.offset_g[0] > 0.4
    assert [f["code"] for f in result.findings if f["kind"] == "refusal"] == ["offset_implausible"]
    # ... and identity everywhere the result goes.
    applied = result.applied
    np.testing.assert_array_equal(applied.offset_g, [0, 0, 0])
    np.testing.assert_array_equal(applied.scale, [1, 1, 1])
    recording = accelcal.read(refused_by_offset)
    x, y, z = result.apply(recording.x, recording.y, recording.z, recording.temperature)
    np.testing.assert_array_equal(x, recording.x.astype(np.float64))
    row = result.to_ggir()
    assert (row["scale.x"], row["offset.x"], row["temperature.offset.x"]) == (1, 0, 0)
    assert result.to_biobank() == {"calOffset": [0, 0, 0], "calSlope": [1, 1, 1], "calTemp": [0, 0, 0]}
