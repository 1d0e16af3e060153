// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/option_table.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "accelcal/error.h"

namespace accelcal {

namespace {

// Ranges: what can mean something, not what the code survives. A window shorter than 2 s
// holds no stillness worth the name at 1 Hz and longer than 10 min is no longer "still";
// an SD threshold above 200 mg takes walking as still; a guard above 16 g is beyond every
// wrist device's range; below 0.05 g the sphere criterion asks nothing of an axis.
const std::vector<NumberOption> kNumbers = {
    {"window", "window_s", "S", "s", "Still windows", 2, 600, 0, "window length in seconds",
     [](const PipelineOptions& o) { return o.features.windowS; },
     [](PipelineOptions& o, double v) { o.features.windowS = v; }},
    {"threshold", "threshold_mg", "MG", "mg", "Still windows", 0.5, 200, 1,
     "still when the SD of every axis is below this, in mg",
     [](const PipelineOptions& o) { return o.stillness.sdThresholdG * 1000; },
     [](PipelineOptions& o, double v) { o.stillness.sdThresholdG = v / 1000; }},
    {"guard", "guard_g", "G", "g", "Still windows", 0.5, 16, 1,
     "... and |mean| of every axis below this, in g, to keep out clipping",
     [](const PipelineOptions& o) { return o.stillness.meanGuardG; },
     [](PipelineOptions& o, double v) { o.stillness.meanGuardG = v; }},
    {"min-sd", "min_sd_mg", "MG", "mg", "Still windows", 0, 100, 2,
     "... and the SD of every axis at least this, in mg, to drop imputed data; 0 is off",
     [](const PipelineOptions& o) { return o.stillness.minSdG * 1000; },
     [](PipelineOptions& o, double v) { o.stillness.minSdG = v / 1000; }},
    {"accept-mg", "accept_error_mg", "MG", "mg", "Fit and acceptance", 0.1, 1000, 1,
     "accept only when the error after is below this",
     [](const PipelineOptions& o) { return o.calibration.acceptErrorMg; },
     [](PipelineOptions& o, double v) { o.calibration.acceptErrorMg = v; }},
    {"min-still", "min_still_windows", "N", "", "Fit and acceptance", 1, 1e7, 0,
     "still windows needed",
     [](const PipelineOptions& o) {
         return static_cast<double>(o.calibration.gates.minStillWindows);
     },
     [](PipelineOptions& o, double v) {
         o.calibration.gates.minStillWindows = static_cast<std::size_t>(v);
     }},
    {"sphere", "sphere_criterion_g", "G", "g", "Fit and acceptance", 0.05, 1, 2,
     "every axis needs still means below -G and above +G",
     [](const PipelineOptions& o) { return o.calibration.gates.sphereCriterionG; },
     [](PipelineOptions& o, double v) { o.calibration.gates.sphereCriterionG = v; }},
    {"max-uncertainty-mg", "max_uncertainty_mg", "MG", "mg", "Fit and acceptance", 0.1, 1000, 1,
     "refuse when the calibration uncertainty (95 % bound on the corrected norm's error, worst "
     "direction) is "
     "above this",
     [](const PipelineOptions& o) { return o.calibration.identifiability.maxUncertaintyMg; },
     [](PipelineOptions& o, double v) { o.calibration.identifiability.maxUncertaintyMg = v; }},
    {"min-orientations", "min_orientations", "N", "", "Fit and acceptance", 1, 1000, 0,
     "distinct orientations (postures 15 degrees apart) the still windows need",
     [](const PipelineOptions& o) {
         return static_cast<double>(o.calibration.identifiability.minOrientations);
     },
     [](PipelineOptions& o, double v) {
         o.calibration.identifiability.minOrientations = static_cast<std::size_t>(v);
     }},
};

std::string number(double v, int decimals) {
    char buf[48];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, v);
    std::string s = buf;
    if (s.find('.') != std::string::npos) {  // 13.0 -> 13, 0.30 -> 0.3
        while (s.back() == '0')
            s.pop_back();
        if (s.back() == '.') s.pop_back();
    }
    return s;
}

}  // namespace

std::string NumberOption::format(double value) const {
    return number(value, std::max(decimals, 2)) + (unit.empty() ? "" : " " + std::string(unit));
}

std::string NumberOption::rangeText() const {
    return "from " + number(min, std::max(decimals, 2)) + " to " + format(max);
}

const std::vector<NumberOption>& numberOptions() {
    return kNumbers;
}

const NumberOption& numberOption(std::string_view name) {
    for (const NumberOption& o : kNumbers)
        if (o.name == name) return o;
    throw std::out_of_range("no option " + std::string(name));
}

void validate(const PipelineOptions& options) {
    for (const NumberOption& o : kNumbers) {
        const double v = o.get(options);
        if (!std::isfinite(v) || v < o.min || v > o.max)
            throw Error(
                "", "options",
                std::string(o.name) + " is " + number(v, 6) + "; it must be " + o.rangeText());
        if (o.decimals == 0 && v != std::floor(v))
            throw Error("", "options",
                        std::string(o.name) + " needs a whole number, not " + number(v, 6));
    }
    if (options.stillness.minSdG > 0 && options.stillness.minSdG >= options.stillness.sdThresholdG)
        throw Error("", "options",
                    "min-sd (" + numberOption("min-sd").format(options.stillness.minSdG * 1000) +
                        ") must be below the threshold (" +
                        numberOption("threshold").format(options.stillness.sdThresholdG * 1000) +
                        "): no window could be still");
    if (!options.coefficientsFile.empty() && !options.poolTables.empty())
        throw Error(
            "", "options",
            "given coefficients and pooled still windows exclude each other: apply the one or "
            "fit on the other");
}

}  // namespace accelcal
