// SPDX-License-Identifier: GPL-3.0-or-later
// The recording formats accelcal reads, in one table: detection by content and opening
// (readers.h), the desktop's file filter, the command line's folder scan and help, and
// the file types the package declares (packaging/accelcal-mime.xml and the desktop
// entry, which a test holds to this table) are all made from it. A new format is a
// reader in core/src/readers/ and one row in core/src/readers/formats.cpp.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "accelcal/readers.h"

namespace accelcal {

struct RecordingFormat {
    std::string name;         // as results name it: "cwa", "bin", "gt3x", "actilife-csv", "csv"
    std::string description;  // for people: "Axivity .cwa"
    /// File name endings without the dot, gzip-compressed ones included ("cwa.gz"): what
    /// folder scans look for and the file dialog offers.
    std::vector<std::string> extensions;
    /// Endings the file dialog also offers but folder scans skip (a .txt may be a CSV,
    /// but a folder's .txt files are mostly notes).
    std::vector<std::string> dialogOnlyExtensions;
    std::string mimeType;  // shared-mime-info's type: "application/x-axivity-cwa", "text/csv"
    /// True when a file's first bytes (up to 4096, decompressed) are of this format.
    /// Throws Error, naming path, for a near miss that deserves its own explanation (a
    /// gzip-compressed .gt3x, an old GENEA file).
    bool (*matches)(const std::string& path, std::string_view head);
    std::unique_ptr<SampleReader> (*open)(const std::string& path, const ReadOptions& options);
};

/// The format of a file, found by its content, whatever its name. Throws Error naming
/// the file when the content is not a known format.
const RecordingFormat& detectFormat(const std::string& path);
/// Every format, in the order detection tries them: plain CSV, which takes any text, last.
const std::vector<RecordingFormat>& recordingFormats();
/// Every format's extensions, in table order, without repeats (not the dialog-only ones).
std::vector<std::string> recordingExtensions();
/// "Axivity .cwa, GENEActiv .bin, ActiGraph .gt3x, ActiLife CSV or plain CSV": for help texts.
std::string formatDescriptions();

}  // namespace accelcal
