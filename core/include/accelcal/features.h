// SPDX-License-Identifier: GPL-3.0-or-later
// Window features: one streaming pass over the samples gives, per window (10 s by
// default), the mean, sample SD and extremes of each axis, the mean vector magnitude and
// the mean temperature. Everything after this works on windows: a week at 100 Hz is 60M samples
// per axis but only 60,480 ten-second windows. Memory is O(windows).
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <vector>

#include "accelcal/progress.h"
#include "accelcal/recording.h"

namespace accelcal {

using Vec3 = std::array<double, 3>;

struct FeatureOptions {
    double windowS = 10;
    /// A step between samples longer than this many sample periods is a gap.
    double gapPeriods = 2.0;
    /// A window needs at least this fraction of the samples its length implies at the
    /// rate the recording's own times show (a device's clock runs a few % off nominal).
    double minFillFraction = 0.98;
    /// Temperatures outside this range (°C) are no reading (a -999 sentinel, a glitch):
    /// left out of the windows' mean temperature, and counted in the notes. The
    /// devices' sensors work from -40 to +85 °C at most.
    double lowestTemperatureC = -40, highestTemperatureC = 85;
};

struct Window {
    double startS = 0;                    // start of the window on the file's clock
    Vec3 meanG{};                         // mean of x, y, z
    Vec3 sdG{};                           // sample SD (n - 1) of x, y, z
    std::array<float, 3> minG{}, maxG{};  // extremes of x, y, z (plots of a whole recording)
    double meanMagnitudeG = 0;            // mean of sqrt(x² + y² + z²) (GGIR's "Euclidean Norm")
    double meanTemperatureC =
        std::numeric_limits<double>::quiet_NaN();  // of its plausible readings
    std::uint32_t samples = 0;
    /// Holds the samples its length implies (at the measured rate) and no gap touches
    /// it; only complete windows can be still.
    bool complete = false;
};

struct Gap {
    double startS = 0;     // time of the last sample before the gap
    double durationS = 0;  // time from that sample to the next one
};

/// What the pass saw of the timeline.
struct Timeline {
    std::uint64_t samples = 0;
    double firstS = std::numeric_limits<double>::quiet_NaN();
    double lastS = std::numeric_limits<double>::quiet_NaN();
    double nominalRateHz = 0;  // the reader's (gaps are steps longer than 2 of its periods)
    double measuredRateHz =
        0;  // samples per second outside gaps: what the windows were judged against
    std::vector<Gap> gaps;
    double gapTotalS = 0;
    std::uint64_t implausibleTemperatures = 0;  // samples whose temperature was left out
    /// What the pass noticed (a clock off nominal, temperatures left out), for the result.
    std::vector<std::string> notes;

    double durationS() const { return samples ? lastS - firstS : 0; }
};

struct FeatureSet {
    double windowS = 10;
    bool hasTemperature = false;
    std::vector<Window> windows;  // windows that hold samples, in time order
    Timeline timeline;

    std::size_t completeWindows() const;
};

/// Streaming accumulator: add chunks in time order, then finish().
class FeatureExtractor {
public:
    FeatureExtractor(const FeatureOptions& options, double nominalRateHz, bool hasTemperature);
    void add(const SampleChunk& chunk);
    /// Room for the windows of about this many samples (a reader's estimate), so that
    /// the window list never grows by copying: a month at 100 Hz is 259,200 windows.
    void reserveFor(std::uint64_t samples);
    FeatureSet finish();

private:
    void closeWindow();
    void judgeCompleteness();
    void startWindow(double timeS);
    double windowEndS() const;

    FeatureOptions options_;
    FeatureSet set_;
    double periodS_;
    double gapS_;
    double gridStartS_ = 0;  // the first sample's time: windows are [grid + kW, grid + (k+1)W)
    std::int64_t windowIndex_ = -1;
    double previousS_ = 0;
    bool windowTouchedByGap_ = false;
    double measuredSpanS_ = 0;  // time covered outside gaps
    std::uint64_t measuredSteps_ = 0;
    // Sums for the open window, shifted by its first sample for accuracy.
    double shift_[3] = {0, 0, 0};
    double sum_[3] = {0, 0, 0}, sumSq_[3] = {0, 0, 0};
    double sumMagnitude_ = 0, sumTemperature_ = 0;
    std::uint32_t temperatureCount_ = 0;  // plausible temperature readings in the window
    float min_[3] = {0, 0, 0}, max_[3] = {0, 0, 0};
    std::uint32_t count_ = 0;
};

/// What the reader and the feature pass noticed, in that order: the result's notes.
std::vector<std::string> recordingNotes(const RecordingInfo& info, const Timeline& timeline);

/// Reads all of reader through a FeatureExtractor, reporting progress.
FeatureSet extractFeatures(SampleReader& reader, const FeatureOptions& options,
                           const Progress& progress = {});

}  // namespace accelcal
