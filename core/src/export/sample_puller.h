// SPDX-License-Identifier: GPL-3.0-or-later
// For the writers of device formats (cwa_writer.cpp; the tests' .bin and .gt3x writers):
// a source's samples one at a time, and little-endian fields put into a block.
#pragma once

#include <cstddef>
#include <cstdint>

#include "accelcal/progress.h"
#include "accelcal/recording.h"

namespace accelcal {

inline void putLe16(unsigned char* p, unsigned v) {
    p[0] = static_cast<unsigned char>(v & 0xFF);
    p[1] = static_cast<unsigned char>((v >> 8) & 0xFF);
}

inline void putLe32(unsigned char* p, std::uint32_t v) {
    for (int i = 0; i < 4; ++i)
        p[i] = static_cast<unsigned char>((v >> (8 * i)) & 0xFF);
}

/// Pulls a source's samples one at a time (a temperature of 25 °C where it has none),
/// reporting progress and checking for cancel at each chunk.
class SamplePuller {
public:
    explicit SamplePuller(SampleReader& source, const Progress& progress = {})
        : source_(source), progress_(progress) {}
    bool next(double& t, float v[3], float& temperature) {
        if (i_ == chunk_.size()) {
            progress_.checkCancel();
            progress_.update(source_.fractionRead(), "writing");
            if (!source_.read(chunk_)) return false;
            i_ = 0;
        }
        t = chunk_.timeS[i_];
        v[0] = chunk_.x[i_];
        v[1] = chunk_.y[i_];
        v[2] = chunk_.z[i_];
        temperature = chunk_.temperatureC.empty() ? 25.0f : chunk_.temperatureC[i_];
        ++i_;
        return true;
    }

private:
    SampleReader& source_;
    Progress progress_;
    SampleChunk chunk_;
    std::size_t i_ = 0;
};

}  // namespace accelcal
