// SPDX-License-Identifier: GPL-3.0-or-later
// A recording held in memory for the desktop application: x, y, z as the devices' own
// 16-bit codes where the values are (sample_column.h), else float32; the temperature in
// hundredths of a degree, as its runs of one reading (temperature_column.h); the times
// compressed into runs of evenly spaced samples. A week of .cwa at 100 Hz (60M samples)
// takes about 0.37 GB, 0.85 GB as float32. It replays as a SampleReader, so features can
// be recomputed without reading the file again.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "accelcal/recording.h"
#include "accelcal/sample_column.h"
#include "accelcal/temperature_column.h"

namespace accelcal {

/// Sample times as runs of evenly spaced samples. A time that departs from its run's
/// line by more than the tolerance starts a new run, so a time read back is within the
/// tolerance of the time stored. With the file's own time precision as the tolerance
/// (timeToleranceFor), nothing is lost that the file had.
class TimeAxis {
public:
    explicit TimeAxis(double toleranceS = 1e-6) : toleranceS_(toleranceS) {}
    void append(const double* timesS, std::size_t n);
    std::size_t size() const { return static_cast<std::size_t>(count_); }
    double at(std::size_t i) const;
    /// Times of samples [from, from + n) into out, walking the runs (fast).
    void fill(std::size_t from, std::size_t n, double* out) const;
    /// The first index whose time is at least t (size() if none).
    std::size_t lowerBound(double t) const;
    std::size_t runs() const { return runs_.size(); }
    std::size_t bytes() const { return runs_.capacity() * sizeof(Run); }

private:
    struct Run {
        std::uint64_t first;  // index of the run's first sample
        double startS;        // its time
        double periodS;       // spacing of the run's samples (0 until a second sample)
    };
    double toleranceS_;
    std::vector<Run> runs_;
    std::uint64_t count_ = 0;
};

/// The precision of a recording's times: the unit of the last decimal its times are
/// written with, at least 1 µs and at most a quarter of a sample period.
double timeToleranceFor(const RecordingInfo& info);

class SampleStore {
public:
    explicit SampleStore(double timeToleranceS = 1e-6) : time_(timeToleranceS) {}
    void append(const SampleChunk& chunk);
    /// How the times are written back where that changes (SampleChunk::clockRuns), with
    /// first as an index into the store.
    const std::vector<SampleChunk::ClockRun>& clockRuns() const { return clockRuns_; }
    /// Room for about n samples (with temperature or not), so appending never copies;
    /// room left unused is never touched, so it takes no memory.
    void reserve(std::size_t n, bool withTemperature);
    /// The reader's coding of the counts (RecordingInfo::countCoding), before appending.
    void declare(const std::array<CountCoding, 3>& coding);

    std::size_t size() const { return x_.size(); }
    bool hasTemperature() const { return !temperature_.empty(); }
    const TimeAxis& time() const { return time_; }
    const SampleColumn& x() const { return x_; }
    const SampleColumn& y() const { return y_; }
    const SampleColumn& z() const { return z_; }
    float temperatureC(std::size_t i) const { return temperature_[i]; }
    const TemperatureColumn& temperature() const { return temperature_; }
    std::size_t bytes() const;  // of the samples held

    /// Replays the stored samples (for features with another window length).
    std::unique_ptr<SampleReader> reader(const RecordingInfo& info) const;

private:
    TimeAxis time_;
    SampleColumn x_, y_, z_;
    std::vector<SampleChunk::ClockRun> clockRuns_;  // first: the store's sample index
    TemperatureColumn temperature_;
};

}  // namespace accelcal
