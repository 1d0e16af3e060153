// SPDX-License-Identifier: GPL-3.0-or-later
// What a reader hands to the rest of accelcal: the recording's description and its
// samples, chunk by chunk, so that nothing ever holds a whole week of samples twice.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace accelcal {

/// How a file writes its times; kept so that exports can write time in the input's form.
enum class TimeFormat {
    UnixSeconds,       // 1551178506.0100
    UnixMilliseconds,  // 1551178506010
    IsoDateTime,       // 2019-12-23 21:04:06.690 (or with 'T', with or without a zone)
    ElapsedSeconds,    // 0.00, 0.01, ... from the start of the recording
    Generated,         // the file has no times: start + i / rate
};

/// How a reader makes an axis's values from the device's counts, where one formula holds
/// for the whole recording, as GENEActiv's calibration does. The desktop application then
/// holds the counts (sample_column.h).
struct CountCoding {
    double countScale = 1, offset = 0, divisor = 1;
    /// The reader and the store both compute values here, so they agree bit for bit.
    float valueOf(double count) const {
        return static_cast<float>((count * countScale - offset) / divisor);
    }
};

/// A recording's description: what the file says, and what the reader found.
struct RecordingInfo {
    std::string path;
    std::string
        format;  // "csv", "cwa", "bin", "gt3x", "actilife-csv", "geneactiv-csv", "simulated"
    std::string device;  // "" when the file does not say
    std::string serial;  // "" when the file does not say
    /// The rate the reader works at: the header's, unless the file's own timestamps
    /// (blocks, pages, records, the time column) show another; rateSource says which.
    double nominalRateHz = 0;
    double headerRateHz =
        std::numeric_limits<double>::quiet_NaN();  // what the header claims (NaN: no header rate)
    std::string rateSource;  // e.g. "the page times (the header's 8.57 Hz is 90 % off)"
    double firstSampleS = std::numeric_limits<double>::quiet_NaN();  // time of the first sample
    std::string timeZone;  // "UTC", "+01:00", "+01:00 to +00:00 (Europe/London)", or "local time,
                           // zone unknown"
    /// Text times with a UTC offset: the offsets of the first and the last sample (they
    /// differ across a clock change; the last one, like the shift below, is known once
    /// the file is read); nullopt for every other clock.
    std::optional<int> firstUtcOffsetS, lastUtcOffsetS;
    bool zeroOffsetAsZ = true;  // the file writes UTC as "Z" (else "+00:00", as a zone in winter)
    /// Local text times without a zone whose clock went back (an autumn clock change):
    /// the seconds added to the times after it so that they go on (3600 per change).
    int clockFoldShiftS = 0;
    TimeFormat timeFormat = TimeFormat::UnixSeconds;
    int timeDecimals = 0;     // decimals of the seconds in the input's times
    char isoSeparator = ' ';  // 'T' or ' ' between date and time (IsoDateTime)
    int valueDecimals = 0;    // decimals of the acceleration as the file writes it (0: binary)
    bool hasTemperature = false;
    /// x, y, z's counts to values, when the reader says (GENEActiv .bin); others are
    /// found to be counts times a step where they are.
    std::optional<std::array<CountCoding, 3>> countCoding;
    std::string units;  // how acceleration was found: "g", "m/s² (converted to g)"
    std::map<std::string, std::string> metadata;  // anything else the header says
    std::vector<std::string> notes;               // things the reader noticed that did not stop it
};

/// A run of consecutive samples. Acceleration in g (float32: ample for sensors of 12-16 bits); time
/// in seconds on the file's clock (Unix seconds; naive local time when the file gives no zone).
struct SampleChunk {
    std::vector<double> timeS;
    std::vector<float> x, y, z;
    std::vector<float> temperatureC;  // empty when the recording has no temperature
    /// How to write the times back as the file had them, where that changes: from sample
    /// `first` of this chunk on, the text time is time + writeOffsetS (a zoned CSV: the
    /// sample's UTC offset; a local-time CSV after its clock went back: minus the shift).
    /// Empty: one offset for the recording (RecordingInfo::firstUtcOffsetS, or none).
    struct ClockRun {
        std::size_t first;
        int writeOffsetS;
    };
    std::vector<ClockRun> clockRuns;

    std::size_t size() const { return timeS.size(); }
    bool empty() const { return timeS.empty(); }
    void clear();
    void reserve(std::size_t n, bool withTemperature);
};

/// A source of samples: a file reader, or the simulator.
class SampleReader {
public:
    virtual ~SampleReader() = default;
    /// The description; notes may grow while reading.
    virtual const RecordingInfo& info() const = 0;
    /// Replaces chunk's contents with the next samples in time order. Returns false,
    /// with chunk empty, when there are no more. Throws Error on unreadable input.
    virtual bool read(SampleChunk& chunk) = 0;
    /// How much of the input has been consumed, 0..1, for progress bars.
    virtual double fractionRead() const = 0;
    /// About how many samples the whole input holds (from its size), 0 when unknown;
    /// lets a caller that keeps the samples reserve memory once.
    virtual std::uint64_t estimatedSamples() const { return 0; }
};

}  // namespace accelcal
