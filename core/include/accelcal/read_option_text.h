// SPDX-License-Identifier: GPL-3.0-or-later
// The read options as text, as the command line and the Python module take them, parsed
// in one place. Each throws Error (where: "options") whose problem names no option, so
// that each caller can prefix it with the option as its user typed it.
#pragma once

#include <string_view>

#include "accelcal/readers.h"

namespace accelcal {

/// "time=1,x=2,y=3,z=4,temperature=5": 1-based positions; time=none for a file without
/// times, temperature=none to ignore a temperature column.
CsvColumns parseCsvColumns(std::string_view list);
/// "auto", "g", "m/s2" (also "m/s^2", "mps2") or "mg".
Units parseUnits(std::string_view name);
/// The name parseUnits reads: "auto", "g", "m/s2" or "mg".
const char* unitsName(Units units);
/// ",", ";" or "tab" (also "\t"); "" detects (0).
char parseDelimiter(std::string_view name);

}  // namespace accelcal
