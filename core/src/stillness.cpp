// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/stillness.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace accelcal {

bool isStill(const Window& w, const StillnessOptions& o) {
    if (!w.complete) return false;
    for (int a = 0; a < 3; ++a) {
        if (!(w.sdG[a] < o.sdThresholdG)) return false;
        if (!(std::fabs(w.meanG[a]) < o.meanGuardG)) return false;
        if (w.sdG[a] < o.minSdG) return false;
    }
    return true;
}

namespace {
bool sameWindow(const Window& a, const Window& b) {
    return a.meanG == b.meanG && a.sdG == b.sdG;
}
bool flat(const Window& w) {
    return w.sdG[0] == 0 && w.sdG[1] == 0 && w.sdG[2] == 0;
}

// The end of the whole hours of samples GGIR reads: it reads samples in hours of
// 3600 * rate (counting samples, as the windows of a file without gaps are counted).
double ggirReadEndS(const FeatureSet& features) {
    const Timeline& tl = features.timeline;
    if (!(tl.nominalRateHz > 0)) return tl.firstS;
    const double hours = std::floor(static_cast<double>(tl.samples) / (tl.nominalRateHz * 3600));
    return tl.firstS + hours * 3600;
}

}  // namespace

StillSelection selectStill(const FeatureSet& features, const StillnessOptions& options) {
    StillSelection s;
    s.windowS = features.windowS;
    const auto& ws = features.windows;
    const double readEndS =
        options.ggirWindows ? ggirReadEndS(features) : std::numeric_limits<double>::infinity();
    bool firstCounted = false;
    for (std::size_t i = 0; i < ws.size(); ++i) {
        if (!ws[i].complete) continue;
        // Half a millisecond of slack for the clock's rounding at the hour's end.
        if (ws[i].startS + features.windowS > readEndS + 5e-4) {
            ++s.unreadWindows;
            continue;
        }
        if (!options.exclusions.empty() &&
            touchesExclusion(options.exclusions, ws[i].startS, ws[i].startS + features.windowS)) {
            ++s.excludedWindows;
            continue;
        }
        // A fill is not data: neither still nor counted among the complete windows.
        if (options.dropRepeated && (flat(ws[i]) || (i > 0 && sameWindow(ws[i], ws[i - 1])))) {
            ++s.repeatedDropped;
            continue;
        }
        ++s.completeWindows;
        const bool droppedFirst = options.ggirWindows && !firstCounted;
        firstCounted = true;
        if (!droppedFirst && isStill(ws[i], options))
            s.windows.push_back(static_cast<std::uint32_t>(i));
    }
    return s;
}

namespace {
// The 0.5th and 99.5th percentiles of the complete windows' mean temperatures.
std::array<double, 2> temperatureSpan(const FeatureSet& features) {
    std::vector<double> t;
    t.reserve(features.windows.size());
    for (const Window& w : features.windows)
        if (w.complete && std::isfinite(w.meanTemperatureC)) t.push_back(w.meanTemperatureC);
    if (t.empty()) return {std::nan(""), std::nan("")};
    const auto at = [&](double q) {
        const std::size_t k = static_cast<std::size_t>(q * static_cast<double>(t.size() - 1));
        std::nth_element(t.begin(), t.begin() + static_cast<std::ptrdiff_t>(k), t.end());
        return t[k];
    };
    const double low = at(0.005);
    return {low, at(0.995)};
}
}  // namespace

StillPoints gatherStillPoints(const FeatureSet& features, const StillSelection& selection) {
    StillPoints p;
    p.completeHours = selection.completeHours();
    if (features.hasTemperature) p.temperatureSpanC = temperatureSpan(features);
    p.meanG.reserve(selection.windows.size());
    for (std::uint32_t i : selection.windows)
        p.meanG.push_back(features.windows[i].meanG);
    if (features.hasTemperature) {
        p.temperatureC.reserve(selection.windows.size());
        for (std::uint32_t i : selection.windows)
            p.temperatureC.push_back(features.windows[i].meanTemperatureC);
    }
    return p;
}

}  // namespace accelcal
