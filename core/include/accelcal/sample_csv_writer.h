// SPDX-License-Identifier: GPL-3.0-or-later
// Recordings written as CSV: "time,x,y,z[,temperature]", the time in the input's own
// form (Unix seconds or milliseconds, ISO date-time with its zone, elapsed seconds),
// acceleration in g, temperature in °C. The corrected export (corrected_export.h)
// applies coefficients on the way, sample by sample.
#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "accelcal/coefficients.h"
#include "accelcal/output_file.h"
#include "accelcal/recording.h"

namespace accelcal {

struct CorrectionTerms;

class SampleCsvWriter {
public:
    /// Opens path (gzip when it ends in ".gz") through an OutputFile: nothing appears at
    /// path until commit(). valueDecimals: digits after the point of x, y, z (0..9).
    /// threads: a chunk is formatted in that many pieces at once (0: one per core); the
    /// text is the same for any count.
    SampleCsvWriter(const std::string& path, const RecordingInfo& info, int valueDecimals,
                    int threads = 0);
    ~SampleCsvWriter();
    /// Appends the chunk with coefficients applied (identity writes the values as read).
    void write(const SampleChunk& chunk, const Coefficients& coefficients = {});
    void commit();

    std::uint64_t samples() const { return samples_; }
    std::uint64_t textBytes() const { return textBytes_; }  // before any compression

private:
    struct TimeFormatter;
    /// Appends rows [begin, end) of chunk to out, time by time (which starts as the clock
    /// run in force at begin and ends as the one at end).
    void formatRows(const SampleChunk& chunk, std::size_t begin, std::size_t end,
                    const CorrectionTerms& terms, TimeFormatter& time, std::string& out) const;
    OutputFile out_;
    std::unique_ptr<TimeFormatter> time_;
    int valueDecimals_;
    bool temperature_;
    std::size_t pieces_;
    std::string header_;                  // written before the first row, then empty
    std::vector<std::string> pieceText_;  // a chunk's pieces being formatted
    std::uint64_t samples_ = 0, textBytes_ = 0;
};

/// Digits for corrected values: the input's own, and at least 5 (10 µg, finer than any
/// device's resolution), at most 7 (float32 precision).
int correctedValueDecimals(const RecordingInfo& info);

}  // namespace accelcal
