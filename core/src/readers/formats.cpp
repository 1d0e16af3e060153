// SPDX-License-Identifier: GPL-3.0-or-later
// The formats' table (formats.h), and detection by content: the first bytes say what a
// file is, whatever its name. A new device format is one reader file plus one row here.
#include "accelcal/formats.h"

#include <sched.h>

#include <algorithm>
#include <charconv>
#include <string_view>
#include <thread>

#include "../text/byte_source.h"
#include "accelcal/error.h"
#include "actilife_csv.h"
#include "csv_dialect.h"
#include "csv_reader.h"
#include "cwa_reader.h"
#include "geneactiv_csv.h"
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

bool isGt3x(const std::string& path, std::string_view head) {
    if (!startsWith(head, "PK\x03\x04")) return false;
    if (text::isGzip(path))
        throw Error(path, "", "a gzip-compressed .gt3x archive", "decompress it first (gunzip)");
    return true;
}

bool isCwa(const std::string&, std::string_view head) {
    return readers::looksLikeCwa(head);
}

bool isGeneactivBin(const std::string& path, std::string_view head) {
    const std::string kind = readers::geneactivKind(head);
    if (kind == "genea")
        throw Error(
            path, "",
            "an old Unilever GENEA file (binary, first line 'GENEA/...'), not a GENEActiv .bin",
            "this older device's format is not supported");
    return kind == "geneactiv";
}

bool isActilifeCsv(const std::string&, std::string_view head) {
    return readers::looksLikeActilifeCsv(head);
}

bool isGeneactivCsv(const std::string&, std::string_view head) {
    return readers::looksLikeGeneactivCsv(head);
}

bool isText(const std::string&, std::string_view head) {
    return looksLikeText(head.substr(0, std::min<std::size_t>(head.size(), 2048)));
}

std::unique_ptr<SampleReader> openPlainCsv(const std::string& path, const ReadOptions& options) {
    return readers::openCsv(path, options);
}

}  // namespace

const std::vector<RecordingFormat>& recordingFormats() {
    static const std::vector<RecordingFormat> formats{
        {"gt3x",
         "ActiGraph .gt3x",
         {"gt3x"},
         {},
         "application/x-actigraph-gt3x",
         isGt3x,
         readers::openGt3x},
        {"cwa",
         "Axivity .cwa",
         {"cwa", "cwa.gz"},
         {},
         "application/x-axivity-cwa",
         isCwa,
         readers::openCwa},
        {"bin",
         "GENEActiv .bin",
         {"bin"},
         {},
         "application/x-geneactiv-bin",
         isGeneactivBin,
         readers::openGeneactiv},
        {"actilife-csv",
         "ActiLife CSV",
         {"csv", "csv.gz"},
         {},
         "text/csv",
         isActilifeCsv,
         readers::openActilifeCsv},
        {"geneactiv-csv",
         "GENEActiv CSV",
         {"csv", "csv.gz"},
         {},
         "text/csv",
         isGeneactivCsv,
         readers::openGeneactivCsv},
        {"csv", "plain CSV", {"csv", "csv.gz"}, {"txt"}, "text/csv", isText, openPlainCsv},
    };
    return formats;
}

std::vector<std::string> recordingExtensions() {
    std::vector<std::string> all;
    for (const RecordingFormat& f : recordingFormats())
        for (const std::string& e : f.extensions)
            if (std::find(all.begin(), all.end(), e) == all.end()) all.push_back(e);
    return all;
}

std::string formatDescriptions() {
    std::string text;
    const std::vector<RecordingFormat>& formats = recordingFormats();
    for (std::size_t i = 0; i < formats.size(); ++i)
        text += (i == 0 ? "" : i + 1 == formats.size() ? " or " : ", ") + formats[i].description;
    return text;
}

const RecordingFormat& detectFormat(const std::string& path) {
    const std::string head = text::peekBytes(path, 4096);
    if (head.empty()) throw Error(path, "", "the file is empty");
    for (const RecordingFormat& f : recordingFormats())
        if (f.matches(path, head)) return f;
    throw Error(path, "", "not a recording accelcal knows",
                "accelcal reads " + formatDescriptions());
}

bool looksLikeRecordingFile(const std::string& path, std::string& whyNot) {
    try {
        if (detectFormat(path).name != "csv") return true;
    } catch (const Error&) {
        return true;  // not ours to judge here: its run says what is wrong
    }
    const std::string head = text::peekBytes(path, 4096);
    std::string_view first(head);
    while (!first.empty() && (first.front() == '\n' || first.front() == '\r'))
        first.remove_prefix(1);
    first = first.substr(0, first.find_first_of("\r\n"));
    for (const char delimiter : {',', ';', '\t'}) {
        const std::vector<std::string_view> fields = readers::splitFields(first, delimiter);
        if (fields.size() < 3) continue;
        int axes = 0, numbers = 0;
        for (const std::string_view f : fields) {
            const readers::ColumnMeaning m = readers::classifyColumnName(f);
            axes += m == readers::ColumnMeaning::X || m == readers::ColumnMeaning::Y ||
                    m == readers::ColumnMeaning::Z;
            double v;
            numbers += std::from_chars(f.data(), f.data() + f.size(), v).ec == std::errc();
        }
        if (axes > 0 || numbers >= 3) return true;
    }
    whyNot =
        "its first line names no x, y or z column and holds fewer than three numbers: not a "
        "recording";
    return false;
}

std::string firstBytes(const std::string& path, std::size_t count) {
    return text::peekBytes(path, count);
}

int readThreads(const ReadOptions& options) {
    return readThreads(options.threads);
}

int readThreads(int threads) {
    if (threads > 0) return threads;
    // The cores this process may run on: a cluster job given 2 of a node's 64 gets 2
    // (Slurm and cgroups set the affinity), where hardware_concurrency() would say 64.
    cpu_set_t allowed;
    if (sched_getaffinity(0, sizeof allowed, &allowed) == 0 && CPU_COUNT(&allowed) > 0)
        return CPU_COUNT(&allowed);
    return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

std::unique_ptr<SampleReader> openRecording(const std::string& path, const ReadOptions& options) {
    return detectFormat(path).open(path, options);
}

}  // namespace accelcal
