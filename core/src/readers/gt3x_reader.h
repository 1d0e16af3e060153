// SPDX-License-Identifier: GPL-3.0-or-later
// ActiGraph .gt3x: a zip archive holding info.txt and either log.bin (records of 1 s:
// ACTIVITY 12-bit, ACTIVITY2 16-bit, PARAMETERS, EVENT idle sleep, ...) or the older
// NHANES activity.bin (one 12-bit stream). docs/formats.md section 3.
#pragma once

#include <memory>
#include <string>

#include "accelcal/readers.h"

namespace accelcal::readers {

std::unique_ptr<SampleReader> openGt3x(const std::string& path, const ReadOptions& options);

}  // namespace accelcal::readers
