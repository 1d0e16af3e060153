// SPDX-License-Identifier: GPL-3.0-or-later
#include "geneactiv_csv.h"

#include <algorithm>
#include <cstdlib>
#include <map>

#include "../text/byte_source.h"
#include "accelcal/datetime.h"
#include "accelcal/error.h"
#include "csv_reader.h"

namespace accelcal::readers {
namespace {

// The export's header is 100 lines; the data is found by its first time, within this many.
constexpr std::size_t kMostHeaderLines = 150;
// The export's columns: time, x, y, z, light (lux), button, temperature.
constexpr int kTimeColumn = 0, kFirstAxisColumn = 1, kTemperatureColumn = 6;

// "2014-05-07 13:29:50:430" before the first comma: a data row.
bool isDataRow(std::string_view line) {
    const std::size_t comma = line.find(',');
    return comma != std::string_view::npos &&
           parseDateTime(trimField(line.substr(0, comma)), DateOrder::YearMonthDay).has_value();
}

}  // namespace

bool looksLikeGeneactivCsv(std::string_view head) {
    const std::string_view first = head.substr(0, head.find('\n'));
    return first.rfind("Device Type", 0) == 0 && first.find("GENEActiv") != std::string_view::npos;
}

std::unique_ptr<SampleReader> openGeneactivCsv(const std::string& path,
                                               const ReadOptions& options) {
    const std::string head = text::peekBytes(path, 65536);
    std::map<std::string, std::string, std::less<>> header;
    std::size_t headerLines = 0, dataStart = 0;
    bool dataFound = false;
    for (std::size_t start = 0; start < head.size() && headerLines < kMostHeaderLines;) {
        const std::size_t nl = head.find('\n', start);
        if (nl == std::string::npos) break;
        const std::string_view line = std::string_view(head).substr(start, nl - start);
        if (isDataRow(line)) {
            dataFound = true;
            dataStart = start;
            break;
        }
        if (const std::size_t comma = line.find(','); comma != std::string_view::npos)
            header.emplace(trimField(line.substr(0, comma)),
                           trimField(line.substr(comma + 1), ","));
        ++headerLines;
        start = nl + 1;
    }
    if (!dataFound)
        throw Error(path, "header",
                    "a GENEActiv CSV export whose data rows (a time such as 2014-05-07 "
                    "13:29:50:430, then x, y, z) do not start within its first " +
                        std::to_string(kMostHeaderLines) + " lines",
                    "the file may be cut short; the .bin the device wrote reads directly");
    auto get = [&](std::string_view key) {
        const auto it = header.find(key);
        return it == header.end() ? std::string() : it->second;
    };
    CsvSetup setup;
    setup.skipLines = headerLines;
    RecordingInfo& info = setup.base;
    info.format = "geneactiv-csv";
    info.units = "g";
    info.device =
        "GENEActiv" + (get("Device Model").empty() ? std::string() : " " + get("Device Model"));
    info.serial = get("Device Unique Serial Code");
    const std::string zone = get("Time Zone");
    info.timeZone = zone.empty() ? "local time, zone unknown" : "local time (" + zone + ")";
    for (const char* k :
         {"Device Firmware Version", "Calibration Date", "Measurement Frequency", "Start Time",
          "Time Zone", "Device Location Code", "Application name & version"})
        if (!get(k).empty()) info.metadata[k] = get(k);
    // "100 Hz": what the header claims; the times decide the rate the reader works at.
    const double rate = std::atof(get("Measurement Frequency").c_str());
    if (rate > 0) info.headerRateHz = rate;
    if (const auto start = parseDateTime(get("Start Time"), DateOrder::YearMonthDay))
        setup.headerStartS = start->seconds;
    ReadOptions o = options;
    CsvColumns& c = o.columns;
    if (c.time < 0 && !c.noTime) c.time = kTimeColumn;
    if (c.x < 0 && c.y < 0 && c.z < 0) {
        c.x = kFirstAxisColumn;
        c.y = kFirstAxisColumn + 1;
        c.z = kFirstAxisColumn + 2;
    }
    // Temperature only when the rows have the column (epoch exports and trimmed files
    // may not); counted on the first data row.
    const std::string_view firstRow = std::string_view(head).substr(dataStart);
    const std::string_view row = firstRow.substr(0, firstRow.find('\n'));
    if (c.temperature < 0 && !c.noTemperature &&
        std::count(row.begin(), row.end(), ',') >= kTemperatureColumn)
        c.temperature = kTemperatureColumn;
    return openCsv(path, o, setup);
}

}  // namespace accelcal::readers
