// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/gates.h"

#include <algorithm>
#include <cstdio>

namespace accelcal {
namespace {
const char* const kAxis[3] = {"x", "y", "z"};

std::string format(const char* fmt, double a, double b = 0) {
    char buf[256];
    std::snprintf(buf, sizeof buf, fmt, a, b);
    return buf;
}
}  // namespace

std::array<AxisCoverage, 3> sphereCoverage(const std::vector<Vec3>& means, double criterionG) {
    std::array<AxisCoverage, 3> axes{};
    if (means.empty()) return axes;
    for (int a = 0; a < 3; ++a) {
        axes[a].minG = axes[a].maxG = means.front()[a];
        for (const Vec3& m : means) {
            axes[a].minG = std::min(axes[a].minG, m[a]);
            axes[a].maxG = std::max(axes[a].maxG, m[a]);
        }
        axes[a].below = axes[a].minG < -criterionG;
        axes[a].above = axes[a].maxG > criterionG;
    }
    return axes;
}

std::vector<std::string> describeMissingCoverage(const std::array<AxisCoverage, 3>& axes,
                                                 double criterionG) {
    std::vector<std::string> missing;
    for (int a = 0; a < 3; ++a) {
        if (!axes[a].below)
            missing.push_back(std::string("no still data with ") + kAxis[a] +
                              format(" below -%.2g g", criterionG));
        if (!axes[a].above)
            missing.push_back(std::string("no still data with ") + kAxis[a] +
                              format(" above +%.2g g", criterionG));
    }
    return missing;
}

GateReport checkGates(const StillPoints& points, const GateOptions& options) {
    GateReport r;
    r.sphereCriterionG = options.sphereCriterionG;
    r.stillWindows = points.size();
    r.axes = sphereCoverage(points.meanG, options.sphereCriterionG);

    r.enoughData = points.completeHours >= options.minCompleteHours - 1e-9;
    if (!r.enoughData)
        r.problems.push_back(
            makeFinding(finding::kTooShort, FindingKind::Refusal,
                        "The recording is too short: it holds %.1f min of complete windows "
                        "(a device's fill not counted), and at least %.1f min are needed.",
                        points.completeHours * 60, options.minCompleteHours * 60));

    r.enoughStill = points.size() >= options.minStillWindows;
    if (!r.enoughStill) {
        r.problems.push_back(makeFinding(finding::kTooFewStillWindows, FindingKind::Refusal,
                                         "Too few still windows: %zu found, at least %zu needed.",
                                         points.size(), options.minStillWindows));
    } else if (points.size() < options.warnStillWindows) {
        r.warnings.push_back(
            makeFinding(finding::kFewStillWindows, FindingKind::Warning,
                        "Only %zu still windows (fewer than %zu): the coefficients may be "
                        "imprecise.",
                        points.size(), options.warnStillWindows));
    }

    r.populated =
        points.size() > 0 && std::all_of(r.axes.begin(), r.axes.end(),
                                         [](const AxisCoverage& a) { return a.covered(); });
    if (!r.populated && points.size() > 0) {
        std::string s = "The still windows do not cover the sphere: ";
        const auto missing = describeMissingCoverage(r.axes, options.sphereCriterionG);
        for (std::size_t i = 0; i < missing.size(); ++i)
            s += (i ? "; " : "") + missing[i];
        r.problems.push_back(
            Finding{std::string(finding::kSphereNotCovered), FindingKind::Refusal, s + "."});
    }
    return r;
}

}  // namespace accelcal
