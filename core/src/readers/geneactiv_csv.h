// SPDX-License-Identifier: GPL-3.0-or-later
// GENEActiv's own CSV export (its PC software's "raw data" CSV, and omconvert's imitation
// -csv-format:ga): a 100-line "Key,Value" header (device, rate, start, subject), then
// one row a sample with no names: "2014-05-07 13:29:50:430,x,y,z,lux,button,temperature"
// (g, a colon before the milliseconds, °C). docs/formats.md section 3.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "accelcal/readers.h"

namespace accelcal::readers {

bool looksLikeGeneactivCsv(std::string_view head);

std::unique_ptr<SampleReader> openGeneactivCsv(const std::string& path, const ReadOptions& options);

}  // namespace accelcal::readers
