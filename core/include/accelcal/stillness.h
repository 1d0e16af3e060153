// SPDX-License-Identifier: GPL-3.0-or-later
// Which windows count as still: the sensor then measures gravity only, so their means
// should lie on the 1 g sphere. The threshold is what the user tunes by eye.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "accelcal/exclusions.h"
#include "accelcal/features.h"

namespace accelcal {

struct StillnessOptions {
    double sdThresholdG = 0.013;  // every axis' SD strictly below this (van Hees: 13 mg)
    double meanGuardG = 2.0;      // every axis' |mean| strictly below this (no clipping)
    double minSdG = 0;            // every axis' SD at least this (0: off); drops imputed data
    /// Drop windows no still sensor gives: flat (SD exactly 0 on all axes) or with means
    /// and SDs equal to the previous window's: a stuck sensor, non-wear imputation, a
    /// device's fill (ActiGraph idle sleep repeats the last sample).
    bool dropRepeated = true;
    /// Stretches excluded by hand (exclusions.h): their windows are neither still nor data.
    std::vector<Exclusion> exclusions;
    /// GGIR's own choice of windows (g.calibrate), to reproduce it: only whole hours of
    /// samples from the first are read (a last part-hour never is), and the first
    /// complete window is never still (GGIR drops it after counting it).
    bool ggirWindows = false;
};

/// The still windows and the points the fit works on.
struct StillSelection {
    std::vector<std::uint32_t> windows;  // indices into FeatureSet::windows
    /// Complete windows considered, as GGIR counts them for its "enough data" rule and
    /// n.hours.considered: without the flat and repeated ones dropped (a device's fill,
    /// such as ActiGraph's idle sleep, is not data).
    std::size_t completeWindows = 0;
    std::size_t repeatedDropped = 0;  // complete windows dropped as flat or repeated
    std::size_t excludedWindows = 0;  // complete windows touching a stretch excluded by hand
    std::size_t unreadWindows = 0;    // complete windows after GGIR's last whole hour (ggirWindows)
    double windowS = 10;

    double stillHours() const { return windows.size() * windowS / 3600.0; }
    double completeHours() const { return completeWindows * windowS / 3600.0; }
};

/// Is this window still under these options (the thresholds only; selectStill also
/// drops repeated windows)?
bool isStill(const Window& window, const StillnessOptions& options);

StillSelection selectStill(const FeatureSet& features, const StillnessOptions& options);

/// The fit's input: still-window means and their temperatures.
struct StillPoints {
    std::vector<Vec3> meanG;
    std::vector<double> temperatureC;  // empty, or one per point
    /// Hours of complete windows the points were chosen from (for the "enough data" gate).
    double completeHours = 0;
    /// The temperatures the whole recording saw (0.5th and 99.5th percentile of its
    /// windows' means, so a few absurd values do not count): where the calibration
    /// will be applied. NaN without temperature.
    std::array<double, 2> temperatureSpanC{std::numeric_limits<double>::quiet_NaN(),
                                           std::numeric_limits<double>::quiet_NaN()};

    std::size_t size() const { return meanG.size(); }
    bool hasTemperature() const { return !temperatureC.empty(); }
};

StillPoints gatherStillPoints(const FeatureSet& features, const StillSelection& selection);

}  // namespace accelcal
