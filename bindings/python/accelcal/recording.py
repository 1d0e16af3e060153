# SPDX-License-Identifier: GPL-3.0-or-later
"""A recording as numpy arrays: read from a file by accelcal's readers, or made in Python."""

import numpy as np

from . import _accelcal

_NS_PER_S = 1_000_000_000


def _datetime64_ns(time_s):
    # Whole seconds and the fraction apart: float seconds times 1e9 would lose the
    # nanoseconds (a 2026 Unix time in ns is beyond a double's 53 bits).
    whole = np.floor(time_s)
    ns = whole.astype(np.int64) * _NS_PER_S + np.round((time_s - whole) * _NS_PER_S).astype(np.int64)
    return ns.view("datetime64[ns]")


def _seconds(time):
    ns = np.asarray(time, dtype="datetime64[ns]").view(np.int64)
    whole, fraction = np.divmod(ns, _NS_PER_S)
    return whole.astype(np.float64) + fraction.astype(np.float64) / _NS_PER_S


class Recording:
    """Samples in g with their times, and what the file said about them.

    time_s:       float64, seconds on the device's clock (Unix seconds; local wall time
                  when the file gives no zone: see info["time_zone"])
    time:         the same as numpy datetime64[ns] (made on each access)
    x, y, z:      float32, g
    temperature:  float32, °C, or None when the recording has none
    info:         dict: path, format, device, serial, sample_rate_hz, header_rate_hz,
                  rate_source, time_zone, units, temperature_available, metadata (the
                  header's fields; participant fields only with
                  keep_personal_metadata=True), notes (what the reader noticed)

    A Recording read from a file calibrates exactly as the file does (calibrate(path)).
    """

    def __init__(self, time_s, x, y, z, temperature=None, *, name="", time_zone="UTC"):
        """A recording made in Python: times in seconds (increasing; Unix seconds in
        time_zone, or elapsed seconds), x, y, z in g, temperature in °C or None. Its
        rate is the median step of its times."""
        self.time_s = np.ascontiguousarray(time_s, dtype=np.float64)
        self.x, self.y, self.z = (np.ascontiguousarray(a, dtype=np.float32) for a in (x, y, z))
        self.temperature = None if temperature is None else np.ascontiguousarray(temperature, dtype=np.float32)
        self._info, self.info = _accelcal.info_for_arrays(name, self.time_s, self.temperature is not None,
                                                          time_zone)

    @classmethod
    def _from_reader(cls, time_s, x, y, z, temperature, info_object, info):
        recording = cls.__new__(cls)
        recording.time_s, recording.x, recording.y, recording.z = time_s, x, y, z
        recording.temperature = temperature
        recording._info, recording.info = info_object, info
        return recording

    @property
    def time(self):
        return _datetime64_ns(self.time_s)

    def __len__(self):
        return len(self.time_s)

    def __repr__(self):
        rate = self.info.get("sample_rate_hz")
        return "<accelcal.Recording {!r}: {} samples{}>".format(
            self.info.get("path", ""), len(self), " at {:g} Hz".format(rate) if rate else "")

    def to_dataframe(self):
        """A pandas DataFrame: time (datetime64[ns]), x, y, z and temperature when there
        is one; info in df.attrs["accelcal"]."""
        import pandas as pd

        columns = {"time": self.time, "x": self.x, "y": self.y, "z": self.z}
        if self.temperature is not None:
            columns["temperature"] = self.temperature
        frame = pd.DataFrame(columns, copy=False)
        frame.attrs["accelcal"] = dict(self.info)
        return frame

    @classmethod
    def from_dataframe(cls, frame, *, name=None, time_zone=None):
        """A recording from a DataFrame with columns time (datetime64, naive or with a
        zone), x, y, z in g and optionally temperature in °C, such as to_dataframe()
        gives. A zoned time is taken in UTC; a naive one keeps the zone its info says,
        else is taken as local time of an unknown zone."""
        missing = [c for c in ("time", "x", "y", "z") if c not in frame.columns]
        if missing:
            raise ValueError("the DataFrame has no column {} (it needs time, x, y, z)".format(", ".join(missing)))
        info = frame.attrs.get("accelcal", {})
        time = frame["time"]
        zone = getattr(time.dtype, "tz", None)
        if zone is not None:
            time = time.dt.tz_convert("UTC").dt.tz_localize(None)
            time_zone = time_zone or "UTC"
        temperature = frame["temperature"].to_numpy() if "temperature" in frame.columns else None
        return cls(_seconds(time.to_numpy()), frame["x"].to_numpy(), frame["y"].to_numpy(),
                   frame["z"].to_numpy(), temperature,
                   name=name if name is not None else info.get("path", ""),
                   time_zone=time_zone or info.get("time_zone") or "local time, zone unknown")
