// SPDX-License-Identifier: GPL-3.0-or-later
// GENEActiv .bin (Activinsights): a text header of "Key:Value" lines, then pages of
// 300 samples in hex, each page with its time and temperature. docs/formats.md section 2.
#pragma once

#include <memory>
#include <string>
#include <string_view>

#include "accelcal/readers.h"

namespace accelcal::readers {

/// "geneactiv" for a GENEActiv header, "genea" for the old Unilever GENEA, "" otherwise.
std::string geneactivKind(std::string_view head);

std::unique_ptr<SampleReader> openGeneactiv(const std::string& path, const ReadOptions& options);

}  // namespace accelcal::readers
