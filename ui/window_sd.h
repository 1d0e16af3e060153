// The number each window is judged by: the largest SD of its three axes, in mg.
#pragma once

#include <algorithm>

#include "accelcal/features.h"

namespace accelcal::ui {

inline double largestSdMg(const Window& w) { return 1000.0 * std::max({w.sdG[0], w.sdG[1], w.sdG[2]}); }

/// Limits of the SD plots' log axes, in mg.
constexpr double kSdAxisMinMg = 0.5, kSdAxisMaxMg = 2000;

}  // namespace accelcal::ui
