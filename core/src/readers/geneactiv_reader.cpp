// SPDX-License-Identifier: GPL-3.0-or-later
#include "geneactiv_reader.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <vector>

#include "../text/line_source.h"
#include "accelcal/datetime.h"
#include "accelcal/error.h"

namespace accelcal::readers {
namespace {

constexpr std::size_t kSamplesPerPage = 300;
constexpr std::size_t kHexPerSample = 12;
// Plausible header values (docs/formats.md 2): gains near 25600, offsets of a few hundred,
// rates of 10-100 Hz.
constexpr double kSmallestGain = 100, kLargestOffset = 1e6, kHighestRateHz = 1000;
// The header's calibration: g = (raw * kRawScale - offset) / gain.
constexpr double kRawScale = 100;

// "Key:Value" with the value's padding (spaces, NULs) removed; key "" when no colon.
std::pair<std::string_view, std::string_view> keyValue(std::string_view line) {
    auto clean = [](std::string_view s) {
        while (!s.empty() && (s.front() == ' ' || s.front() == '\0' || s.front() == '\t'))
            s.remove_prefix(1);
        while (!s.empty() &&
               (s.back() == ' ' || s.back() == '\0' || s.back() == '\t' || s.back() == '\r'))
            s.remove_suffix(1);
        return s;
    };
    const std::size_t colon = line.find(':');
    if (colon == std::string_view::npos) return {"", clean(line)};
    return {clean(line.substr(0, colon)), clean(line.substr(colon + 1))};
}

// A number that may use a decimal comma and carry a unit ("85,7 Hz").
bool number(std::string_view s, double& v) {
    std::string t(s);
    for (char& c : t)
        if (c == ',') c = '.';
    char* end = nullptr;
    v = std::strtod(t.c_str(), &end);
    return end != t.c_str() && std::isfinite(v);
}

// "2013-05-30 10:12:54:500": local time, milliseconds after the last colon.
bool pageTime(std::string_view s, double& seconds) {
    std::string t(s);
    const std::size_t last = t.rfind(':');
    if (last != std::string::npos && last > 16) t[last] = '.';
    const auto parsed = parseIsoDateTime(t);
    if (!parsed) return false;
    seconds = parsed->seconds;
    return true;
}

constexpr std::array<signed char, 256> hexTable() {
    std::array<signed char, 256> t{};
    for (auto& v : t)
        v = -1;
    for (int c = '0'; c <= '9'; ++c)
        t[c] = static_cast<signed char>(c - '0');
    for (int c = 'A'; c <= 'F'; ++c)
        t[c] = static_cast<signed char>(c - 'A' + 10);
    for (int c = 'a'; c <= 'f'; ++c)
        t[c] = static_cast<signed char>(c - 'a' + 10);
    return t;
}
constexpr auto kHex = hexTable();

bool isHexLine(std::string_view s) {
    if (s.size() < kHexPerSample) return false;
    for (std::size_t i = 0; i < kHexPerSample; ++i)
        if (kHex[static_cast<unsigned char>(s[i])] < 0) return false;
    return true;
}

class GeneactivReader final : public SampleReader {
public:
    GeneactivReader(const std::string& path, const ReadOptions& options);
    const RecordingInfo& info() const override { return info_; }
    bool read(SampleChunk& chunk) override;
    double fractionRead() const override { return lines_.fractionRead(); }
    std::uint64_t estimatedSamples() const override {
        return lines_.estimatedLines() / 10 * kSamplesPerPage;
    }

private:
    void readHeader();
    void checkRateAgainstPageTimes();
    /// Reads one page into chunk with its times. False at the end of the file.
    bool readPage(SampleChunk& chunk);
    [[noreturn]] void fail(const std::string& what) const {
        throw Error(info_.path, "line " + std::to_string(lines_.lineNumber()), what);
    }

    text::LineSource lines_;
    RecordingInfo info_;
    std::map<std::string, std::string, std::less<>> header_;
    std::array<CountCoding, 3> coding_{};  // x, y, z: the header's gain and offset
    // coding_[a].valueOf() of every 12-bit count (raw + 2048): a division a value, and a
    // third of reading a .bin, done 4,096 times per axis instead.
    std::array<std::vector<float>, 3> valueOfCount_;
    // Sample times count from the first page's time at the nominal rate (page times are
    // rounded to 0.5 or 1 s, so they cannot time samples within a page), re-anchored
    // when a page's time is ahead of the count by more than kReanchorS: a gap.
    static constexpr double kReanchorS = 3;
    double anchorS_ = std::numeric_limits<double>::quiet_NaN();
    std::uint64_t countedSinceAnchor_ = 0;
    std::size_t gapsFound_ = 0;
    bool pendingPage_ = false;  // "Recorded Data" was read: a page begins
    bool finished_ = false;
    std::uint64_t pages_ = 0, samples_ = 0, skippedPages_ = 0;
    std::string cutPage_;
};

GeneactivReader::GeneactivReader(const std::string& path, const ReadOptions&) : lines_(path) {
    info_.path = path;
    info_.format = "bin";
    info_.hasTemperature = true;
    info_.units = "g";
    info_.timeFormat = TimeFormat::IsoDateTime;
    info_.timeDecimals = 3;
    readHeader();
    checkRateAgainstPageTimes();
}

// The header's rate against the page times. Pages hold 300 samples each and carry the
// time of their first sample, rounded to 0.5-1 s, so over many pages they show the rate
// to a percent or two. Beyond 5 % they win (a header 10x off would stretch the times
// tenfold and make a 9-minute recording look 90 minutes long).
void GeneactivReader::checkRateAgainstPageTimes() {
    constexpr int kPages = 40;
    constexpr double kTolerance = 0.05;
    text::LineSource scan(info_.path);
    std::string_view line;
    std::vector<double> times;  // page times, in order
    // Pages take about 10 lines; a damaged file without page times is not read to its end.
    for (int lines = 0; lines < 100 + 12 * kPages && times.size() < kPages && scan.next(line);
         ++lines) {
        const auto [key, value] = keyValue(line);
        double t;
        if (key == "Page Time" && pageTime(value, t)) times.push_back(t);
    }
    info_.headerRateHz = info_.nominalRateHz;
    info_.rateSource = "the header's Measurement Frequency";
    // The longest run of pages whose times step forward alike (a gap or a glitch ends a run).
    if (times.size() < 3) return;
    std::vector<double> steps;
    for (std::size_t i = 1; i < times.size(); ++i)
        steps.push_back(times[i] - times[i - 1]);
    std::vector<double> sorted = steps;
    std::nth_element(sorted.begin(), sorted.begin() + sorted.size() / 2, sorted.end());
    const double typical = sorted[sorted.size() / 2];
    if (!(typical > 0)) return;
    std::size_t bestFrom = 0, bestPages = 0;
    for (std::size_t from = 0; from < steps.size();) {
        std::size_t to = from;
        while (to < steps.size() && steps[to] > 0.5 * typical && steps[to] < 2 * typical)
            ++to;
        if (to - from > bestPages) bestFrom = from, bestPages = to - from;
        from = to + 1;
    }
    if (bestPages < 2) return;
    const double span = times[bestFrom + bestPages] - times[bestFrom];
    const double measured = static_cast<double>(bestPages * kSamplesPerPage) / span;
    const double off = measured / info_.nominalRateHz - 1;
    char buf[240];
    if (std::fabs(off) <= kTolerance) {
        info_.rateSource = "the header's Measurement Frequency, which the page times confirm";
        return;
    }
    std::snprintf(buf, sizeof buf,
                  "The header's Measurement Frequency, %g Hz, is %.0f %% off what the page times "
                  "show, %.4g Hz: "
                  "the page times were used.",
                  info_.nominalRateHz, std::fabs(off) * 100, measured);
    info_.notes.push_back(buf);
    info_.nominalRateHz = measured;
    info_.rateSource = "the page times (the header's Measurement Frequency disagrees)";
}

void GeneactivReader::readHeader() {
    std::string_view line;
    bool first = true;
    while (lines_.next(line)) {
        const auto [key, value] = keyValue(line);
        if (first) {
            first = false;
            if (value != "Device Identity")
                throw Error(info_.path, "line 1",
                            "not a GENEActiv .bin file (it does not begin with 'Device Identity')");
        }
        if (key.empty() && value == "Recorded Data") {
            pendingPage_ = true;
            break;
        }
        if (!key.empty()) header_.emplace(std::string(key), std::string(value));
    }
    auto get = [&](std::string_view k) {
        auto it = header_.find(k);
        return it == header_.end() ? std::string() : it->second;
    };
    if (!header_.count("x gain") || !header_.count("Measurement Frequency") ||
        (!pendingPage_ && !header_.count("Number of Pages")))
        throw Error(info_.path, "header",
                    "the header is cut short: it lacks the calibration data or the rate");
    const std::string type = get("Device Type");
    if (!type.empty() && type.find("GENEActiv") == std::string::npos)
        throw Error(info_.path, "header", "the device type is '" + type + "', not GENEActiv",
                    "accelcal reads GENEActiv .bin files; this layout from another device is not "
                    "supported");
    const char* axes[3] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a) {
        double g = 0, o = 0;
        if (!number(get(std::string(axes[a]) + " gain"), g) || g == 0 ||
            !number(get(std::string(axes[a]) + " offset"), o))
            throw Error(
                info_.path, "header",
                std::string("the calibration data for ") + axes[a] + " are missing or zero");
        // Devices write gains near 25600 (LSB per 100 g) and offsets of a few hundred; a
        // gain that would turn the 12-bit samples into thousands of g is damage.
        if (!(std::fabs(g) >= kSmallestGain) || !(std::fabs(o) <= kLargestOffset))
            throw Error(info_.path, "header",
                        std::string("the calibration data for ") + axes[a] + " (gain " +
                            get(std::string(axes[a]) + " gain") + ", offset " +
                            get(std::string(axes[a]) + " offset") + ") are not plausible");
        coding_[a] = {kRawScale, o, g};
        valueOfCount_[a].resize(4096);
        for (int raw = -2048; raw < 2048; ++raw)
            valueOfCount_[a][static_cast<std::size_t>(raw + 2048)] = coding_[a].valueOf(raw);
    }
    info_.countCoding = coding_;
    if (!number(get("Measurement Frequency"), info_.nominalRateHz) || !(info_.nominalRateHz > 0) ||
        info_.nominalRateHz > kHighestRateHz)
        throw Error(
            info_.path, "header",
            "the measurement frequency '" + get("Measurement Frequency") + "' is not a rate");
    info_.device =
        "GENEActiv" + (get("Device Model").empty() ? std::string() : " " + get("Device Model"));
    info_.serial = get("Device Unique Serial Code");
    const std::string zone = get("Time Zone");
    info_.timeZone = zone.empty() ? "local time, zone unknown" : "local time (" + zone + ")";
    for (const char* k : {"Device Firmware Version", "Calibration Date", "Accelerometer Range",
                          "Measurement Period", "Start Time", "Time Zone", "Device Location Code",
                          "Subject Code", "Study Code", "Study Centre", "Number of Pages",
                          "Extract Notes", "Config Notes", "Handedness Code"})
        if (!get(k).empty()) info_.metadata[k] = get(k);
    if (!pendingPage_) throw Error(info_.path, "", "the file holds no data pages");
}

// Reads one page (after its "Recorded Data" line). False at the end of the file.
bool GeneactivReader::readPage(SampleChunk& chunk) {
    std::string_view line;
    if (!pendingPage_) {
        while (lines_.next(line))
            if (keyValue(line).second == "Recorded Data" && keyValue(line).first.empty()) {
                pendingPage_ = true;
                break;
            }
        if (!pendingPage_) return false;
    }
    pendingPage_ = false;
    double time = std::numeric_limits<double>::quiet_NaN(), temperature = std::nan("");
    std::string_view hex;
    while (lines_.next(line)) {
        if (isHexLine(line)) {
            hex = line;
            break;
        }
        const auto [key, value] = keyValue(line);
        if (key.empty() && value == "Recorded Data") {  // a page without data
            pendingPage_ = true;
            ++skippedPages_;
            return true;
        }
        double v;
        if (key == "Page Time") {
            if (!pageTime(value, time)) time = std::nan("");
        } else if (key == "Temperature" && number(value, v)) {
            temperature = v;
        }
    }
    if (hex.empty()) {
        if (!std::isnan(time)) cutPage_ = "The last page has no sample data.";
        return false;
    }
    ++pages_;
    if (std::isnan(time)) {
        ++skippedPages_;
        return true;
    }
    std::size_t count = std::min(hex.size() / kHexPerSample, kSamplesPerPage);
    if (count < kSamplesPerPage)
        cutPage_ = "The last page is cut short: " + std::to_string(count) + " of 300 samples.";
    const double period = 1.0 / info_.nominalRateHz;
    if (std::isnan(anchorS_)) {
        anchorS_ = time;
    } else if (time - (anchorS_ + static_cast<double>(countedSinceAnchor_) * period) > kReanchorS) {
        ++gapsFound_;
        anchorS_ = time;
        countedSinceAnchor_ = 0;
    }
    const float pageTemperature = static_cast<float>(std::isnan(temperature) ? 0 : temperature);
    for (std::size_t i = 0; i < count; ++i) {
        const unsigned char* s =
            reinterpret_cast<const unsigned char*>(hex.data()) + i * kHexPerSample;
        float g[3];
        for (int a = 0; a < 3; ++a) {
            const int h0 = kHex[s[3 * a]], h1 = kHex[s[3 * a + 1]], h2 = kHex[s[3 * a + 2]];
            if ((h0 | h1 | h2) < 0) fail("the page's sample data hold a character that is not hex");
            int raw = h0 << 8 | h1 << 4 | h2;
            if (raw >= 2048) raw -= 4096;  // 12-bit two's complement
            g[a] = valueOfCount_[a][static_cast<std::size_t>(raw + 2048)];
        }
        chunk.timeS.push_back(anchorS_ + static_cast<double>(countedSinceAnchor_ + i) * period);
        chunk.x.push_back(g[0]);
        chunk.y.push_back(g[1]);
        chunk.z.push_back(g[2]);
        chunk.temperatureC.push_back(pageTemperature);
    }
    countedSinceAnchor_ += count;
    samples_ += count;
    if (std::isnan(info_.firstSampleS)) info_.firstSampleS = time;
    return true;
}

bool GeneactivReader::read(SampleChunk& chunk) {
    chunk.clear();
    if (finished_) return false;
    chunk.reserve(
        static_cast<std::size_t>(std::min<std::uint64_t>(1 << 16, estimatedSamples() + 1024)),
        true);
    while (chunk.size() < 60000) {
        if (!readPage(chunk)) {
            finished_ = true;
            if (!cutPage_.empty()) info_.notes.push_back(cutPage_);
            if (lines_.cutShort()) info_.notes.push_back(text::ByteSource::kCutShortNote);
            if (skippedPages_)
                info_.notes.push_back(std::to_string(skippedPages_) +
                                      " pages without a readable time or data were skipped.");
            if (gapsFound_)
                info_.notes.push_back(std::to_string(gapsFound_) +
                                      " times a page began more than 3 s after the "
                                      "samples before it: gaps in the recording.");
            double claimed = 0;
            auto it = info_.metadata.find("Number of Pages");
            if (it != info_.metadata.end() && number(it->second, claimed) &&
                claimed > static_cast<double>(pages_))
                info_.notes.push_back("The header claims " + it->second +
                                      " pages; the file holds " + std::to_string(pages_) + ".");
            if (samples_ == 0) throw Error(info_.path, "", "the file holds no data pages");
            break;
        }
    }
    return !chunk.empty();
}

}  // namespace

std::string geneactivKind(std::string_view head) {
    std::string_view first = head.substr(0, head.find('\n'));
    if (first.rfind("Device Identity", 0) == 0) return "geneactiv";
    if (first.rfind("GENEA/", 0) == 0) return "genea";
    return "";
}

std::unique_ptr<SampleReader> openGeneactiv(const std::string& path, const ReadOptions& options) {
    return std::make_unique<GeneactivReader>(path, options);
}

}  // namespace accelcal::readers
