// Plain CSV recordings: header row or none; columns found by name or position;
// time as Unix seconds or milliseconds, elapsed seconds, or ISO-8601; units g or m/s²
// (from the median vector magnitude, overridable); ',' ';' or tab; gzip read directly.
#pragma once

#include <memory>
#include <string>

#include "accelcal/readers.h"

namespace accelcal::readers {

std::unique_ptr<SampleReader> openCsv(const std::string& path, const ReadOptions& options);

}  // namespace accelcal::readers
