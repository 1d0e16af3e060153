# SPDX-License-Identifier: GPL-3.0-or-later
"""Recordings made in Python: from arrays and pandas DataFrames, calibrated as the file."""

import json

import numpy as np
import pandas as pd
import pytest

import accelcal


def _without_input(result):
    data = dict(result)
    data.pop("input")
    return data


def test_a_read_recording_calibrates_as_its_file(simulated):
    from_file = accelcal.calibrate(simulated)
    from_memory = accelcal.calibrate(accelcal.read(simulated))
    assert from_memory["input"] is None
    assert _without_input(from_memory) == _without_input(from_file)


def test_dataframe_round_trip_keeps_every_sample(simulated):
    recording = accelcal.read(simulated)
    frame = recording.to_dataframe()
    assert list(frame.columns) == ["time", "x", "y", "z", "temperature"]
    assert frame["time"].dtype == "datetime64[ns]" and frame["x"].dtype == np.float32
    back = accelcal.Recording.from_dataframe(frame)
    np.testing.assert_array_equal(back.time_s, recording.time_s)
    for column in ("x", "y", "z", "temperature"):
        np.testing.assert_array_equal(getattr(back, column), getattr(recording, column))
    from_frame = accelcal.calibrate(frame)
    from_file = accelcal.calibrate(simulated)
    assert from_frame["format"] == "arrays"
    for key in ("applied", "error_before_mg", "error_after_mg", "still_windows", "accepted", "findings"):
        assert from_frame[key] == from_file[key], key


def test_a_zoned_dataframe_is_taken_in_utc(simulated):
    frame = accelcal.read(simulated).to_dataframe()
    zoned = frame.assign(time=frame["time"].dt.tz_localize("UTC").dt.tz_convert("Europe/Berlin"))
    recording = accelcal.Recording.from_dataframe(zoned)
    np.testing.assert_array_equal(recording.time_s, accelcal.Recording.from_dataframe(frame).time_s)
    assert recording.info["time_zone"] == "UTC"


def test_arrays_that_are_not_a_recording_are_refused():
    with pytest.raises(accelcal.Error, match="do not increase"):
        accelcal.Recording([0, 1, 1], [0, 0, 0], [0, 0, 0], [1, 1, 1])
    with pytest.raises(ValueError, match="no column y"):
        accelcal.Recording.from_dataframe(pd.DataFrame({"time": [], "x": [], "z": []}))
    recording = accelcal.Recording(np.arange(10.0), np.zeros(10), np.zeros(10), np.ones(10))
    recording.y = np.zeros(9, dtype=np.float32)
    with pytest.raises(accelcal.Error, match="as many samples"):
        accelcal.calibrate(recording)


def test_a_simple_recording_from_arrays(simulated):
    recording = accelcal.read(simulated)
    made = accelcal.Recording(recording.time_s, recording.x, recording.y, recording.z,
                              recording.temperature, name="made")
    assert made.info["sample_rate_hz"] == pytest.approx(10)
    result = accelcal.calibrate(made)
    assert result.file == "made" and result.accepted
