// Format detection by content: the first bytes say what a file is, whatever its name.
// A new device format is one reader file plus one line here.
#include <algorithm>
#include <string_view>

#include "../text/byte_source.h"
#include "accelcal/error.h"
#include "accelcal/readers.h"
#include "csv_reader.h"

namespace accelcal {
namespace {

bool startsWith(std::string_view s, std::string_view prefix) {
    return s.size() >= prefix.size() && s.substr(0, prefix.size()) == prefix;
}

bool looksLikeText(std::string_view s) {
    if (s.empty()) return false;
    for (unsigned char c : s)
        if (c == 0 || (c < 0x20 && c != '\n' && c != '\r' && c != '\t')) return false;
    return true;
}

}  // namespace

std::string detectFormat(const std::string& path) {
    const std::string head = text::peekBytes(path, 4096);
    if (head.empty()) throw Error(path, "", "the file is empty");
    std::string_view h(head);
    if (startsWith(h, "PK\x03\x04"))
        throw Error(path, "", "a zip archive (ActiGraph .gt3x?): this format is not read yet");
    if (h.size() >= 4 && startsWith(h, "MD") && static_cast<unsigned char>(h[2]) == 0xFC &&
        h[3] == 0x03)
        throw Error(path, "", "an Axivity .cwa recording: this format is not read yet");
    if (startsWith(h, "Device Identity"))
        throw Error(path, "", "a GENEActiv .bin recording: this format is not read yet");
    if (h.find("Data File Created By ActiGraph") != std::string_view::npos ||
        h.find("Data Table File Created By Actigraph") != std::string_view::npos)
        throw Error(path, "", "an ActiLife CSV export: this format is not read yet");
    if (looksLikeText(h.substr(0, std::min<std::size_t>(h.size(), 2048)))) return "csv";
    throw Error(path, "", "not a recording accelcal knows",
                "accelcal reads plain CSV (time, x, y, z)");
}

std::unique_ptr<SampleReader> openRecording(const std::string& path, const ReadOptions& options) {
    const std::string format = detectFormat(path);
    if (format == "csv") return readers::openCsv(path, options);
    throw Error(path, "", "no reader for format " + format);
}

}  // namespace accelcal
