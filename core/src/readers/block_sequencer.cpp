// SPDX-License-Identifier: GPL-3.0-or-later
#include "block_sequencer.h"

#include <cmath>

namespace accelcal::readers {

BlockSequencer::BlockSequencer(double nominalRateHz, bool withTemperature, double tolerance)
    : nominalPeriodS_(1.0 / nominalRateHz),
      withTemperature_(withTemperature),
      tolerance_(tolerance) {}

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
    // Whole columns at once: a week at 100 Hz is 60 M samples through here.
    const std::size_t at = out.timeS.size();
    out.timeS.resize(at + n);
    double* time = out.timeS.data() + at;
    const double startS = current_.startS;
    for (std::size_t i = 0; i < n; ++i)
        time[i] = startS + static_cast<double>(i) * period;
    out.x.insert(out.x.end(), current_.x.begin(), current_.x.end());
    out.y.insert(out.y.end(), current_.y.begin(), current_.y.end());
    out.z.insert(out.z.end(), current_.z.begin(), current_.z.end());
    if (withTemperature_) out.temperatureC.insert(out.temperatureC.end(), n, current_.temperatureC);
    lastEmittedS_ = out.timeS.back();
    ++emittedBlocks_;
}

// Where next should start, going by from's start, its samples and the block counter.
bool BlockSequencer::outOfLine(const DeviceBlock& from, const DeviceBlock& next) const {
    const double blocks = from.sequence >= 0 && next.sequence > from.sequence
                              ? static_cast<double>(next.sequence - from.sequence)
                              : 1.0;
    const double expected =
        from.startS + blocks * static_cast<double>(from.x.size()) * nominalPeriodS_;
    return !(std::fabs(next.startS - expected) <= kOutOfLineS);
}

// The block that follows current_: current_ goes out with it as its look-ahead.
void BlockSequencer::accept(DeviceBlock&& block, SampleChunk& out) {
    if (held_) {
        const bool follows =
            block.sequence < 0 || current_.sequence < 0 || block.sequence == current_.sequence + 1;
        emit(block.startS, follows, out);
    }
    // A block that starts before the last sample given out would send time backwards:
    // the device's clock was reset or the block is damaged. It is skipped.
    if (block.startS <= lastEmittedS_) {
        ++overlapping_;
        held_ = false;
        return;
    }
    std::swap(current_, block);  // block takes the old buffers back, for the next one
    held_ = true;
}

// The held run is no glitch: the recording jumped there.
void BlockSequencer::acceptHeldRun(SampleChunk& out) {
    std::vector<DeviceBlock> run = std::move(suspects_);
    suspects_.clear();
    for (DeviceBlock& b : run)
        accept(std::move(b), out);
}

void BlockSequencer::push(DeviceBlock&& block, SampleChunk& out) {
    if (!suspects_.empty()) {
        if (!outOfLine(current_, block)) {  // back in line: the run was the glitch
            outOfLine_ += suspects_.size();
            suspects_.clear();
        } else if (suspects_.size() < kLongestGlitch && !outOfLine(suspects_.back(), block)) {
            suspects_.push_back(std::move(block));  // the run goes on
            return;
        } else {
            // Too long for a glitch, or the time jumps again: the recording jumped. But
            // when the only block before the run was the file's first, that one is the
            // odd one out.
            if (emittedBlocks_ == 0) {
                ++outOfLine_;
                held_ = false;
            }
            acceptHeldRun(out);
        }
    }
    if (held_ && outOfLine(current_, block)) {
        suspects_.push_back(std::move(block));
        return;
    }
    accept(std::move(block), out);
}

void BlockSequencer::finish(SampleChunk& out) {
    // A short run out of line at the very end: nothing can confirm it; dropped.
    outOfLine_ += suspects_.size();
    suspects_.clear();
    if (held_) emit(0, false, out);
    held_ = false;
}

}  // namespace accelcal::readers
