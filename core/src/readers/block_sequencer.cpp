// SPDX-License-Identifier: GPL-3.0-or-later
#include "block_sequencer.h"

#include <cmath>

namespace accelcal::readers {

BlockSequencer::BlockSequencer(double nominalRateHz, bool withTemperature, double tolerance)
    : nominalPeriodS_(1.0 / nominalRateHz), withTemperature_(withTemperature), tolerance_(tolerance) {}

void BlockSequencer::emit(double nextStartS, bool follows, SampleChunk& out) {
    const std::size_t n = current_.x.size();
    if (n == 0) return;
    double period = nominalPeriodS_;
    if (follows) {
        const double span = nextStartS - current_.startS;
        const double expected = static_cast<double>(n) * nominalPeriodS_;
        if (span > expected * (1 - tolerance_) && span < expected * (1 + tolerance_))
            period = span / static_cast<double>(n);
    }
    for (std::size_t i = 0; i < n; ++i) {
        out.timeS.push_back(current_.startS + static_cast<double>(i) * period);
        out.x.push_back(current_.x[i]);
        out.y.push_back(current_.y[i]);
        out.z.push_back(current_.z[i]);
        if (withTemperature_) out.temperatureC.push_back(current_.temperatureC);
    }
    lastEmittedS_ = out.timeS.back();
}

void BlockSequencer::push(DeviceBlock&& block, SampleChunk& out) {
    if (held_) {
        const bool follows = block.sequence < 0 || current_.sequence < 0 ||
                             block.sequence == current_.sequence + 1;
        emit(block.startS, follows, out);
    }
    // A block that starts before the last sample given out would send time backwards:
    // the device's clock was reset or the block is damaged. It is skipped.
    if (block.startS <= lastEmittedS_) {
        ++overlapping_;
        held_ = false;
        return;
    }
    current_ = std::move(block);
    held_ = true;
}

void BlockSequencer::finish(SampleChunk& out) {
    if (held_) emit(0, false, out);
    held_ = false;
}

}  // namespace accelcal::readers
