// SPDX-License-Identifier: GPL-3.0-or-later
// Device formats store samples in blocks (.cwa blocks, .bin pages), each with the time
// of its first sample. The true rate differs from the nominal one, so the times of a
// block's samples come from the blocks: they are spread evenly up to the next block's
// start when that block follows on, and at the nominal rate otherwise (a gap, a skipped
// block, the last block). This needs one block of look-ahead, which the sequencer holds.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "accelcal/recording.h"

namespace accelcal::readers {

struct DeviceBlock {
    double startS = 0;             // time of the first sample, on the device's clock
    std::int64_t sequence = -1;    // the device's block counter; -1 when it has none
    std::vector<float> x, y, z;    // acceleration in g
    float temperatureC = 0;        // one value for the block
};

class BlockSequencer {
public:
    /// tolerance: how far (as a fraction) a block's span may differ from count / rate
    /// for the next block to count as following on.
    BlockSequencer(double nominalRateHz, bool withTemperature, double tolerance = 0.1);

    /// Takes the next block; emits the previous one's samples into out.
    void push(DeviceBlock&& block, SampleChunk& out);
    /// Emits the last block held.
    void finish(SampleChunk& out);

    std::size_t overlappingBlocksSkipped() const { return overlapping_; }
    bool holding() const { return held_; }

private:
    void emit(double nextStartS, bool follows, SampleChunk& out);

    double nominalPeriodS_;
    bool withTemperature_;
    double tolerance_;
    DeviceBlock current_;
    bool held_ = false;
    double lastEmittedS_ = -1e300;
    std::size_t overlapping_ = 0;
};

}  // namespace accelcal::readers
