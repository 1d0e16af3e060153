// SPDX-License-Identifier: GPL-3.0-or-later
// Device formats store samples in blocks (.cwa blocks, .bin pages), each with the time
// of its first sample. The true rate differs from the nominal one, so the times of a
// block's samples come from the blocks: they are spread evenly up to the next block's
// start when that block follows on, and at the nominal rate otherwise (a gap, a skipped
// block, the last block). This needs one block of look-ahead, which the sequencer holds.
//
// A block whose time is out of line with the one before (more than a minute off where
// its position says it should start: a glitch with a valid checksum, a time 20 years
// ahead) is held with any that follow it in line, up to 32 blocks. When the next block
// is back in line with the blocks before, the held run was the glitch and is dropped
// (a gap); otherwise the recording really jumped and the run goes out. A single bad
// time never cuts the recording.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "accelcal/recording.h"

namespace accelcal::readers {

struct DeviceBlock {
    double startS = 0;           // time of the first sample, on the device's clock
    std::int64_t sequence = -1;  // the device's block counter; -1 when it has none
    std::vector<float> x, y, z;  // acceleration in g
    float temperatureC = 0;      // one value for the block
};

class BlockSequencer {
public:
    /// tolerance: how far (as a fraction) a block's span may differ from count / rate
    /// for the next block to count as following on.
    BlockSequencer(double nominalRateHz, bool withTemperature, double tolerance = 0.1);

    /// Takes the next block; emits the previous one's samples into out. block is left
    /// holding some earlier block's buffers (or none), for the caller to decode into.
    void push(DeviceBlock&& block, SampleChunk& out);
    /// Emits the last block held.
    void finish(SampleChunk& out);

    std::size_t overlappingBlocksSkipped() const { return overlapping_; }
    std::size_t outOfLineBlocksDropped() const { return outOfLine_; }
    bool holding() const { return held_; }

    /// How far (s) a block may start from where the one before says it should, and the
    /// longest run of such blocks that can still be a glitch.
    static constexpr double kOutOfLineS = 60;
    static constexpr std::size_t kLongestGlitch = 32;

private:
    void emit(double nextStartS, bool follows, SampleChunk& out);
    void accept(DeviceBlock&& block, SampleChunk& out);
    void acceptHeldRun(SampleChunk& out);
    bool outOfLine(const DeviceBlock& from, const DeviceBlock& next) const;

    double nominalPeriodS_;
    bool withTemperature_;
    double tolerance_;
    DeviceBlock current_;
    bool held_ = false;
    double lastEmittedS_ = -1e300;
    std::size_t overlapping_ = 0, outOfLine_ = 0, emittedBlocks_ = 0;
    std::vector<DeviceBlock> suspects_;  // a run of blocks out of line with current_
};

}  // namespace accelcal::readers
