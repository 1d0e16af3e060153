// SPDX-License-Identifier: GPL-3.0-or-later
// A recording as whole columns, as numpy wants it: read from a file into vectors (which
// numpy then owns without a copy), and replayed from arrays as a SampleReader, so that
// a recording from Python is calibrated exactly as the file it came from.
#pragma once

#include <cstddef>
#include <vector>

#include "accelcal/progress.h"
#include "accelcal/readers.h"
#include "accelcal/recording.h"

namespace accelcal::python {

struct SampleColumns {
    RecordingInfo info;  // after the whole file was read (its notes are complete)
    std::vector<double> timeS;
    std::vector<float> x, y, z;
    std::vector<float> temperatureC;  // empty without temperature
};

/// Every sample of path. Throws Error or Cancelled.
SampleColumns readColumns(const std::string& path, const ReadOptions& options,
                          const Progress& progress);

/// Replays arrays the caller keeps alive (temperatureC null without temperature).
class ArraySampleReader : public SampleReader {
public:
    ArraySampleReader(RecordingInfo info, const double* timeS, const float* x, const float* y,
                      const float* z, const float* temperatureC, std::size_t n);
    const RecordingInfo& info() const override { return info_; }
    bool read(SampleChunk& chunk) override;
    double fractionRead() const override { return n_ ? double(next_) / double(n_) : 1; }
    std::uint64_t estimatedSamples() const override { return n_; }

private:
    RecordingInfo info_;
    const double* timeS_;
    const float *x_, *y_, *z_, *temperatureC_;
    std::size_t n_, next_ = 0;
};

/// The description of a recording made in Python (no file): its rate from the median
/// step of its times, which must increase.
RecordingInfo infoForArrays(const std::string& name, const double* timeS, std::size_t n,
                            bool hasTemperature, const std::string& timeZone);

}  // namespace accelcal::python
