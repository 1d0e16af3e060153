// SPDX-License-Identifier: GPL-3.0-or-later
// CSV fields as R (and so GGIR) writes and reads them: the coefficient files, the
// tables of a results folder, the exclusions. Private to the project (not installed).
#pragma once

#include <string>
#include <vector>

namespace accelcal {

/// Fields of one CSV line (double quotes as R writes them: a quote opens a field only
/// at its start, and "" in a quoted field is one quote).
std::vector<std::string> splitCsvLine(const std::string& line, char separator = ',');
/// In double quotes, inner quotes doubled, as R writes its strings.
std::string quotedCsvField(const std::string& text);
/// A CSV field, in double quotes when it needs them.
std::string csvField(const std::string& text);

}  // namespace accelcal
