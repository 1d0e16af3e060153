// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/personal_metadata.h"

#include <algorithm>
#include <array>
#include <cctype>
#include <string_view>

namespace accelcal {
namespace {

std::string lower(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
    return s;
}

}  // namespace

bool isPersonalMetadata(const std::string& key) {
    const std::string k = lower(key);
    // The header names of .gt3x info.txt and GENEActiv .bin (FORMATS.md).
    static constexpr std::array<std::string_view, 12> kNamed = {
        "subject name", "sex",       "height",          "mass",          "weight", "age",
        "race",         "dominance", "handedness code", "date of birth", "dob",    "subject notes"};
    if (std::find(kNamed.begin(), kNamed.end(), k) != kNamed.end()) return true;
    // An Axivity annotation: the whole text, and OmGui's subject fields in it.
    if (k == "annotation") return true;
    static constexpr std::array<std::string_view, 8> kAnnotation = {"_so", "_sn", "_se",  "_h",
                                                                    "_w",  "_ha", "_dob", "_n"};
    const std::string prefix = "annotation ";
    if (k.rfind(prefix, 0) == 0) {
        const std::string field = k.substr(prefix.size());
        return std::find(kAnnotation.begin(), kAnnotation.end(), field) != kAnnotation.end();
    }
    return false;
}

std::map<std::string, std::string> metadataToWrite(
    const std::map<std::string, std::string>& metadata, bool keepPersonal) {
    if (keepPersonal) return metadata;
    std::map<std::string, std::string> out;
    for (const auto& [key, value] : metadata)
        if (!isPersonalMetadata(key)) out.emplace(key, value);
    return out;
}

}  // namespace accelcal
