// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/stillness.h"

#include <cmath>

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
bool flat(const Window& w) { return w.sdG[0] == 0 && w.sdG[1] == 0 && w.sdG[2] == 0; }
}  // namespace

StillSelection selectStill(const FeatureSet& features, const StillnessOptions& options) {
    StillSelection s;
    s.windowS = features.windowS;
    const auto& ws = features.windows;
    for (std::size_t i = 0; i < ws.size(); ++i) {
        if (!ws[i].complete) continue;
        ++s.completeWindows;
        if (!isStill(ws[i], options)) continue;
        if (options.dropRepeated && (flat(ws[i]) || (i > 0 && sameWindow(ws[i], ws[i - 1])))) {
            ++s.repeatedDropped;
            continue;
        }
        s.windows.push_back(static_cast<std::uint32_t>(i));
    }
    return s;
}

StillPoints gatherStillPoints(const FeatureSet& features, const StillSelection& selection) {
    StillPoints p;
    p.completeHours = selection.completeHours();
    p.meanG.reserve(selection.windows.size());
    for (std::uint32_t i : selection.windows) p.meanG.push_back(features.windows[i].meanG);
    if (features.hasTemperature) {
        p.temperatureC.reserve(selection.windows.size());
        for (std::uint32_t i : selection.windows)
            p.temperatureC.push_back(features.windows[i].meanTemperatureC);
    }
    return p;
}

}  // namespace accelcal
