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

    // ".ddd": the fraction's `decimals` digits, zero-padded. Written by hand: snprintf
    // took about a fifth of the CPU of exporting a .cwa week to CSV (perf).
    void appendFraction(std::string& out, long long fraction) const {
        if (fraction < 0 || fraction >= kPow10[decimals]) {  // (times past 2^53 ticks)
            char digits[32];
            std::snprintf(digits, sizeof digits, ".%0*lld", decimals, fraction);
            out += digits;
            return;
        }
        char digits[10];
        digits[0] = '.';
        for (int d = decimals; d >= 1; --d) {
            digits[d] = static_cast<char>('0' + fraction % 10);
            fraction /= 10;
        }
        out.append(digits, static_cast<std::size_t>(decimals) + 1);
    }

    void append(std::string& out, double t) {
        if (form == Form::Seconds) return text::appendFixed(out, t, decimals);
        if (form == Form::Milliseconds) return text::appendFixed(out, t * 1000, decimals);
        if (!std::isfinite(t)) {
            out += "NaN";
            return;
        }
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
        out += cachedText;
        if (decimals > 0) appendFraction(out, fraction);
        out += suffix;
    }
};

SampleCsvWriter::SampleCsvWriter(const std::string& path, const RecordingInfo& info,
                                 int valueDecimals, int threads)
    : out_(path, OutputFile::wantsGzip(path)),
      time_(std::make_unique<TimeFormatter>(info)),
      valueDecimals_(std::clamp(valueDecimals, 0, 9)),
      temperature_(info.hasTemperature) {
    pieces_ = static_cast<std::size_t>(std::min(readThreads(threads), 8));
    text_ = temperature_ ? "time,x,y,z,temperature\n" : "time,x,y,z\n";
}

SampleCsvWriter::~SampleCsvWriter() = default;

void SampleCsvWriter::formatRows(const SampleChunk& chunk, std::size_t begin, std::size_t end,
                                 const CorrectionTerms& terms, TimeFormatter& time,
                                 std::string& out) const {
    const bool writeTemperature = temperature_ && !chunk.temperatureC.empty();
    out.reserve(out.size() + (end - begin) * 64);
    std::size_t run = 0;
    double g[3];
    for (std::size_t i = begin; i < end; ++i) {
        for (; run < chunk.clockRuns.size() && chunk.clockRuns[run].first <= i; ++run)
            time.setOffset(chunk.clockRuns[run].writeOffsetS);
        time.append(out, chunk.timeS[i]);
        terms.correct(chunk, i, g);
        for (int a = 0; a < 3; ++a) {
            out += ',';
            text::appendFixed(out, g[a], valueDecimals_);
        }
        if (temperature_) {
            out += ',';
            if (writeTemperature) text::appendFixed(out, chunk.temperatureC[i], 2);
        }
        out += '\n';
    }
}

// A chunk is cut in pieces_ pieces formatted at once, each with its own copy of the
// time formatter, and joined in order: the text is the one a single piece gives.
void SampleCsvWriter::write(const SampleChunk& chunk, const Coefficients& c) {
    const CorrectionTerms terms(chunk, c);
    constexpr std::size_t kSmallestPiece = 16384;  // samples: a thread for less costs more
    const std::size_t pieces =
        std::max<std::size_t>(1, std::min(pieces_, chunk.size() / kSmallestPiece));
    if (pieces == 1) {
        formatRows(chunk, 0, chunk.size(), terms, *time_, text_);
    } else {
        pieceText_.resize(pieces);
        std::vector<TimeFormatter> times(pieces, *time_);
        runInPieces(pieces, [&](std::size_t k) {
            pieceText_[k].clear();
            formatRows(chunk, chunk.size() * k / pieces, chunk.size() * (k + 1) / pieces, terms,
                       times[k], pieceText_[k]);
        });
        for (const std::string& piece : pieceText_)
            text_ += piece;
        *time_ = times.back();  // in force after the chunk, as one piece leaves it
    }
    samples_ += chunk.size();
    textBytes_ += text_.size();
    out_.write(text_);
    text_.clear();
}

void SampleCsvWriter::commit() {
    if (!text_.empty()) {  // the header of a recording without samples
        textBytes_ += text_.size();
        out_.write(text_);
        text_.clear();
    }
    out_.commit();
}

int correctedValueDecimals(const RecordingInfo& info) {
    return std::clamp(info.valueDecimals, 5, 7);
}

}  // namespace accelcal
