// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/sample_csv_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "../run_in_pieces.h"
#include "../text/number_format.h"
#include "accelcal/datetime.h"
#include "accelcal/error.h"
#include "accelcal/readers.h"
#include "correction_terms.h"

namespace accelcal {

// Writes times as the input did. Calendar text is rebuilt only when the whole second
// changes (once per second of data, not per sample).
struct SampleCsvWriter::TimeFormatter {
    enum class Form { Seconds, Milliseconds, Iso } form = Form::Seconds;
    int decimals = 0;
    char separator = ' ';
    double offsetS = 0;  // added to the stored time to write the file's text time
    bool zoned = false;  // the text times carry their UTC offset
    bool zeroAsZ = true;
    std::string suffix;  // "Z", "+01:00" or nothing
    double cachedSecond = std::nan("");
    static constexpr double kPow10[] = {1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};
    std::string cachedText;

    explicit TimeFormatter(const RecordingInfo& info) {
        decimals = std::clamp(info.timeDecimals, 0, 9);
        separator = info.isoSeparator;
        switch (info.timeFormat) {
            case TimeFormat::UnixSeconds:
            case TimeFormat::ElapsedSeconds:
                form = Form::Seconds;
                break;
            case TimeFormat::UnixMilliseconds:
                form = Form::Milliseconds;
                break;
            case TimeFormat::IsoDateTime:
                form = Form::Iso;
                break;
            case TimeFormat::Generated:
                // The file had no times: calendar times when it gave a start, else seconds.
                form = std::isfinite(info.firstSampleS) && info.firstSampleS > 1e8 ? Form::Iso
                                                                                   : Form::Seconds;
                decimals = std::max(decimals, 3);
                break;
        }
        if (form == Form::Iso && info.timeFormat == TimeFormat::IsoDateTime &&
            info.firstUtcOffsetS) {
            zoned = true;
            zeroAsZ = info.zeroOffsetAsZ;
            setOffset(*info.firstUtcOffsetS);
        }
    }

    // A chunk's clock run: its sample's offset (zoned), or the shift after a clock change.
    void setOffset(int writeOffsetS) {
        if (writeOffsetS == offsetS && (!zoned || !suffix.empty())) return;
        offsetS = writeOffsetS;
        cachedSecond = std::nan("");
        if (zoned) suffix = formatUtcOffset(writeOffsetS, zeroAsZ);
    }

    // The most bytes write() writes: a date-time, 9 decimals and a UTC offset, or a number.
    static constexpr std::size_t kMaxBytes = 64;

    // ".ddd": the fraction's `decimals` digits, zero-padded. Written by hand: snprintf
    // took about a fifth of the CPU of exporting a .cwa week to CSV (perf).
    char* writeFraction(char* p, long long fraction) const {
        if (fraction < 0 || fraction >= kPow10[decimals])  // (times past 2^53 ticks)
            return p + std::snprintf(p, 24, ".%0*lld", decimals, fraction);
        *p = '.';
        for (int d = decimals; d >= 1; --d) {
            p[d] = static_cast<char>('0' + fraction % 10);
            fraction /= 10;
        }
        return p + decimals + 1;
    }

    // Writes the time t at p, returns the end.
    char* write(char* p, double t) {
        if (form == Form::Seconds) return text::writeFixed(p, t, decimals);
        if (form == Form::Milliseconds) return text::writeFixed(p, t * 1000, decimals);
        if (!std::isfinite(t)) return text::writeFixed(p, t, 0);  // "NaN"
        const double local = t + offsetS;
        // Round once at the precision written, carrying into the second.
        const double ticks = std::floor(local * kPow10[decimals] + 0.5);
        const double second = std::floor(ticks / kPow10[decimals]);
        const auto fraction = static_cast<long long>(ticks - second * kPow10[decimals]);
        if (second != cachedSecond) {
            cachedSecond = second;
            cachedText = formatIsoDateTime(second, 0);
            cachedText[10] = separator;
        }
        for (const char c : cachedText)
            *p++ = c;
        if (decimals > 0) p = writeFraction(p, fraction);
        for (const char c : suffix)
            *p++ = c;
        return p;
    }
};

SampleCsvWriter::SampleCsvWriter(const std::string& path, const RecordingInfo& info,
                                 int valueDecimals, int threads)
    : out_(path, OutputFile::wantsGzip(path), std::min(readThreads(threads), 8)),
      time_(std::make_unique<TimeFormatter>(info)),
      valueDecimals_(std::clamp(valueDecimals, 0, 9)),
      temperature_(info.hasTemperature) {
    pieces_ = static_cast<std::size_t>(std::min(readThreads(threads), 8));
    header_ = temperature_ ? "time,x,y,z,temperature\n" : "time,x,y,z\n";
}

SampleCsvWriter::~SampleCsvWriter() = default;

void SampleCsvWriter::formatRows(const SampleChunk& chunk, std::size_t begin, std::size_t end,
                                 const CorrectionTerms& terms, TimeFormatter& time,
                                 std::string& out) const {
    const bool writeTemperature = temperature_ && !chunk.temperatureC.empty();
    out.reserve(out.size() + (end - begin) * 64);
    std::size_t run = 0;
    double g[3];
    // Rows are written into block[] and appended a block at a time: appending each field,
    // or each row, made small copies a third of an export's CPU (perf).
    constexpr std::size_t kRowBytes = TimeFormatter::kMaxBytes + 4 * (1 + text::kMaxFixedBytes) + 1;
    constexpr std::size_t kBlockRows = 128;
    char block[kBlockRows * kRowBytes];
    char* p = block;
    for (std::size_t i = begin; i < end; ++i) {
        for (; run < chunk.clockRuns.size() && chunk.clockRuns[run].first <= i; ++run)
            time.setOffset(chunk.clockRuns[run].writeOffsetS);
        p = time.write(p, chunk.timeS[i]);
        terms.correct(chunk, i, g);
        for (int a = 0; a < 3; ++a) {
            *p++ = ',';
            p = text::writeFixed(p, g[a], valueDecimals_);
        }
        if (temperature_) {
            *p++ = ',';
            if (writeTemperature) p = text::writeFixed(p, chunk.temperatureC[i], 2);
        }
        *p++ = '\n';
        if (p > block + (kBlockRows - 1) * kRowBytes || i + 1 == end) {
            out.append(block, static_cast<std::size_t>(p - block));
            p = block;
        }
    }
}

// A chunk is cut in pieces_ pieces formatted at once, each with its own copy of the
// time formatter, into texts handed to the file in order: the text is the one a single
// piece gives. The file writes them behind (output_file.h) while the next chunk is
// formatted.
void SampleCsvWriter::write(const SampleChunk& chunk, const Coefficients& c) {
    const CorrectionTerms terms(chunk, c);
    constexpr std::size_t kSmallestPiece = 16384;  // samples: a thread for less costs more
    const std::size_t pieces =
        std::max<std::size_t>(1, std::min(pieces_, chunk.size() / kSmallestPiece));
    pieceText_.resize(pieces);
    for (std::string& text : pieceText_)
        text = out_.takeBuffer();
    if (!header_.empty()) {  // the header goes first, once
        pieceText_[0] = std::move(header_);
        header_.clear();
    }
    if (pieces == 1) {
        formatRows(chunk, 0, chunk.size(), terms, *time_, pieceText_[0]);
    } else {
        std::vector<TimeFormatter> times(pieces, *time_);
        runInPieces(pieces, [&](std::size_t k) {
            formatRows(chunk, chunk.size() * k / pieces, chunk.size() * (k + 1) / pieces, terms,
                       times[k], pieceText_[k]);
        });
        *time_ = times.back();  // in force after the chunk, as one piece leaves it
    }
    samples_ += chunk.size();
    for (std::string& text : pieceText_) {
        textBytes_ += text.size();
        out_.handOver(std::move(text));
    }
}

void SampleCsvWriter::commit() {
    if (!header_.empty()) {  // the header of a recording without samples
        textBytes_ += header_.size();
        out_.handOver(std::move(header_));
    }
    out_.commit();
}

int correctedValueDecimals(const RecordingInfo& info) {
    return std::clamp(info.valueDecimals, 5, 7);
}

}  // namespace accelcal
