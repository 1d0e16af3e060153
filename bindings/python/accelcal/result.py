# SPDX-License-Identifier: GPL-3.0-or-later
"""A calibration result: the JSON accelcal-cli writes, its coefficients as arrays, and the
other tools' forms of them."""

import collections.abc
import csv
import io
import json

import numpy as np

from . import _accelcal


def _typed(text):
    if text in ("TRUE", "FALSE"):
        return text == "TRUE"
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return text


class Coefficients:
    """cal = (raw + offset_g) * scale + (T - reference_temperature_c) * temperature_coefficient_g_per_c,
    per axis (GGIR's form); reference_temperature_c is None without temperature terms."""

    def __init__(self, applied):
        self.offset_g = np.array(applied["offset_g"], dtype=np.float64)
        self.scale = np.array(applied["scale"], dtype=np.float64)
        self.temperature_coefficient_g_per_c = np.array(applied["temperature_coefficient_g_per_c"], dtype=np.float64)
        self.reference_temperature_c = applied["reference_temperature_c"]

    def __repr__(self):
        return "<accelcal.Coefficients offset_g={} scale={} temperature_coefficient_g_per_c={} reference_temperature_c={}>".format(
            self.offset_g.tolist(), self.scale.tolist(), self.temperature_coefficient_g_per_c.tolist(),
            self.reference_temperature_c)


class Result(collections.abc.Mapping):
    """The result of one recording: a read-only mapping with the keys of the JSON
    accelcal-cli writes (result["error_after_mg"], also result.error_after_mg).

    accepted: whether the calibration may be applied. applied: the Coefficients to apply
    (identity when the calibration was refused: a refused fit is never applied).
    """

    def __init__(self, json_text, ggir_csv):
        self._json_text = json_text
        self._data = json.loads(json_text)
        self._ggir_csv = ggir_csv

    def __getitem__(self, key):
        return self._data[key]

    def __iter__(self):
        return iter(self._data)

    def __len__(self):
        return len(self._data)

    def __getattr__(self, name):
        if name.startswith("_"):
            raise AttributeError(name)
        try:
            return self._data[name]
        except KeyError:
            raise AttributeError("a result has no key {!r}".format(name)) from None

    def __repr__(self):
        return "<accelcal.Result {!r}: {}, error {} mg -> {} mg>".format(
            self._data.get("file"), "accepted" if self._data.get("accepted") else "refused",
            self._data.get("error_before_mg"), self._data.get("error_after_mg"))

    def __reduce__(self):
        return (Result, (self._json_text, self._ggir_csv))

    @property
    def applied(self):
        return Coefficients(self._data["applied"])

    def apply(self, x, y, z, temperature=None):
        """x, y, z (g) calibrated with the applied coefficients, as float64 arrays, as
        accelcal-cli's corrected export computes them; temperature (°C) is needed when
        the coefficients have temperature terms."""
        return _accelcal.apply(self._data["applied"], x, y, z, temperature)

    def apply_to(self, recording):
        """A corrected copy of a Recording (its times and temperature shared)."""
        from .recording import Recording

        x, y, z = self.apply(recording.x, recording.y, recording.z, recording.temperature)
        return Recording._from_reader(recording.time_s, x.astype(np.float32), y.astype(np.float32),
                                      z.astype(np.float32), recording.temperature, recording._info,
                                      dict(recording.info))

    def to_json(self):
        """The JSON text, as accelcal-cli writes it into <file>.<tag>.calibration.json."""
        return self._json_text

    def to_ggir(self):
        """This recording's row of the CSV GGIR takes as backup.cal.coef (column name ->
        value: numbers as float or int, use.temperature as bool), as accelcal-cli's
        accelcal-ggir-coefficients.csv gives it."""
        row = next(csv.DictReader(io.StringIO(self._ggir_csv)))
        return {name: _typed(value) for name, value in row.items()}

    def to_ggir_csv(self):
        """The same as a whole CSV (the header and this row)."""
        return self._ggir_csv

    def to_actipy(self):
        """actipy's calibration info keys (CalibxIntercept ... CalibzSlopeT)."""
        return dict(self._data["applied_in_other_forms"]["actipy_info"])

    def to_biobank(self):
        """biobank's accProcess options for the applied coefficients, as lists:
        {"calOffset": [x, y, z], "calSlope": [...], "calTemp": [...]}; " ".join of each
        (as text) gives its files.csv cell."""
        words = self._data["applied_in_other_forms"]["biobank_options"].split()
        return {words[i][2:]: [float(v) for v in words[i + 1:i + 4]] for i in range(0, len(words), 4)}

    def to_omconvert(self):
        """omconvert's -calibration text (its temperature terms in omconvert's AX3
        temperature scale), or None for a recording that is not an Axivity .cwa."""
        return self._data["applied_in_other_forms"]["omconvert_calibration"]
