// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/exclusions.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>

#include "accelcal/coefficient_files.h"
#include "accelcal/datetime.h"
#include "accelcal/error.h"
#include "text/csv_fields.h"

namespace accelcal {
namespace {

std::string trimmed(std::string s) {
    const auto notSpace = [](unsigned char c) { return !std::isspace(c); };
    s.erase(s.begin(), std::find_if(s.begin(), s.end(), notSpace));
    s.erase(std::find_if(s.rbegin(), s.rend(), notSpace).base(), s.end());
    return s;
}

// ISO-8601 on the recording's clock, or Unix seconds.
bool timeOf(const std::string& text, double& seconds) {
    if (const auto parsed = parseIsoDateTime(text)) {
        seconds = parsed->seconds;
        return true;
    }
    char* end = nullptr;
    seconds = std::strtod(text.c_str(), &end);
    return !text.empty() && end && *end == '\0' && std::isfinite(seconds);
}

}  // namespace

bool touchesExclusion(const std::vector<Exclusion>& exclusions, double startS, double endS) {
    for (const Exclusion& e : exclusions)
        if (startS < e.endS && endS > e.startS) return true;
    return false;
}

std::vector<Exclusion> readExclusions(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) throw Error(path, "", "cannot open the exclusion list");
    std::vector<Exclusion> out;
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        const std::size_t hash = line.find('#');
        if (hash != std::string::npos) line.resize(hash);
        line = trimmed(line);
        if (line.empty()) continue;
        const std::vector<std::string> fields = splitCsvLine(line);
        if (number == 1 && trimmed(fields[0]) == "start") continue;  // the header
        const std::string where = "line " + std::to_string(number);
        Exclusion e;
        if (fields.size() < 2 || !timeOf(trimmed(fields[0]), e.startS) ||
            !timeOf(trimmed(fields[1]), e.endS))
            throw Error(
                path, where,
                "not 'start,end[,reason]' with times as ISO-8601 or Unix seconds: '" + line + "'");
        if (!(e.endS > e.startS)) throw Error(path, where, "the stretch ends before it starts");
        if (fields.size() > 2) e.reason = trimmed(fields[2]);
        out.push_back(e);
    }
    return out;
}

std::string exclusionsText(const std::vector<Exclusion>& exclusions) {
    std::string text = "start,end,reason\n";
    for (const Exclusion& e : exclusions)
        text += formatIsoDateTime(e.startS, 3) + "," + formatIsoDateTime(e.endS, 3) + "," +
                csvField(e.reason) + "\n";
    return text;
}

}  // namespace accelcal
