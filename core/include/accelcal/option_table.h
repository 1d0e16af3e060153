// SPDX-License-Identifier: GPL-3.0-or-later
// The numbers a user sets (window, threshold, guard, acceptance rules...), each once:
// its name, unit, range, help and the PipelineOptions field it sets. The command line
// parses and explains them from here, the desktop's spin boxes take their ranges and
// tooltips from here, the JSON result writes them under their keys, and validate()
// checks them for every caller. Defaults are the fields' own (PipelineOptions{}).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "accelcal/file_calibration.h"

namespace accelcal {

struct NumberOption {
    std::string_view name;                  // the command line's --name
    std::string_view jsonKey;               // the key in the result's "options"
    std::string_view metavar;               // what the value is, in the help: MG, S, G, N
    std::string_view unit;                  // as shown after a value: "mg", "s", "g", "" (a count)
    std::string_view group;                 // the help's section
    double min, max;                        // the range, inclusive, in the unit shown
    int decimals;                           // 0: a whole number
    std::string_view help;                  // one sentence, for the help and the tooltip
    double (*get)(const PipelineOptions&);  // in the unit shown
    void (*set)(PipelineOptions&, double);

    double defaultValue() const { return get(PipelineOptions{}); }
    /// "13 mg", "10" : a value as the help and messages write it.
    std::string format(double value) const;
    /// "from 0.5 to 200 mg"
    std::string rangeText() const;
};

/// Every number option, in the help's order.
const std::vector<NumberOption>& numberOptions();
/// The option of that name; throws std::out_of_range for a name not in the table.
const NumberOption& numberOption(std::string_view name);

/// Throws Error (where: "options") naming the first option out of its range, or the
/// rules between them (the SD floor below the threshold). Every caller runs it before
/// calibrating: the command line, the desktop, the library.
void validate(const PipelineOptions& options);

}  // namespace accelcal
