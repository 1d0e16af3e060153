// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/findings.h"

#include <algorithm>
#include <cstdarg>
#include <cstdio>

namespace accelcal {

const char* findingKindName(FindingKind kind) {
    switch (kind) {
        case FindingKind::Verdict:
            return "verdict";
        case FindingKind::Refusal:
            return "refusal";
        case FindingKind::Warning:
            return "warning";
        case FindingKind::Note:
            return "note";
    }
    return "note";
}

Finding makeFinding(std::string_view code, FindingKind kind, const char* format, ...) {
    char buf[768];
    va_list args;
    va_start(args, format);
    std::vsnprintf(buf, sizeof buf, format, args);
    va_end(args);
    return Finding{std::string(code), kind, buf};
}

std::vector<std::string> sentencesOf(const std::vector<Finding>& findings) {
    std::vector<std::string> out;
    out.reserve(findings.size());
    for (const Finding& f : findings)
        out.push_back(f.sentence);
    return out;
}

bool hasFinding(const std::vector<Finding>& findings, std::string_view code) {
    return std::any_of(findings.begin(), findings.end(),
                       [&](const Finding& f) { return f.code == code; });
}

}  // namespace accelcal
