// SPDX-License-Identifier: GPL-3.0-or-later
// Plain CSV recordings: header row or none; columns found by name or position;
// time as Unix seconds or milliseconds, elapsed seconds, or ISO-8601; units g or m/s²
// (from the median vector magnitude, overridable); ',' ';' or tab; gzip read directly.
#pragma once

#include <memory>
#include <string>

#include "accelcal/readers.h"

namespace accelcal::readers {

/// What a format built on CSV (ActiLife's export) tells the CSV reader.
struct CsvSetup {
    std::size_t skipLines = 0;  // a preamble before the CSV proper
    bool dropZeroRows = false;  // rows with x = y = z = 0 exactly are a device's fill, not data
    RecordingInfo base;         // format, device, serial, time zone, metadata to start from
};

std::unique_ptr<SampleReader> openCsv(const std::string& path, const ReadOptions& options,
                                      const CsvSetup& setup = {});

}  // namespace accelcal::readers
