// SPDX-License-Identifier: GPL-3.0-or-later
// Gates before a fit: without enough still windows, or with the sphere not populated
// on every side, the fit is not trustworthy and is not applied (docs/method.md 3).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "accelcal/findings.h"
#include "accelcal/stillness.h"

namespace accelcal {

struct GateOptions {
    std::size_t minStillWindows = 10;   // GGIR: at least 10
    std::size_t warnStillWindows = 50;  // actipy's minimum; below it, a warning
    double sphereCriterionG = 0.3;      // every axis needs still means below -c and above +c
    /// Hours of complete windows needed: GGIR wants more than 147 ten-second windows.
    double minCompleteHours = 148 * 10 / 3600.0;
};

struct AxisCoverage {
    double minG = 0, maxG = 0;  // extremes of the still means on this axis
    bool below = false;         // some mean below -criterion
    bool above = false;         // some mean above +criterion
    bool covered() const { return below && above; }
};

struct GateReport {
    std::array<AxisCoverage, 3> axes{};
    double sphereCriterionG = 0.3;
    std::size_t stillWindows = 0;
    bool enoughData = false;
    bool enoughStill = false;
    bool populated = false;
    std::vector<Finding> problems;  // refusals, one per failed gate
    std::vector<Finding> warnings;  // findings that do not refuse

    bool passed() const { return enoughData && enoughStill && populated; }
};

/// Per-axis min/max of the means and the ±criterion test alone (for live counters).
std::array<AxisCoverage, 3> sphereCoverage(const std::vector<Vec3>& meansG, double criterionG);

/// "no still data with x below -0.3 g" for each side that is missing.
std::vector<std::string> describeMissingCoverage(const std::array<AxisCoverage, 3>& axes,
                                                 double criterionG);

GateReport checkGates(const StillPoints& points, const GateOptions& options);

}  // namespace accelcal
