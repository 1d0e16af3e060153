// SPDX-License-Identifier: GPL-3.0-or-later
// Plain CSV recordings: header row or none; columns found by name or position;
// time as Unix seconds or milliseconds, elapsed seconds, or date-time text (ISO-8601, or
// month or day first as an exporter declares); units g or m/s²
// (from the median vector magnitude, overridable); ',' ';' or tab; gzip read directly.
#pragma once

#include <limits>
#include <memory>
#include <string>

#include "accelcal/readers.h"
#include "csv_dialect.h"

namespace accelcal::readers {

/// What a format built on CSV (ActiLife's export) tells the CSV reader.
struct CsvSetup {
    std::size_t skipLines = 0;  // a preamble before the CSV proper
    bool dropZeroRows = false;  // rows with x = y = z = 0 exactly are a device's fill, not data
    RecordingInfo base;         // format, device, serial, time zone, metadata to start from
    CsvHints hints;             // the date order and column names the format declares
    /// The start the preamble states (Unix seconds on the file's clock; NaN: none): a
    /// time column that starts elsewhere wins, with a note (an excerpt of a longer export).
    double headerStartS = std::numeric_limits<double>::quiet_NaN();
};

std::unique_ptr<SampleReader> openCsv(const std::string& path, const ReadOptions& options,
                                      const CsvSetup& setup = {});

}  // namespace accelcal::readers
