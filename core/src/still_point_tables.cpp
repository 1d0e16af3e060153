// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/still_point_tables.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>

#include "accelcal/coefficient_files.h"
#include "accelcal/datetime.h"
#include "accelcal/error.h"
#include "text/csv_fields.h"
#include "text/number_format.h"

namespace accelcal {
namespace {

constexpr const char* kHeader =
    "recording,serial,recording_hours,start_s,start_time,mean_x_g,mean_y_g,mean_z_g,sd_x_g,sd_y_g,"
    "sd_z_g,"
    "temperature_c,used";

std::string number(double v, const char* format = "%.10g") {
    if (!std::isfinite(v)) return "";
    char buf[48];
    std::snprintf(buf, sizeof buf, format, v);
    return buf;
}

double parsed(const std::string& s, const std::string& path, std::size_t line) {
    const std::optional<double> v = text::parseWholeNumber(s);
    if (!v || !std::isfinite(*v))
        throw Error(path, "line " + std::to_string(line), "'" + s + "' is not a number");
    return *v;
}

}  // namespace

std::string stillPointTableCsv(const FileCalibration& f) {
    std::string csv = std::string(kHeader) + "\n";
    const std::string recording = csvField(std::filesystem::path(f.info.path).filename().string());
    const std::string serial = csvField(f.info.serial);
    const std::string hours = number(f.still.completeHours(), "%.4f");
    std::size_t next = 0;  // f.still.windows is in window order
    for (std::size_t i = 0; i < f.features.windows.size(); ++i) {
        const Window& w = f.features.windows[i];
        const bool used = next < f.still.windows.size() && f.still.windows[next] == i;
        if (used) ++next;
        if (!used && !isStill(w, f.options.stillness)) continue;
        csv += recording + ',' + serial + ',' + hours + ',' + number(w.startS, "%.3f") + ',' +
               formatIsoDateTime(w.startS, 3);
        for (double v : w.meanG)
            csv += ',' + number(v);
        for (double v : w.sdG)
            csv += ',' + number(v);
        csv += ',' + number(w.meanTemperatureC, "%.4f") + ',' + (used ? "1" : "0") + '\n';
    }
    return csv;
}

StillPointTable readStillPointTable(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path, "", "cannot open the file");
    std::string line;
    std::getline(in, line);
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line != kHeader)
        throw Error(
            path, "line 1",
            "not an accelcal still-point table (its header is not " + std::string(kHeader) + ")",
            "write one with accelcal-cli calibrate --still-points");
    StillPointTable t;
    t.path = path;
    std::vector<double> temperatures;
    bool everyTemperature = true;
    for (std::size_t n = 2; std::getline(in, line); ++n) {
        if (!line.empty() && line.back() == '\r') line.pop_back();
        if (line.empty()) continue;
        const std::vector<std::string> f = splitCsvLine(line);
        if (f.size() != 13) throw Error(path, "line " + std::to_string(n), "13 fields expected");
        if (t.recording.empty()) {
            t.recording = f[0];
            t.serial = f[1];
            t.recordingHours = parsed(f[2], path, n);
        } else if (f[0] != t.recording || f[1] != t.serial) {
            throw Error(path, "line " + std::to_string(n), "rows of two recordings in one table",
                        "give each recording's table on its own");
        }
        if (f[12] != "1") continue;
        t.points.meanG.push_back(
            {parsed(f[5], path, n), parsed(f[6], path, n), parsed(f[7], path, n)});
        everyTemperature = everyTemperature && !f[11].empty();
        temperatures.push_back(f[11].empty() ? std::nan("") : parsed(f[11], path, n));
    }
    if (t.points.size() == 0) throw Error(path, "", "the table has no used still windows");
    if (everyTemperature) t.points.temperatureC = std::move(temperatures);
    t.points.completeHours = t.recordingHours;
    return t;
}

StillPoints poolStillPoints(const StillPoints& own, const std::string& ownSerial,
                            const std::vector<StillPointTable>& tables, bool anyDevice,
                            std::vector<Finding>& findings) {
    StillPoints pooled = own;
    std::size_t added = 0;
    std::set<std::string> unchecked;
    for (const StillPointTable& t : tables) {
        if (t.serial.empty() || ownSerial.empty()) {
            unchecked.insert(t.recording);
        } else if (t.serial != ownSerial) {
            if (!anyDevice)
                throw Error(t.path, "",
                            "its still windows are of device serial '" + t.serial +
                                "', this recording's is '" + ownSerial + "'",
                            "pool the tables of one device (--any-device pools them anyway)");
            findings.push_back(
                makeFinding(finding::kOtherDeviceAllowed, FindingKind::Warning,
                            "The still windows of %s are of another device (serial '%s'), pooled "
                            "anyway (--any-device).",
                            t.recording.c_str(), t.serial.c_str()));
        }
        pooled.meanG.insert(pooled.meanG.end(), t.points.meanG.begin(), t.points.meanG.end());
        if (t.points.hasTemperature())
            pooled.temperatureC.insert(pooled.temperatureC.end(), t.points.temperatureC.begin(),
                                       t.points.temperatureC.end());
        pooled.completeHours += t.recordingHours;
        added += t.points.size();
    }
    // A temperature for every point, or none: a recording or a table without them
    // leaves the counts unequal.
    if (pooled.temperatureC.size() != pooled.meanG.size()) {
        if (!pooled.temperatureC.empty())
            findings.push_back(
                makeFinding(finding::kTemperatureMissing, FindingKind::Note,
                            "Temperature terms were not fitted: not every pooled recording has "
                            "temperatures."));
        pooled.temperatureC.clear();
    }
    for (const std::string& name : unchecked)
        findings.push_back(makeFinding(
            finding::kDeviceNotChecked, FindingKind::Warning,
            "Whether the still windows of %s are of this device was not checked: a serial "
            "is not known.",
            name.c_str()));
    findings.push_back(makeFinding(
        finding::kPooled, FindingKind::Note,
        "Fitted on %zu still windows of this recording and %zu of %zu other recording%s "
        "pooled with it.",
        own.size(), added, tables.size(), tables.size() == 1 ? "" : "s"));
    return pooled;
}

}  // namespace accelcal
