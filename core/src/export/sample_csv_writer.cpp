// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/sample_csv_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "../readers/read_ahead.h"
#include "../text/number_format.h"
#include "accelcal/datetime.h"
#include "accelcal/error.h"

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

    void append(std::string& out, double t) {
        if (form == Form::Seconds) return text::appendFixed(out, t, decimals);
        if (form == Form::Milliseconds) return text::appendFixed(out, t * 1000, decimals);
        if (!std::isfinite(t)) {
            out += "NaN";
            return;
        }
        static constexpr double kPow10[] = {1, 1e1, 1e2, 1e3, 1e4, 1e5, 1e6, 1e7, 1e8, 1e9};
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
        if (decimals > 0) {
            char digits[16];
            std::snprintf(digits, sizeof digits, ".%0*lld", decimals, fraction);
            out += digits;
        }
        out += suffix;
    }
};

SampleCsvWriter::SampleCsvWriter(const std::string& path, const RecordingInfo& info,
                                 int valueDecimals)
    : out_(path, OutputFile::wantsGzip(path)),
      time_(std::make_unique<TimeFormatter>(info)),
      valueDecimals_(std::clamp(valueDecimals, 0, 9)),
      temperature_(info.hasTemperature) {
    text_ = temperature_ ? "time,x,y,z,temperature\n" : "time,x,y,z\n";
}

SampleCsvWriter::~SampleCsvWriter() = default;

void SampleCsvWriter::write(const SampleChunk& chunk, const Coefficients& c) {
    // The model's terms once per chunk, not per sample.
    const bool useTemperature = c.usesTemperature() && !chunk.temperatureC.empty();
    double offset[3], scale[3], slope[3];
    for (int a = 0; a < 3; ++a) {
        offset[a] = c.offsetG[a];
        scale[a] = c.scale[a];
        slope[a] = useTemperature ? c.temperatureCoefficientGPerC[a] : 0;
    }
    const double reference = useTemperature ? c.referenceTemperatureC : 0;
    const bool writeTemperature = temperature_ && !chunk.temperatureC.empty();
    const float* axes[3] = {chunk.x.data(), chunk.y.data(), chunk.z.data()};
    text_.reserve(text_.size() + chunk.size() * 64);
    std::size_t run = 0;
    for (std::size_t i = 0; i < chunk.size(); ++i) {
        for (; run < chunk.clockRuns.size() && chunk.clockRuns[run].first <= i; ++run)
            time_->setOffset(chunk.clockRuns[run].writeOffsetS);
        time_->append(text_, chunk.timeS[i]);
        const double dT = useTemperature ? chunk.temperatureC[i] - reference : 0;
        for (int a = 0; a < 3; ++a) {
            text_ += ',';
            text::appendFixed(text_, (axes[a][i] + offset[a]) * scale[a] + dT * slope[a],
                              valueDecimals_);
        }
        if (temperature_) {
            text_ += ',';
            if (writeTemperature) text::appendFixed(text_, chunk.temperatureC[i], 2);
        }
        text_ += '\n';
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

CorrectedExport writeCorrectedCsv(SampleReader& reader, const Coefficients& coefficients,
                                  const std::string& path, const Progress& progress) {
    const RecordingInfo info = reader.info();
    if (coefficients.usesTemperature() && !info.hasTemperature)
        throw Error(
            path, "",
            "the coefficients have temperature terms, and " + info.path + " has no temperature",
            "use coefficients fitted without temperature");
    SampleCsvWriter writer(path, info, correctedValueDecimals(info));
    // Parsing the input and formatting the output each take about half the time: on two
    // cores they overlap. (The reader's destructor stops its thread on an error.)
    readers::ReadAheadReader ahead(reader);
    progress.update(0, "writing corrected data");
    SampleChunk chunk;
    while (ahead.read(chunk)) {
        writer.write(chunk, coefficients);
        progress.checkCancel();
        progress.update(ahead.fractionRead(), "writing corrected data");
    }
    writer.commit();
    return {path, writer.samples(), writer.textBytes()};
}

}  // namespace accelcal
