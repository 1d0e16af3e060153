// SPDX-License-Identifier: GPL-3.0-or-later
// Text from files is bytes: a CP1252 CSV header, a Latin-1 subject code, a %E9 in a .cwa
// annotation. Results are UTF-8 (JSON must be), so text that is not valid UTF-8 is read
// as Windows-1252, the superset of Latin-1 that such files are written in; a byte it
// leaves undefined becomes U+FFFD. Valid UTF-8 passes unchanged.
#pragma once

#include <string>
#include <string_view>

namespace accelcal::text {

bool isValidUtf8(std::string_view text);
std::string asUtf8(std::string_view text);

}  // namespace accelcal::text
