# SPDX-License-Identifier: GPL-3.0-or-later
"""accelcal: auto-calibration of wrist-worn accelerometer recordings (van Hees et al. 2014).

    import accelcal
    result = accelcal.calibrate("P01.cwa")             # the JSON result accelcal-cli writes
    result.accepted, result.error_after_mg, result.applied.offset_g
    recording = accelcal.read("P01.cwa")               # numpy arrays: time_s, x, y, z, temperature
    x, y, z = result.apply(recording.x, recording.y, recording.z, recording.temperature)
    result.to_ggir(), result.to_actipy(), result.to_biobank()

Options are accelcal-cli's with '_' for '-' (threshold=13, accept_mg=10,
method="ggir", temperature=False for --no-temperature, columns="time=1,x=2,y=3,z=4");
options() lists the numbers with their units, ranges and defaults. Errors are
accelcal.Error, whose text is the line accelcal-cli prints. Reading and fitting run
without the GIL; progress=callable(fraction, step) is called as they go, and an
exception it raises (or Ctrl-C) stops the work.
"""

import os

from ._error import Error
from . import _accelcal
from .recording import Recording
from .result import Coefficients, Result

__version__ = _accelcal.__version__
__all__ = ["Coefficients", "Error", "Recording", "Result", "calibrate", "option_names", "options", "read"]


def read(path, *, progress=None, keep_personal_metadata=False, **options):
    """The recording in path (.cwa, .bin, .gt3x, ActiLife or plain CSV, gzip too; the
    format from its content) as a Recording. options: units ("auto", "g", "m/s2", "mg"),
    columns, rate, delimiter, fill_idle_sleep (.gt3x), threads (0: one per core)."""
    time_s, x, y, z, temperature, info_object, info = _accelcal.read(
        os.fspath(path), options, progress, keep_personal_metadata)
    return Recording._from_reader(time_s, x, y, z, temperature, info_object, info)


def calibrate(source, *, progress=None, keep_personal_metadata=False, **options):
    """Calibrates a recording: a path (as accelcal-cli calibrate does, the same JSON to
    the byte), a Recording, or a pandas DataFrame (Recording.from_dataframe). A refused
    calibration is a Result with accepted False; Error when the file cannot be read or
    the options cannot be used."""
    if isinstance(source, (str, os.PathLike)):
        answer = _accelcal.calibrate_file(os.fspath(source), options, progress, keep_personal_metadata)
    else:
        if not isinstance(source, Recording):
            if type(source).__name__ != "DataFrame":
                raise TypeError("calibrate() takes a path, a Recording or a DataFrame, not " + type(source).__name__)
            source = Recording.from_dataframe(source)
        answer = _accelcal.calibrate_arrays(source._info, source.time_s, source.x, source.y, source.z,
                                            source.temperature, options, progress, keep_personal_metadata)
    return Result(answer["json"], answer["ggir_csv"])


def options():
    """The number options calibrate() takes: a list of dicts with name, command_line,
    json_key, unit, group, min, max, default, whole_number and help; the other options
    are listed by option_names()."""
    return _accelcal.number_options()


def option_names():
    """Every keyword calibrate() takes (read() takes the read options among them)."""
    return list(_accelcal.calibrate_option_names())
