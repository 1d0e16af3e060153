// SPDX-License-Identifier: GPL-3.0-or-later
// The number each window is judged by: the largest SD of its three axes, in mg.
#pragma once

#include <algorithm>
#include <cmath>
#include <vector>

#include "accelcal/features.h"

namespace accelcal::ui {

inline double largestSdMg(const Window& w) {
    return 1000.0 * std::max({w.sdG[0], w.sdG[1], w.sdG[2]});
}

/// Limits of the SD plots' log axes, in mg.
constexpr double kSdAxisMinMg = 0.5, kSdAxisMaxMg = 2000;

/// Bins of the SD histogram: equal widths in log SD across the axis.
constexpr int kSdHistogramBins = 72;
inline double sdBinEdgeMg(int bin) {
    return kSdAxisMinMg *
           std::pow(kSdAxisMaxMg / kSdAxisMinMg, static_cast<double>(bin) / kSdHistogramBins);
}
/// Complete windows per bin (SDs beyond the axis counted in the end bins).
inline std::vector<int> sdHistogram(const FeatureSet& features) {
    std::vector<int> counts(kSdHistogramBins, 0);
    const double logMin = std::log(kSdAxisMinMg), logSpan = std::log(kSdAxisMaxMg) - logMin;
    for (const Window& w : features.windows) {
        if (!w.complete) continue;
        const double mg = std::clamp(largestSdMg(w), kSdAxisMinMg, kSdAxisMaxMg * 0.999);
        const int bin = static_cast<int>((std::log(mg) - logMin) / logSpan * kSdHistogramBins);
        ++counts[static_cast<std::size_t>(std::clamp(bin, 0, kSdHistogramBins - 1))];
    }
    return counts;
}

}  // namespace accelcal::ui
