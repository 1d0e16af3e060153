# SPDX-License-Identifier: GPL-3.0-or-later
"""The module's own behaviour: options, errors, progress and cancelling, the GIL, the
coefficient forms, and the answer checked against the simulation's truth."""

import json
import os
import pickle
import signal
import threading
import time

import numpy as np
import pytest

import accelcal


def test_the_truth_is_found(simulated):
    truth = json.loads(simulated.with_suffix(".truth.json").read_text())["intercept_form"]
    result = accelcal.calibrate(simulated)
    assert result.accepted
    assert result.error_after_mg < 2 < 10 < result.error_before_mg
    # In the intercept form (its temperature uncentred), against the simulator's truth.
    found = result.to_biobank()
    np.testing.assert_allclose(found["calSlope"], truth["slope"], atol=0.002)
    np.testing.assert_allclose(found["calOffset"], truth["intercept_g"], atol=0.004)
    np.testing.assert_allclose(found["calTemp"], truth["slope_t_g_per_c"], atol=1e-4)


def test_options_lists_the_command_lines_numbers_with_their_defaults(simulated):
    numbers = {o["name"]: o for o in accelcal.options()}
    assert {"window", "threshold", "accept_mg", "min_still"} <= set(numbers)
    written = accelcal.calibrate(simulated)["options"]
    for option in numbers.values():
        assert written[option["json_key"]] == option["default"], option["name"]
    assert numbers["threshold"]["unit"] == "mg" and numbers["threshold"]["command_line"] == "--threshold"
    assert set(accelcal.option_names()) >= set(numbers) | {"method", "temperature", "columns"}


@pytest.mark.parametrize("keywords,message", [
    ({"threshold": 500}, "options: threshold is 500; it must be from 0.5 to 200 mg"),
    ({"thresh": 5}, "options: calibrate() takes no option thresh (it takes window,"),
    ({"threshold": "5"}, "options: threshold needs a number, not str"),
    ({"temperature": "no"}, "options: temperature needs True or False"),
    ({"method": "best"}, "options: method: "),
    ({"units": "kg"}, "options: units: use auto, g, m/s2 or mg"),
    ({"columns": "x=0"}, "options: columns: x needs a position from 1"),
    ({"min_still": 2.5}, "options: min_still needs a whole number, not 2.5"),
    ({"threads": -1}, "options: threads needs 1 or more, or 0 for one per core"),
    ({"threads": 1.5}, "options: threads needs a whole number, not float"),
])
def test_bad_options_are_refused_plainly(keywords, message, simulated):
    with pytest.raises(accelcal.Error) as raised:
        accelcal.calibrate(simulated, **keywords)
    assert str(raised.value).startswith(message)
    assert raised.value.where == "options"


def test_a_missing_file_names_itself(tmp_path):
    missing = tmp_path / "none.cwa"
    with pytest.raises(accelcal.Error) as raised:
        accelcal.read(missing)
    assert raised.value.file == str(missing)
    assert str(raised.value).startswith(str(missing) + ": ")


def test_progress_is_reported_and_an_exception_in_it_stops_the_work(simulated):
    seen = []
    accelcal.calibrate(simulated, progress=lambda fraction, step: seen.append((fraction, step)))
    steps = [step for _, step in seen]
    assert "fitting" in steps and len(seen) > 10
    assert all(0 <= fraction <= 1 for fraction, _ in seen)

    class Stop(Exception):
        pass

    def stop_halfway(fraction, step):
        if fraction > 0.5:
            raise Stop()

    with pytest.raises(Stop):
        accelcal.calibrate(simulated, progress=stop_halfway)
    with pytest.raises(Stop):
        accelcal.read(simulated, progress=stop_halfway)


def test_reading_and_fitting_let_other_threads_run(simulated):
    # Another thread counts while the main thread sleeps (the GIL free), then while it
    # calibrates: without the GIL released it would count only for the few switch
    # intervals (5 ms each) around the call, not through it.
    counted = [0]
    running = threading.Event()
    running.set()

    def count():
        while running.is_set():
            counted[0] += 1

    counter = threading.Thread(target=count)
    counter.start()
    try:
        start, before = time.perf_counter(), counted[0]
        time.sleep(0.2)
        free_rate = (counted[0] - before) / (time.perf_counter() - start)
        start, before = time.perf_counter(), counted[0]
        accelcal.calibrate(simulated)
        accelcal.read(simulated)
        busy_rate = (counted[0] - before) / (time.perf_counter() - start)
    finally:
        running.clear()
        counter.join()
    assert busy_rate > 0.2 * free_rate, "counted {:.0f}/s while calibrating, {:.0f}/s free".format(
        busy_rate, free_rate)


def test_results_pickle_and_give_the_peers_forms(simulated):
    result = accelcal.calibrate(simulated)
    again = pickle.loads(pickle.dumps(result))
    assert again.to_json() == result.to_json() and dict(again) == dict(result)
    actipy = result.to_actipy()
    biobank = result.to_biobank()
    assert biobank["calSlope"] == pytest.approx([actipy["Calib{}Slope".format(a)] for a in "xyz"])
    assert biobank["calOffset"] == pytest.approx([actipy["Calib{}Intercept".format(a)] for a in "xyz"])
    ggir = result.to_ggir()
    np.testing.assert_allclose([ggir["scale." + a] for a in "xyz"], result.applied.scale, rtol=1e-12)
    assert ggir["use.temperature"] is True


def test_apply_needs_the_temperature_for_temperature_terms(simulated):
    result = accelcal.calibrate(simulated)
    recording = accelcal.read(simulated)
    with pytest.raises(accelcal.Error, match="temperature"):
        result.apply(recording.x, recording.y, recording.z)
    corrected = result.apply_to(recording)
    assert corrected.x.dtype == np.float32 and len(corrected) == len(recording)
    # The corrected recording needs no further calibration.
    again = accelcal.calibrate(corrected)
    np.testing.assert_allclose(again.applied.scale, [1, 1, 1], atol=2e-4)


def test_ctrl_c_stops_the_work_at_once(simulated):
    # SIGINT from another thread while the main thread is in the C++ work without a
    # callback: the work stops at its next progress step, not when it would have ended.
    start = time.perf_counter()
    accelcal.calibrate(simulated)
    whole_s = time.perf_counter() - start
    timer = threading.Timer(whole_s / 10, os.kill, (os.getpid(), signal.SIGINT))
    start = time.perf_counter()
    timer.start()
    with pytest.raises(KeyboardInterrupt):
        accelcal.calibrate(simulated)
    stopped_after_s = time.perf_counter() - start
    timer.join()
    assert stopped_after_s < whole_s / 2, "stopped after {:.3f} s of {:.3f} s".format(stopped_after_s, whole_s)


def test_two_threads_calibrate_at_once_as_one_after_the_other(simulated, refused_by_offset):
    alone = [accelcal.calibrate(p).to_json() for p in (simulated, refused_by_offset)]
    together = [None, None]

    def calibrate(i, path):
        together[i] = accelcal.calibrate(path).to_json()

    threads = [threading.Thread(target=calibrate, args=(i, p)) for i, p in enumerate((simulated, refused_by_offset))]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert together == alone
