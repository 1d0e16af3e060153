// SPDX-License-Identifier: GPL-3.0-or-later
// ActiGraph ActiLife CSV exports: a 10-line header (rate, start date and time, serial,
// epoch period), then x, y, z in g with no times, or a Timestamp column in IMU exports.
// Count (epoch) files share the header and are refused. docs/formats.md section 4.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "accelcal/readers.h"

namespace accelcal::readers {

bool looksLikeActilifeCsv(std::string_view head);

std::unique_ptr<SampleReader> openActilifeCsv(const std::string& path, const ReadOptions& options);

}  // namespace accelcal::readers
