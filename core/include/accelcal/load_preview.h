// SPDX-License-Identifier: GPL-3.0-or-later
// A recording as far as it has been read: the minimum and maximum of x, y, z in about
// two thousand buckets, so that the desktop application draws the trace while a week
// is being read (a few seconds) instead of after. The loader adds each chunk; the
// window takes snapshots from its own thread.
#pragma once

#include <array>
#include <cstdint>
#include <limits>
#include <mutex>
#include <vector>

#include "accelcal/recording.h"

namespace accelcal {

class LoadPreview {
public:
    /// Buckets wanted over the whole recording: about a screen's width of columns.
    static constexpr std::size_t kBuckets = 2048;
    /// The fewest samples in a bucket (a recording smaller than kBuckets of them).
    static constexpr std::size_t kFewestSamples = 64;

    struct Snapshot {
        double firstS = std::numeric_limits<double>::quiet_NaN();  // the first sample's time
        /// Where the recording should end: from the samples its size holds, else from how
        /// far into the file the reader is.
        double expectedEndS = std::numeric_limits<double>::quiet_NaN();
        std::size_t bucketSamples = 0;
        std::vector<double> timeS;  // each bucket's first sample
        std::array<std::vector<float>, 3> lo, hi;
        bool empty() const { return timeS.empty(); }
    };

    /// Before the first chunk: the samples the reader expects (0: it cannot tell) at
    /// its nominal rate.
    void begin(std::uint64_t expectedSamples, double rateHz);
    /// A chunk as stored, with the fraction of the file read after it (loader thread).
    void add(const SampleChunk& chunk, double fractionRead);
    /// The last, incomplete bucket too.
    void finish();
    /// What has been read so far (any thread).
    Snapshot snapshot() const;
    /// No bucket complete yet (any thread; without copying a snapshot).
    bool empty() const;

private:
    void closeBucket();  // the pending bucket into done_ (holding the lock)

    mutable std::mutex mutex_;
    Snapshot done_;  // the complete buckets, under mutex_
    double rateHz_ = 0;
    std::uint64_t expectedSamples_ = 0;
    // The bucket being filled (loader thread only).
    std::size_t pendingSamples_ = 0;
    double pendingTimeS_ = 0, lastTimeS_ = 0;
    float pendingLo_[3] = {0, 0, 0}, pendingHi_[3] = {0, 0, 0};
};

}  // namespace accelcal
