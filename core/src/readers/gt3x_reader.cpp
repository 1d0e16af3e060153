// SPDX-License-Identifier: GPL-3.0-or-later
#include "gt3x_reader.h"

#include <zip.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <map>
#include <optional>
#include <vector>

#include "accelcal/datetime.h"
#include "accelcal/error.h"

namespace accelcal::readers {
namespace {

constexpr double kTicksAtUnixEpoch = 621355968000000000.0;  // .NET ticks of 1970-01-01

enum Record : unsigned char {
    kActivity = 0x00,
    kEvent = 0x03,
    kParameters = 0x15,
    kSensorSchema = 0x18,
    kSensorData = 0x19,
    kActivity2 = 0x1A,
};

// An entry of the archive, read in blocks.
class ZipEntry {
public:
    ZipEntry(zip_t* archive, zip_int64_t index, std::string path) : path_(std::move(path)) {
        file_ = zip_fopen_index(archive, static_cast<zip_uint64_t>(index), 0);
        if (!file_)
            throw Error(
                path_, "",
                std::string("cannot open an entry of the archive: ") + zip_strerror(archive));
        zip_stat_t st;
        if (zip_stat_index(archive, static_cast<zip_uint64_t>(index), 0, &st) == 0 &&
            (st.valid & ZIP_STAT_SIZE))
            size_ = st.size;
    }
    ~ZipEntry() {
        if (file_) zip_fclose(file_);
    }
    ZipEntry(const ZipEntry&) = delete;
    ZipEntry& operator=(const ZipEntry&) = delete;

    std::size_t read(unsigned char* buffer, std::size_t capacity) {
        const zip_int64_t n = zip_fread(file_, buffer, capacity);
        if (n < 0)
            throw Error(path_, "",
                        std::string("the archive is damaged: ") + zip_file_strerror(file_));
        consumed_ += static_cast<std::uint64_t>(n);
        return static_cast<std::size_t>(n);
    }
    double fraction() const {
        return size_ ? std::min(1.0, double(consumed_) / double(size_)) : 1.0;
    }
    std::uint64_t size() const { return size_; }

private:
    std::string path_;
    zip_file_t* file_ = nullptr;
    std::uint64_t size_ = 0, consumed_ = 0;
};

// A metadata entry (info.txt is a few hundred bytes) read up to maxBytes: a damaged or
// hostile archive can inflate it to gigabytes. cut: whether it held more.
std::string readMetadataEntry(zip_t* archive, zip_int64_t index, const std::string& path,
                              std::size_t maxBytes, bool& cut) {
    ZipEntry entry(archive, index, path);
    std::string text;
    unsigned char buf[4096];
    cut = false;
    for (std::size_t n; (n = entry.read(buf, sizeof buf)) > 0;) {
        if (text.size() + n > maxBytes) {
            text.append(reinterpret_cast<char*>(buf), maxBytes - text.size());
            cut = true;
            break;
        }
        text.append(reinterpret_cast<char*>(buf), n);
    }
    return text;
}
constexpr std::size_t kMaxInfoBytes = 1 << 20;
// activity.bin: a run of all-zero samples longer than this (s) is no data, but a gap.
constexpr double kMaxZeroRunS = 60;

// Seconds without records longer than this are left as a gap, not filled: ActiLife's
// fill of idle sleep would be a day of flat samples that say nothing, taking memory.
constexpr double kMaxFillS = 24 * 3600;
// A record this far after the one before is held until the next one shows whether the
// recording jumped there (an idle device left for days) or one glitched record did.
constexpr double kOutOfLineS = 24 * 3600;

// The samples an ACTIVITY (12-bit, 9 bytes per 2 samples) or ACTIVITY2 (6 bytes) record holds.
std::size_t activitySamples(std::size_t bytes, bool twelveBit) {
    return twelveBit ? bytes * 2 / 9 : bytes / 6;
}

// log.bin records one second each, so the samples in its ACTIVITY records are its rate:
// the most common count among the first full ones (0 when there are none). info.txt can
// be wrong; the records are what the device did.
std::size_t recordsRate(ZipEntry& entry) {
    std::vector<unsigned char> data(1 << 18);
    std::size_t filled = 0;
    for (std::size_t n;
         filled < data.size() && (n = entry.read(data.data() + filled, data.size() - filled)) > 0;)
        filled += n;
    std::map<std::size_t, int> counts;
    int records = 0;
    for (std::size_t i = 0; i + 9 <= filled && records < 64;) {
        const unsigned char* r = data.data() + i;
        const std::size_t n = static_cast<std::size_t>(r[6] | r[7] << 8);
        if (r[0] != 0x1E || i + 9 + n > filled) {
            ++i;
            continue;
        }
        unsigned char x = 0;
        for (std::size_t k = 0; k < 8 + n; ++k)
            x ^= r[k];
        if (static_cast<unsigned char>(~x) != r[8 + n]) {
            ++i;
            continue;
        }
        if ((r[1] == kActivity || r[1] == kActivity2) && n > 1) {
            ++counts[activitySamples(n, r[1] == kActivity)];
            ++records;
        }
        i += 9 + n;
    }
    std::size_t best = 0;
    int seen = 0;
    for (const auto& [count, times] : counts)
        if (times > seen) best = count, seen = times;
    return best;
}

std::map<std::string, std::string> parseInfo(std::string text) {
    if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
    std::map<std::string, std::string> keys;
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find('\n', start);
        if (end == std::string::npos) end = text.size();
        std::string line = text.substr(start, end - start);
        while (!line.empty() && (line.back() == '\r' || line.back() == ' '))
            line.pop_back();
        const std::size_t colon = line.find(':');
        if (colon != std::string::npos) {
            std::string value = line.substr(colon + 1);
            while (!value.empty() && value.front() == ' ')
                value.erase(0, 1);
            keys[line.substr(0, colon)] = value;
        }
        start = end + 1;
    }
    return keys;
}

bool number(std::string s, double& v) {
    for (char& c : s)
        if (c == ',') c = '.';  // "4,03"
    char* end = nullptr;
    v = std::strtod(s.c_str(), &end);
    return end != s.c_str() && std::isfinite(v);
}

// .NET ticks (100 ns since 0001-01-01) of the device's local wall time, as seconds.
bool ticksToSeconds(const std::string& text, double& seconds) {
    double ticks;
    if (!number(text, ticks) || ticks <= 0) return false;
    seconds = (ticks - kTicksAtUnixEpoch) / 1e7;
    return true;
}

// ActiLife writes g rounded to 3 decimals, half away from zero; so does read.gt3x, and
// GGIR's test values depend on it (docs/formats.md 3.3).
float toG(int raw, double scale) {
    return static_cast<float>(std::round(raw / scale * 1000.0) / 1000.0);
}

// toG() of every count a sample can hold (16 bits), for one scale: a week at 100 Hz is
// 180 M counts, and rounding each one (a libm call) took a sixth of reading a .gt3x.
class CountsInG {
public:
    /// The table for this scale, made again only when the scale changes.
    const CountsInG& at(double scale) {
        if (scale != scale_) {
            scale_ = scale;
            for (int raw = -32768; raw < 32768; ++raw)
                g_[static_cast<std::size_t>(raw + 32768)] = toG(raw, scale);
        }
        return *this;
    }
    float operator()(int raw) const { return g_[static_cast<std::size_t>(raw + 32768)]; }

private:
    double scale_ = std::numeric_limits<double>::quiet_NaN();  // none yet
    std::vector<float> g_ = std::vector<float>(65536);
};

// The "SSP" float of PARAMETERS: signed 8-bit exponent, signed 24-bit significand.
double sspFloat(std::uint32_t v) {
    if (v == 0x007FFFFF) return 1e300;
    if (v == 0x00800000) return -1e300;
    const int exponent = static_cast<std::int8_t>(v >> 24);
    std::int32_t significand = static_cast<std::int32_t>(v & 0x00FFFFFF);
    if (significand & 0x00800000) significand -= 0x01000000;
    return significand / 8388608.0 * std::pow(2.0, exponent);
}

struct Sample {
    float x = 0, y = 0, z = 0;
};

class Gt3xReader final : public SampleReader {
public:
    Gt3xReader(const std::string& path, const ReadOptions& options);
    ~Gt3xReader() override;
    const RecordingInfo& info() const override { return info_; }
    bool read(SampleChunk& chunk) override;
    double fractionRead() const override { return entry_ ? entry_->fraction() : 1.0; }
    std::uint64_t estimatedSamples() const override {
        // log.bin: a record of 9 + 6 * rate bytes per second (at most); activity.bin: 4.5 bytes per
        // sample.
        if (!entry_) return 0;
        const double bytes = static_cast<double>(entry_->size());
        return static_cast<std::uint64_t>(logFormat_ ? bytes / (9 + 4.5 * rateHz_) * rateHz_ * 1.5
                                                     : bytes / 4.5);
    }

private:
    bool fill();
    bool readLogRecords(SampleChunk& chunk);
    bool readActivityBin(SampleChunk& chunk);
    /// false: not consumed, the seconds before it are filled first.
    bool activity(const unsigned char* p, std::size_t n, double second, bool twelveBit,
                  SampleChunk& chunk);
    void decodeActivity(const unsigned char* p, std::size_t n, double second, bool twelveBit,
                        SampleChunk& chunk);
    /// Emits the pending fill while the chunk has room; true when some is left.
    bool emitPendingFill(SampleChunk& chunk);
    void emit(double timeS, Sample s, SampleChunk& chunk);
    void finishNotes();

    // Read-only: discarded, never written back. A unique_ptr, so that a constructor
    // that refuses the file after opening it still closes it.
    struct Discard {
        void operator()(zip_t* archive) const { zip_discard(archive); }
    };
    std::string path_;
    std::unique_ptr<zip_t, Discard> archive_;
    std::unique_ptr<ZipEntry> entry_;  // after archive_: closed before it
    bool logFormat_ = true;            // log.bin (v2) or activity.bin (v1)
    RecordingInfo info_;
    double rateHz_ = 30, scale_ = 256;
    CountsInG countsInG_;  // for scale_
    bool fillIdleSleep_ = true;
    std::vector<unsigned char> buffer_;
    std::size_t position_ = 0, filled_ = 0;
    bool eof_ = false, finished_ = false;
    // log.bin state
    double nextSecond_ =
        std::numeric_limits<double>::quiet_NaN();  // second after the last ACTIVITY
    Sample last_;
    bool haveLast_ = false;
    bool sleptSinceActivity_ = false;
    bool lastIsUsbZero_ = false;
    std::uint64_t awakeFilledSamples_ = 0;
    std::uint64_t samples_ = 0, filledSamples_ = 0, checksumErrors_ = 0, usbEvents_ = 0,
                  sleepPeriods_ = 0;
    std::uint64_t imuRecords_ = 0, scaleChangedLate_ = 0;
    double fillFromS_ = 0, fillToS_ = 0;  // seconds still to fill with the last sample
    std::uint64_t backwardsRecords_ = 0, outOfLineRecords_ = 0, unfilledGaps_ = 0, longRecords_ = 0;
    double unfilledS_ = 0;
    // A record far after the one before, held until the next shows which is out of line.
    struct Held {
        std::vector<unsigned char> payload;
        double second = 0;
        bool twelveBit = false;
    };
    std::optional<Held> held_;
    // activity.bin state
    double startS_ = 0;
    std::uint64_t streamIndex_ = 0;
    std::uint64_t zeroRun_ = 0;       // all-zero samples held back (trailing zeros are padding)
    std::uint64_t zeroRunStart_ = 0;  // the stream index of the first of them
    std::uint64_t zerosDropped_ = 0;  // in runs too long to be data
};

Gt3xReader::Gt3xReader(const std::string& path, const ReadOptions& options)
    : path_(path), fillIdleSleep_(options.fillIdleSleep) {
    info_.path = path;
    info_.format = "gt3x";
    info_.units = "g";
    info_.hasTemperature = false;
    info_.timeFormat = TimeFormat::IsoDateTime;
    info_.timeDecimals = 3;
    int error = 0;
    archive_.reset(zip_open(path.c_str(), ZIP_RDONLY, &error));
    if (!archive_) {
        zip_error_t ze;
        zip_error_init_with_code(&ze, error);
        const std::string why = zip_error_strerror(&ze);
        zip_error_fini(&ze);
        throw Error(path, "", "not a readable .gt3x (zip) archive: " + why,
                    error == ZIP_ER_NOZIP || error == ZIP_ER_INCONS
                        ? "a zip keeps its table of contents at its end, so a file cut short "
                          "cannot be opened: "
                          "copy it again from the device or the original"
                        : "");
    }
    const zip_int64_t infoIndex =
        zip_name_locate(archive_.get(), "info.txt", ZIP_FL_NOCASE | ZIP_FL_NODIR);
    const zip_int64_t logIndex =
        zip_name_locate(archive_.get(), "log.bin", ZIP_FL_NOCASE | ZIP_FL_NODIR);
    const zip_int64_t activityIndex =
        zip_name_locate(archive_.get(), "activity.bin", ZIP_FL_NOCASE | ZIP_FL_NODIR);
    if (infoIndex < 0) throw Error(path, "", "the .gt3x archive has no info.txt");
    if (logIndex < 0 && activityIndex < 0)
        throw Error(path, "", "the .gt3x archive has neither log.bin nor activity.bin: no samples");
    logFormat_ = logIndex >= 0;

    bool infoCut = false;
    const auto keys =
        parseInfo(readMetadataEntry(archive_.get(), infoIndex, path, kMaxInfoBytes, infoCut));
    if (infoCut)
        info_.notes.push_back(
            "info.txt holds more than 1 MiB (it has a few hundred bytes): only its first MiB was "
            "read.");
    auto get = [&](const char* k) {
        auto it = keys.find(k);
        return it == keys.end() ? std::string() : it->second;
    };
    info_.serial = get("Serial Number");
    info_.device =
        "ActiGraph " + (get("Device Type").empty() ? std::string("GT3X") : get("Device Type"));
    if (!number(get("Sample Rate"), rateHz_) || !(rateHz_ > 0) || rateHz_ > 1000)
        throw Error(path, "info.txt", "the sample rate '" + get("Sample Rate") + "' is not a rate");
    info_.headerRateHz = rateHz_;
    info_.rateSource = "info.txt's Sample Rate";
    if (logFormat_) {
        ZipEntry probe(archive_.get(), logIndex, path);
        const std::size_t perRecord = recordsRate(probe);
        if (perRecord > 0 && perRecord <= 1000 &&
            std::fabs(static_cast<double>(perRecord) - rateHz_) > 0.5) {
            char buf[200];
            std::snprintf(
                buf, sizeof buf,
                "info.txt says %g Hz, but the records hold %zu samples a second: %zu Hz used.",
                rateHz_, perRecord, perRecord);
            info_.notes.push_back(buf);
            rateHz_ = static_cast<double>(perRecord);
            info_.rateSource = "the records' samples per second (info.txt's Sample Rate disagrees)";
        } else if (perRecord > 0) {
            info_.rateSource = "info.txt's Sample Rate, which the records confirm";
        }
    }
    info_.nominalRateHz = rateHz_;
    // The scale: info.txt, else by model (docs/formats.md 3.2); a PARAMETERS record wins.
    const std::string prefix = info_.serial.substr(0, 3);
    scale_ = (prefix == "NEO" || prefix == "CLE" || prefix == "MRA" || !logFormat_) ? 341 : 256;
    double s;
    if (logFormat_ && number(get("Acceleration Scale"), s) && s > 0) scale_ = s;
    const std::string zone = get("TimeZone");
    info_.timeZone = zone.empty()
                         ? "local time, zone unknown"
                         : "local time (UTC" + std::string(zone[0] == '-' ? "" : "+") + zone + ")";
    for (const char* k :
         {"Device Type", "Firmware", "Battery Voltage", "Board Revision", "Unexpected Resets",
          "Acceleration Scale", "Acceleration Min", "Acceleration Max", "TimeZone", "Limb", "Side",
          "Dominance", "Subject Name", "Sex", "Height", "Mass", "Age"})
        if (!get(k).empty()) info_.metadata[k] = get(k);
    for (const char* k : {"Start Date", "Stop Date", "Last Sample Time", "Download Date"}) {
        double t;
        if (ticksToSeconds(get(k), t)) info_.metadata[k] = formatIsoDateTime(t, 0);
    }
    info_.metadata["container"] =
        logFormat_ ? "log.bin (current format)" : "activity.bin (NHANES format)";
    if (!logFormat_ && !ticksToSeconds(get("Start Date"), startS_))
        throw Error(path, "info.txt",
                    "the start date is missing: the samples of activity.bin cannot be timed");
    entry_ =
        std::make_unique<ZipEntry>(archive_.get(), logFormat_ ? logIndex : activityIndex, path);
    // Room for the largest record (8 + 65535 + 1 bytes), up to 1 MiB for a large log.
    buffer_.resize(std::clamp<std::uint64_t>(entry_->size() + 1, 8 + 65536 + 1, 1 << 20));
}

Gt3xReader::~Gt3xReader() = default;

bool Gt3xReader::fill() {
    std::memmove(buffer_.data(), buffer_.data() + position_, filled_ - position_);
    filled_ -= position_;
    position_ = 0;
    const std::size_t before = filled_;
    while (!eof_ && filled_ < buffer_.size()) {
        const std::size_t n = entry_->read(buffer_.data() + filled_, buffer_.size() - filled_);
        if (n == 0) eof_ = true;
        filled_ += n;
    }
    return filled_ > before;
}

void Gt3xReader::emit(double timeS, Sample s, SampleChunk& chunk) {
    chunk.timeS.push_back(timeS);
    chunk.x.push_back(s.x);
    chunk.y.push_back(s.y);
    chunk.z.push_back(s.z);
}

bool Gt3xReader::emitPendingFill(SampleChunk& chunk) {
    const std::size_t perSecond = static_cast<std::size_t>(std::lround(rateHz_));
    while (fillFromS_ < fillToS_ && chunk.size() < 60000) {
        for (std::size_t i = 0; i < perSecond; ++i)
            emit(fillFromS_ + static_cast<double>(i) / rateHz_, last_, chunk);
        filledSamples_ += perSecond;
        if (!sleptSinceActivity_) awakeFilledSamples_ += perSecond;
        fillFromS_ += 1;
    }
    return fillFromS_ < fillToS_;
}

// One ACTIVITY (12-bit, y x z) or ACTIVITY2 (int16, x y z) record: one second of samples.
bool Gt3xReader::activity(const unsigned char* p, std::size_t n, double second, bool twelveBit,
                          SampleChunk& chunk) {
    // A record held for being far after the one before: this one decides. Back in line
    // with the records before it, the held one was the glitch; otherwise the recording
    // really jumped, and the held one goes first.
    if (held_) {
        Held h = std::move(*held_);
        held_.reset();
        if (second < h.second && second >= nextSecond_) {
            ++outOfLineRecords_;
        } else {
            ++unfilledGaps_;  // a jump of more than a day is never filled (kMaxFillS)
            unfilledS_ += h.second - nextSecond_;
            decodeActivity(h.payload.data(), h.payload.size(), h.second, h.twelveBit, chunk);
        }
    }
    if (haveLast_ && second < nextSecond_) {  // time going backwards: the record is dropped
        ++backwardsRecords_;
        return true;
    }
    if (haveLast_ && second - nextSecond_ > kOutOfLineS) {
        held_ = Held{std::vector<unsigned char>(p, p + n), second, twelveBit};
        return true;
    }
    // Seconds with no record between two records: ActiLife repeats the last sample (the
    // device stored nothing while in idle sleep, or lost a record). After a USB event the
    // last sample is zero, which ActiLife writes as zeros: those stay a gap here. The fill
    // is emitted chunk by chunk, so a long one takes no memory.
    if (fillIdleSleep_ && haveLast_ && second > nextSecond_ && !lastIsUsbZero_) {
        if (second - nextSecond_ <= kMaxFillS) {
            fillFromS_ = nextSecond_;
            fillToS_ = second;
            nextSecond_ = second;
            return false;
        }
        ++unfilledGaps_;
        unfilledS_ += second - nextSecond_;
    }
    decodeActivity(p, n, second, twelveBit, chunk);
    return true;
}

void Gt3xReader::decodeActivity(const unsigned char* p, std::size_t n, double second,
                                bool twelveBit, SampleChunk& chunk) {
    if (n == 1) {  // a USB connection event: no samples, and a zero "last sample"
        ++usbEvents_;
        lastIsUsbZero_ = true;
        nextSecond_ = second + 1;
        sleptSinceActivity_ = false;
        return;
    }
    lastIsUsbZero_ = false;
    sleptSinceActivity_ = false;
    const std::size_t count = activitySamples(n, twelveBit);
    // A record holds one second: more samples than the rate are kept, spread over it.
    const double period = count > static_cast<std::size_t>(std::lround(rateHz_))
                              ? 1.0 / static_cast<double>(count)
                              : 1.0 / rateHz_;
    if (count > static_cast<std::size_t>(std::lround(rateHz_))) ++longRecords_;
    const CountsInG& g = countsInG_.at(scale_);
    for (std::size_t k = 0; k < count; ++k) {
        int v[3];
        if (twelveBit) {
            for (int c = 0; c < 3; ++c) {
                const std::size_t bit = (3 * k + static_cast<std::size_t>(c)) * 12, i = bit / 8;
                int raw =
                    (bit % 8 == 0) ? (p[i] << 4 | p[i + 1] >> 4) : ((p[i] & 0x0F) << 8 | p[i + 1]);
                if (raw & 0x800) raw -= 0x1000;
                v[c] = raw;
            }
            std::swap(v[0], v[1]);  // stored y, x, z
        } else {
            for (int c = 0; c < 3; ++c)
                v[c] = static_cast<std::int16_t>(p[6 * k + 2 * c] | p[6 * k + 2 * c + 1] << 8);
        }
        last_ = {g(v[0]), g(v[1]), g(v[2])};
        haveLast_ = true;
        emit(second + static_cast<double>(k) * period, last_, chunk);
    }
    samples_ += count;
    if (std::isnan(info_.firstSampleS) && count) info_.firstSampleS = second;
    nextSecond_ = second + 1;
}

bool Gt3xReader::readLogRecords(SampleChunk& chunk) {
    while (chunk.size() < 60000) {
        if (emitPendingFill(chunk)) return true;
        if (filled_ - position_ < 8 + 65536 + 1 && !eof_) fill();
        if (position_ >= filled_) return false;
        const unsigned char* r = buffer_.data() + position_;
        const std::size_t available = filled_ - position_;
        if (r[0] != 0x1E) {  // padding or damage: find the next separator
            ++position_;
            continue;
        }
        if (available < 8) {  // (fill() above read all there is)
            info_.notes.push_back("log.bin ends in a cut record, ignored.");
            return false;
        }
        const unsigned type = r[1];
        const double second =
            static_cast<double>(static_cast<std::uint32_t>(r[2] | r[3] << 8 | r[4] << 16) |
                                static_cast<std::uint32_t>(r[5]) << 24);
        const std::size_t n = static_cast<std::size_t>(r[6] | r[7] << 8);
        if (available < 9 + n) {
            if (eof_) {
                info_.notes.push_back("log.bin ends in a cut record, ignored.");
                return false;
            }
            fill();
            continue;
        }
        unsigned char x = 0;
        for (std::size_t i = 0; i < 8 + n; ++i)
            x ^= r[i];
        if (static_cast<unsigned char>(~x) != r[8 + n]) {
            ++checksumErrors_;
            ++position_;  // resynchronise on the next separator
            continue;
        }
        const unsigned char* payload = r + 8;
        switch (type) {
            case kActivity:
            case kActivity2:
                if (!activity(payload, n, second, type == kActivity, chunk))
                    continue;  // fill first
                break;
            case kEvent:
                if (n >= 1 && payload[0] == 0x08) {
                    sleptSinceActivity_ = true;
                    ++sleepPeriods_;
                }
                break;
            case kParameters:
                for (std::size_t i = 0; i + 8 <= n; i += 8) {
                    const unsigned space = payload[i] | payload[i + 1] << 8,
                                   id = payload[i + 2] | payload[i + 3] << 8;
                    const std::uint32_t value =
                        static_cast<std::uint32_t>(payload[i + 4] | payload[i + 5] << 8 |
                                                   payload[i + 6] << 16) |
                        static_cast<std::uint32_t>(payload[i + 7]) << 24;
                    if (space == 0 && id == 55) {  // ACCEL_SCALE
                        const double scale = sspFloat(value);
                        if (scale > 0 && scale < 1e5 && scale != scale_) {
                            if (samples_) ++scaleChangedLate_;
                            scale_ = scale;
                        }
                    }
                }
                break;
            case kSensorSchema:
            case kSensorData:
                ++imuRecords_;
                break;
            default:
                break;
        }
        position_ += 9 + n;
    }
    return true;
}

// activity.bin: one 12-bit y, x, z stream from the start date, 341 LSB/g; trailing
// all-zero samples are padding, not data.
bool Gt3xReader::readActivityBin(SampleChunk& chunk) {
    const CountsInG& g = countsInG_.at(scale_);
    while (chunk.size() < 60000) {
        if (filled_ - position_ < 9) {
            fill();
            if (filled_ - position_ < 9) return false;
        }
        // Two samples (72 bits) per 9 bytes.
        const unsigned char* p = buffer_.data() + position_;
        for (int k = 0; k < 2; ++k) {
            int v[3];
            for (int c = 0; c < 3; ++c) {
                const std::size_t bit = static_cast<std::size_t>(3 * k + c) * 12, i = bit / 8;
                int raw =
                    (bit % 8 == 0) ? (p[i] << 4 | p[i + 1] >> 4) : ((p[i] & 0x0F) << 8 | p[i + 1]);
                if (raw & 0x800) raw -= 0x1000;
                v[c] = raw;
            }
            const Sample s{g(v[1]), g(v[0]), g(v[2])};
            const std::uint64_t index = streamIndex_++;
            if (v[0] == 0 && v[1] == 0 && v[2] == 0) {
                if (zeroRun_++ == 0) zeroRunStart_ = index;
                continue;
            }
            // Zeros that data followed: a short run was data (emitted); a run of more than
            // a minute is not (a sensor under gravity never reads 0, 0, 0 for that long)
            // and stays a gap. The run is a count, never a copy: a compressed archive can
            // hold billions of zeros.
            if (zeroRun_ <= kMaxZeroRunS * rateHz_) {
                for (std::uint64_t z = 0; z < zeroRun_; ++z)
                    emit(startS_ + static_cast<double>(zeroRunStart_ + z) / rateHz_, Sample{},
                         chunk);
                samples_ += zeroRun_;
            } else {
                zerosDropped_ += zeroRun_;
            }
            zeroRun_ = 0;
            ++samples_;
            emit(startS_ + static_cast<double>(index) / rateHz_, s, chunk);
            if (std::isnan(info_.firstSampleS)) info_.firstSampleS = chunk.timeS.front();
        }
        position_ += 9;
    }
    return true;
}

void Gt3xReader::finishNotes() {
    if (checksumErrors_)
        info_.notes.push_back(std::to_string(checksumErrors_) +
                              " log.bin records failed their checksum and were skipped.");
    if (filledSamples_) {
        const std::uint64_t perSecond =
            std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::lround(rateHz_)));
        info_.notes.push_back(
            std::to_string(filledSamples_ / perSecond) + " s without records (" +
            std::to_string((filledSamples_ - awakeFilledSamples_) / perSecond) + " s in " +
            std::to_string(sleepPeriods_) +
            " idle-sleep periods) were filled with the last sample, as ActiLife does; "
            "such flat windows are never taken as still.");
    }
    if (usbEvents_)
        info_.notes.push_back(std::to_string(usbEvents_) +
                              " USB connection events; the seconds after them hold no samples.");
    if (imuRecords_)
        info_.notes.push_back("IMU records (" + std::to_string(imuRecords_) +
                              ") are present and not used.");
    if (scaleChangedLate_)
        info_.notes.push_back("The acceleration scale changed after the first samples.");
    if (zeroRun_)
        info_.notes.push_back(std::to_string(zeroRun_) +
                              " trailing all-zero samples (padding) were dropped.");
    if (zerosDropped_)
        info_.notes.push_back(
            std::to_string(zerosDropped_) +
            " all-zero samples in runs of more than a minute (no sensor reads 0, 0, 0 that long) "
            "were dropped: gaps.");
    if (held_)
        ++outOfLineRecords_;  // the last record, far after the others: nothing can confirm it
    if (backwardsRecords_)
        info_.notes.push_back(
            std::to_string(backwardsRecords_) +
            " records whose time went back before the records before them were dropped.");
    if (outOfLineRecords_)
        info_.notes.push_back(
            std::to_string(outOfLineRecords_) +
            " records whose time jumped more than a day ahead of their neighbours were dropped.");
    if (unfilledGaps_) {
        char buf[200];
        std::snprintf(
            buf, sizeof buf,
            "%llu gaps of more than a day without records (%.1f h) were left as gaps, not filled.",
            static_cast<unsigned long long>(unfilledGaps_), unfilledS_ / 3600);
        info_.notes.push_back(buf);
    }
    if (longRecords_)
        info_.notes.push_back(std::to_string(longRecords_) +
                              " records held more samples than the rate; all were kept.");
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", scale_);
    info_.metadata["scale_lsb_per_g"] = buf;
}

bool Gt3xReader::read(SampleChunk& chunk) {
    chunk.clear();
    if (finished_) return false;
    chunk.reserve(
        static_cast<std::size_t>(std::min<std::uint64_t>(1 << 16, estimatedSamples() + 1024)),
        false);
    const bool more = logFormat_ ? readLogRecords(chunk) : readActivityBin(chunk);
    if (!more) {
        finished_ = true;
        finishNotes();
        if (samples_ == 0) throw Error(path_, "", "the archive holds no acceleration samples");
    }
    return !chunk.empty();
}

}  // namespace

std::unique_ptr<SampleReader> openGt3x(const std::string& path, const ReadOptions& options) {
    return std::make_unique<Gt3xReader>(path, options);
}

}  // namespace accelcal::readers
