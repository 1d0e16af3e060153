// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/read_option_text.h"

#include <algorithm>
#include <string>

#include "accelcal/error.h"

namespace accelcal {

namespace {
[[noreturn]] void refuse(const std::string& problem) {
    throw Error("", "options", problem);
}
}  // namespace

CsvColumns parseCsvColumns(std::string_view list) {
    CsvColumns c;
    std::size_t start = 0;
    while (start <= list.size()) {
        const std::size_t comma = std::min(list.find(',', start), list.size());
        const std::string item(list.substr(start, comma - start));
        const std::size_t eq = item.find('=');
        if (eq == std::string::npos) refuse("'" + item + "' is not name=position");
        const std::string name = item.substr(0, eq), value = item.substr(eq + 1);
        int* slot = name == "time"          ? &c.time
                    : name == "x"           ? &c.x
                    : name == "y"           ? &c.y
                    : name == "z"           ? &c.z
                    : name == "temperature" ? &c.temperature
                                            : nullptr;
        if (!slot) refuse("unknown column '" + name + "'");
        if (value == "none") {
            if (name == "time")
                c.noTime = true;
            else if (name == "temperature")
                c.noTemperature = true;
            else
                refuse(name + " cannot be none");
        } else {
            int position = 0;
            try {
                position = std::stoi(value);
            } catch (...) {
                position = 0;
            }
            if (position < 1) refuse(name + " needs a position from 1");
            *slot = position - 1;
        }
        start = comma + 1;
    }
    return c;
}

Units parseUnits(std::string_view name) {
    if (name == "auto") return Units::Auto;
    if (name == "g") return Units::G;
    if (name == "m/s2" || name == "m/s^2" || name == "mps2") return Units::MetersPerSecondSquared;
    if (name == "mg") return Units::Milligravity;
    refuse("use auto, g, m/s2 or mg");
}

const char* unitsName(Units units) {
    switch (units) {
        case Units::G:
            return "g";
        case Units::MetersPerSecondSquared:
            return "m/s2";
        case Units::Milligravity:
            return "mg";
        case Units::Auto:
            break;
    }
    return "auto";
}

char parseDelimiter(std::string_view name) {
    if (name.empty()) return 0;
    if (name == "tab" || name == "\\t" || name == "\t") return '\t';
    if (name == "," || name == ";") return name[0];
    refuse("use , ; or tab");
}

}  // namespace accelcal
