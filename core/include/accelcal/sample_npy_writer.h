// SPDX-License-Identifier: GPL-3.0-or-later
// Recordings written as a NumPy .npy file (format version 1.0): one structured array, a
// record per sample, that numpy.load reads without parsing text:
//   time         float64  seconds since 1970-01-01 on the recording's clock, as accelcal
//                         holds it (UTC when the input's times carried their offset; else
//                         the device's own clock; elapsed seconds for an elapsed-time CSV)
//   x, y, z      float32  acceleration in g (float32 holds what the CSV's 7 decimals do)
//   temperature  float32  °C, NaN where the input had none (only when it has a column)
// Records are packed (20 or 24 bytes) in the machine's byte order, which the header
// names. The shape is written last: nothing appears at the path until commit().
#pragma once

#include <cstdint>
#include <string>

#include "accelcal/coefficients.h"
#include "accelcal/output_file.h"
#include "accelcal/recording.h"

namespace accelcal {

class SampleNpyWriter {
public:
    SampleNpyWriter(const std::string& path, const RecordingInfo& info);
    /// Appends the chunk with coefficients applied (identity writes the values as read).
    void write(const SampleChunk& chunk, const Coefficients& coefficients = {});
    void commit();

    std::uint64_t samples() const { return samples_; }
    std::uint64_t bytes() const { return bytes_; }

private:
    std::string header() const;  // of the samples written so far, always the same length
    OutputFile out_;
    bool temperature_;
    std::string records_;
    std::uint64_t samples_ = 0, bytes_ = 0;
};

}  // namespace accelcal
