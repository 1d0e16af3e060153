// SPDX-License-Identifier: GPL-3.0-or-later
#include "text/csv_fields.h"

namespace accelcal {

std::vector<std::string> splitCsvLine(const std::string& line, char separator) {
    std::vector<std::string> fields;
    std::string field;
    bool inQuotes = false;
    bool atFieldStart = true;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (inQuotes) {
            if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
                field += '"';
                ++i;
            } else if (c == '"') {
                inQuotes = false;
            } else {
                field += c;
            }
        } else if (c == '"' && atFieldStart) {
            inQuotes = true;  // a quote opens a field only at its start; elsewhere it is text
        } else if (c == separator) {
            fields.push_back(field);
            field.clear();
            atFieldStart = true;
            continue;
        } else {
            field += c;
        }
        atFieldStart = false;
    }
    fields.push_back(field);
    return fields;
}

std::string quotedCsvField(const std::string& text) {
    std::string out = "\"";
    for (char c : text)
        out += c == '"' ? std::string("\"\"") : std::string(1, c);
    return out + "\"";
}

std::string csvField(const std::string& text) {
    return text.find_first_of(",\"\n\r") == std::string::npos ? text : quotedCsvField(text);
}

}  // namespace accelcal
