// SPDX-License-Identifier: GPL-3.0-or-later
// Format detection by content: the first bytes say what a file is, whatever its name.
// A new device format is one reader file plus one line here.
#include <algorithm>
#include <charconv>
#include <string_view>

#include "../text/byte_source.h"
#include "accelcal/error.h"
#include "accelcal/readers.h"
#include "actilife_csv.h"
#include "csv_dialect.h"
#include "csv_reader.h"
#include "cwa_reader.h"
#include "geneactiv_reader.h"
#include "gt3x_reader.h"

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
    if (startsWith(h, "PK\x03\x04")) {
        if (text::isGzip(path))
            throw Error(path, "", "a gzip-compressed .gt3x archive", "decompress it first (gunzip)");
        return "gt3x";
    }
    if (readers::looksLikeCwa(h)) return "cwa";
    const std::string genea = readers::geneactivKind(h);
    if (genea == "geneactiv") return "bin";
    if (genea == "genea")
        throw Error(path, "", "an old Unilever GENEA file (binary, first line 'GENEA/...'), not a GENEActiv .bin",
                    "this older device's format is not supported");
    if (readers::looksLikeActilifeCsv(h)) return "actilife-csv";
    if (looksLikeText(h.substr(0, std::min<std::size_t>(h.size(), 2048)))) return "csv";
    throw Error(path, "", "not a recording accelcal knows",
                "accelcal reads plain CSV (time, x, y, z)");
}

bool looksLikeRecordingFile(const std::string& path, std::string& whyNot) {
    try {
        if (detectFormat(path) != "csv") return true;
    } catch (const Error&) {
        return true;  // not ours to judge here: its run says what is wrong
    }
    const std::string head = text::peekBytes(path, 4096);
    std::string_view first(head);
    while (!first.empty() && (first.front() == '\n' || first.front() == '\r')) first.remove_prefix(1);
    first = first.substr(0, first.find_first_of("\r\n"));
    for (const char delimiter : {',', ';', '\t'}) {
        const std::vector<std::string_view> fields = readers::splitFields(first, delimiter);
        if (fields.size() < 3) continue;
        int axes = 0, numbers = 0;
        for (const std::string_view f : fields) {
            const readers::ColumnMeaning m = readers::classifyColumnName(f);
            axes += m == readers::ColumnMeaning::X || m == readers::ColumnMeaning::Y || m == readers::ColumnMeaning::Z;
            double v;
            numbers += std::from_chars(f.data(), f.data() + f.size(), v).ec == std::errc();
        }
        if (axes > 0 || numbers >= 3) return true;
    }
    whyNot = "its first line names no x, y or z column and holds fewer than three numbers: not a recording";
    return false;
}

std::string firstBytes(const std::string& path, std::size_t count) { return text::peekBytes(path, count); }

std::unique_ptr<SampleReader> openRecording(const std::string& path, const ReadOptions& options) {
    const std::string format = detectFormat(path);
    if (format == "csv") return readers::openCsv(path, options);
    if (format == "cwa") return readers::openCwa(path, options);
    if (format == "bin") return readers::openGeneactiv(path, options);
    if (format == "gt3x") return readers::openGt3x(path, options);
    if (format == "actilife-csv") return readers::openActilifeCsv(path, options);
    throw Error(path, "", "no reader for format " + format);
}

}  // namespace accelcal
