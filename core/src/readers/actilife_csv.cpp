// SPDX-License-Identifier: GPL-3.0-or-later
#include "actilife_csv.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <vector>

#include "../text/byte_source.h"
#include "accelcal/datetime.h"
#include "accelcal/error.h"
#include "csv_reader.h"

namespace accelcal::readers {
namespace {

// ActiLife writes 10 lines before the table; other exporters of its layout add lines
// (gt3x2csv: "Idle Sleep Mode:", "Sample Rate:"), so the end is found, within this many.
constexpr std::size_t kMostHeaderLines = 40;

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

// "date format M/d/yyyy" -> month first; "dd/MM/yyyy" -> day first; "yyyy-MM-dd" -> year
// first; nullopt when line 1 declares none.
std::optional<DateOrder> declaredDateOrder(const std::string& first) {
    const std::size_t at = first.find("date format ");
    if (at == std::string::npos || at + 12 >= first.size()) return std::nullopt;
    switch (first[at + 12]) {
        case 'M':
        case 'm':
            return DateOrder::MonthDayYear;
        case 'd':
        case 'D':
            return DateOrder::DayMonthYear;
        case 'y':
        case 'Y':
            return DateOrder::YearMonthDay;
        default:
            return std::nullopt;
    }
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
    bool tableFound = false;
    for (std::size_t start = 0; start < head.size() && lines.size() < kMostHeaderLines;) {
        const std::size_t nl = head.find('\n', start);
        if (nl == std::string::npos) break;
        // Excel round trips leave trailing delimiters on header lines.
        std::string line(trimField(std::string_view(head).substr(start, nl - start), ",;"));
        if (!lines.empty() && isTableLine(line)) {
            tableFound = true;
            break;
        }
        lines.push_back(std::move(line));
        start = nl + 1;
    }
    if (!tableFound)
        throw Error(path, "header",
                    "the ActiLife header has no end: no line of 3 or more columns (the column "
                    "names or the first samples) within its first " +
                        std::to_string(std::min(lines.size() + 1, kMostHeaderLines)) + " lines",
                    "the file may be cut short, or not an ActiLife raw export");
    const std::string& first = lines[0];
    CsvSetup setup;
    setup.skipLines = lines.size();
    setup.dropZeroRows = true;
    RecordingInfo& info = setup.base;
    info.format = "actilife-csv";
    info.units = "g";
    info.timeZone = "local time, zone unknown";
    info.timeFormat = TimeFormat::Generated;
    info.timeDecimals = 3;

    std::string epoch, serial, startTime, startDate, sampleRate;
    for (const std::string& l : lines) {
        if (auto v = after(l, "Epoch Period (hh:mm:ss)"); !v.empty()) epoch = v;
        if (auto v = after(l, "Serial Number"); !v.empty()) serial = v;
        if (auto v = after(l, "Start Time"); !v.empty()) startTime = v;
        if (auto v = after(l, "Start Date"); !v.empty()) startDate = v;
        if (auto v = after(l, "Current Battery Voltage"); !v.empty())
            info.metadata["Battery Voltage"] = v.substr(0, v.find(' '));
        if (auto v = after(l, "Download Date"); !v.empty()) info.metadata["Download Date"] = v;
        if (auto v = after(l, "Idle Sleep Mode"); !v.empty()) info.metadata["Idle Sleep Mode"] = v;
        if (auto v = after(l, "Sample Rate"); !v.empty()) sampleRate = v;
    }
    if (epoch != "00:00:00")
        throw Error(path, "header",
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
    if (!sampleRate.empty()) {  // gt3x2csv's own line: it must say the same
        const double stated = std::atof(sampleRate.c_str());
        if (!(std::fabs(stated - rate) <= 1e-3 * rate))
            throw Error(path, "header",
                        "line 1 says " + first.substr(at + 4, hz - at + 3 - 4) +
                            " and the 'Sample Rate' line says " + sampleRate,
                        "check which program wrote the header");
    }

    // Start date in the declared order (M/d/yyyy, dd/MM/yyyy, yyyy-MM-dd), which can be
    // wrong: a field above 12 cannot be a month and settles it (docs/formats.md 4). The
    // order settled here is the one the Timestamp column, if any, is read in.
    const std::vector<int> d = numbersIn(startDate), t = numbersIn(startTime);
    if (d.size() != 3 || t.size() < 2)
        throw Error(path, "header", "the start date or time is missing");
    const std::optional<DateOrder> declared = declaredDateOrder(first);
    const bool yearFirst = declared == DateOrder::YearMonthDay || d[0] > 31;
    const bool dayFirst = declared == DateOrder::DayMonthYear;
    int year = yearFirst ? d[0] : d[2];
    int month = yearFirst ? d[1] : (dayFirst ? d[1] : d[0]);
    int day = yearFirst ? d[2] : (dayFirst ? d[0] : d[1]);
    DateOrder settled = yearFirst  ? DateOrder::YearMonthDay
                        : dayFirst ? DateOrder::DayMonthYear
                                   : DateOrder::MonthDayYear;
    if (!yearFirst && month > 12 && day <= 12) {
        std::swap(month, day);
        settled = dayFirst ? DateOrder::MonthDayYear : DateOrder::DayMonthYear;
        info.notes.push_back(
            std::string("The header declares dates as ") +
            dateOrderName(dayFirst ? DateOrder::DayMonthYear : DateOrder::MonthDayYear) +
            ", but its start date '" + startDate + "' is " + dateOrderName(settled) + ": read as " +
            dateOrderName(settled) + ".");
    }
    if (month < 1 || month > 12 || day < 1 || day > 31 || year < 1900 || year > 9999)
        throw Error(path, "header", "the start date '" + startDate + "' is not a date");
    setup.hints.declaredDateOrder = settled;
    setup.hints.declaredBy = "the ActiLife header";
    setup.hints.axisNumberNames = true;
    if (t[0] > 23 || t[1] > 59 || (t.size() > 2 && t[2] > 60))
        throw Error(path, "header", "the start time '" + startTime + "' is not a time of day");
    ReadOptions o = options;
    o.rateHz = rate;
    info.headerRateHz = rate;
    info.rateSource = "the ActiLife header's 'at N Hz'";
    o.startS = static_cast<double>(
        daysFromCivil(year, static_cast<unsigned>(month), static_cast<unsigned>(day)) * 86400 +
        t[0] * 3600 + t[1] * 60 + (t.size() > 2 ? t[2] : 0));
    setup.headerStartS = o.startS;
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
