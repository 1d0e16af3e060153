// SPDX-License-Identifier: GPL-3.0-or-later
#include "actilife_csv.h"

#include <cmath>
#include <vector>

#include "../text/byte_source.h"
#include "accelcal/datetime.h"
#include "accelcal/error.h"
#include "csv_reader.h"

namespace accelcal::readers {
namespace {

constexpr std::size_t kHeaderLines = 10;

std::string trimmed(std::string_view s) {
    // Excel round trips leave trailing commas on header lines.
    while (!s.empty() &&
           (s.back() == ',' || s.back() == ' ' || s.back() == '\r' || s.back() == ';'))
        s.remove_suffix(1);
    while (!s.empty() && s.front() == ' ')
        s.remove_prefix(1);
    return std::string(s);
}

// The value after a label: "Start Time 15:45:00" -> "15:45:00".
std::string after(const std::string& line, const std::string& label) {
    if (line.rfind(label, 0) != 0) return "";
    std::string v = line.substr(label.size());
    while (!v.empty() && (v.front() == ' ' || v.front() == ':'))
        v.erase(0, 1);
    return v;
}

// The runs of digits in s, as numbers; a run too long for an int (no date or time has
// one) saturates, so that it fails the checks after instead of overflowing.
std::vector<int> numbersIn(const std::string& s) {
    constexpr int kSaturated = 1000000000;
    std::vector<int> out;
    int current = -1;
    for (char c : s) {
        if (c >= '0' && c <= '9') {
            current = current < 0                  ? c - '0'
                      : current >= kSaturated / 10 ? kSaturated
                                                   : current * 10 + (c - '0');
        } else if (current >= 0) {
            out.push_back(current);
            current = -1;
        }
    }
    if (current >= 0) out.push_back(current);
    return out;
}

}  // namespace

bool looksLikeActilifeCsv(std::string_view head) {
    const std::string_view first = head.substr(0, head.find('\n'));
    return first.find("Created By ActiGraph") != std::string_view::npos ||
           first.find("Created By Actigraph") != std::string_view::npos;
}

std::unique_ptr<SampleReader> openActilifeCsv(const std::string& path, const ReadOptions& options) {
    const std::string head = text::peekBytes(path, 16384);
    std::vector<std::string> lines;
    for (std::size_t start = 0; start < head.size() && lines.size() < kHeaderLines;) {
        const std::size_t nl = head.find('\n', start);
        if (nl == std::string::npos) break;
        lines.push_back(trimmed(std::string_view(head).substr(start, nl - start)));
        start = nl + 1;
    }
    if (lines.size() < kHeaderLines)
        throw Error(path, "header", "the ActiLife header is cut short (10 lines expected)");
    const std::string& first = lines[0];
    CsvSetup setup;
    setup.skipLines = kHeaderLines;
    setup.dropZeroRows = true;
    RecordingInfo& info = setup.base;
    info.format = "actilife-csv";
    info.units = "g";
    info.timeZone = "local time, zone unknown";
    info.timeFormat = TimeFormat::Generated;
    info.timeDecimals = 3;

    std::string epoch, serial, startTime, startDate;
    for (const std::string& l : lines) {
        if (auto v = after(l, "Epoch Period (hh:mm:ss)"); !v.empty()) epoch = v;
        if (auto v = after(l, "Serial Number"); !v.empty()) serial = v;
        if (auto v = after(l, "Start Time"); !v.empty()) startTime = v;
        if (auto v = after(l, "Start Date"); !v.empty()) startDate = v;
        if (auto v = after(l, "Current Battery Voltage"); !v.empty())
            info.metadata["Battery Voltage"] = v.substr(0, v.find(' '));
        if (auto v = after(l, "Download Date"); !v.empty()) info.metadata["Download Date"] = v;
    }
    if (epoch != "00:00:00")
        throw Error(path, "line 5",
                    "an ActiLife count (epoch) file, not raw acceleration (epoch period " +
                        (epoch.empty() ? "missing" : epoch) + ")",
                    "export the raw data (ActiLife: Data Scoring > Export raw) to calibrate");
    const std::size_t at = first.find(" at "), hz = first.find(" Hz");
    double rate = 0;
    if (at != std::string::npos && hz != std::string::npos && hz > at) {
        std::string r = first.substr(at + 4, hz - at - 4);
        for (char& c : r)
            if (c == ',') c = '.';
        rate = std::atof(r.c_str());
    }
    if (!(rate > 0))
        throw Error(path, "line 1", "the header does not give the sample rate ('at N Hz')");

    // Start date in the declared order (M/d/yyyy or dd/MM/yyyy), which can be wrong: a
    // field above 12 cannot be a month and settles it (docs/formats.md 4).
    const std::vector<int> d = numbersIn(startDate), t = numbersIn(startTime);
    if (d.size() != 3 || t.size() < 2)
        throw Error(path, "line 3-4", "the start date or time is missing");
    const bool dayFirst = first.find("date format d") != std::string::npos ||
                          first.find("date format D") != std::string::npos;
    int month = dayFirst ? d[1] : d[0], day = dayFirst ? d[0] : d[1];
    if (month > 12 && day <= 12) std::swap(month, day);
    if (month < 1 || month > 12 || day < 1 || day > 31 || d[2] < 1900 || d[2] > 9999)
        throw Error(path, "line 4", "the start date '" + startDate + "' is not a date");
    if (t[0] > 23 || t[1] > 59 || (t.size() > 2 && t[2] > 60))
        throw Error(path, "line 3", "the start time '" + startTime + "' is not a time of day");
    ReadOptions o = options;
    o.rateHz = rate;
    info.headerRateHz = rate;
    info.rateSource = "the ActiLife header's 'at N Hz'";
    o.startS = static_cast<double>(
        daysFromCivil(d[2], static_cast<unsigned>(month), static_cast<unsigned>(day)) * 86400 +
        t[0] * 3600 + t[1] * 60 + (t.size() > 2 ? t[2] : 0));
    // ActiLife writes g; the CSV reader still checks the magnitude (raw counts look alike).
    const std::size_t by = first.find("By ");
    const std::size_t model = first.find(" ActiLife");
    info.device = by != std::string::npos && model != std::string::npos && model > by
                      ? first.substr(by + 3, model - by - 3)
                      : "ActiGraph";
    info.serial = serial;
    const std::size_t lv = first.find("ActiLife v");
    if (lv != std::string::npos)
        info.metadata["ActiLife"] = first.substr(lv + 9, first.find(' ', lv + 9) - lv - 9);
    const std::size_t fw = first.find("Firmware v");
    if (fw != std::string::npos)
        info.metadata["Firmware"] = first.substr(fw + 10, first.find(' ', fw + 10) - fw - 10);
    info.metadata["Start Date"] = formatIsoDateTime(o.startS);
    return openCsv(path, o, setup);
}

}  // namespace accelcal::readers
