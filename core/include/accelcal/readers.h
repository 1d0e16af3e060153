// SPDX-License-Identifier: GPL-3.0-or-later
// Opening a recording: the format is found from the file's content, not its name
// (formats.h), and the matching reader is returned. One reader per format lives in
// core/src/readers/.
#pragma once

#include <memory>
#include <string>

#include "accelcal/recording.h"

namespace accelcal {

enum class Units {
    Auto,  // from the median vector magnitude (about 1 in g, 9.8 in m/s²)
    G,
    MetersPerSecondSquared,
    Milligravity,  // mg (GGIR's rmc.unit.acc = "mg"): never found by itself, since 1000 is
                   // also what raw counts of some sensors read
};

/// Column positions for plain CSV, 0-based; -1 means "find it" (by header name, or by
/// the usual order time, x, y, z when there is no header).
struct CsvColumns {
    int time = -1, x = -1, y = -1, z = -1, temperature = -1;
    bool noTime = false;         // the file has no time column: times come from rateHz
    bool noTemperature = false;  // ignore a temperature column
};

struct ReadOptions {
    Units units = Units::Auto;
    CsvColumns columns;
    char delimiter = 0;  // 0: detect among ',', ';' and tab
    double rateHz = 0;   // only for files without times
    double startS = 0;   // start time for files without times (Unix seconds)
    /// ActiGraph .gt3x: repeat the last sample over seconds without records between two
    /// records (idle sleep above all), as ActiLife does, so the samples equal ActiLife's
    /// export; flat windows are never taken as still. False leaves gaps.
    bool fillIdleSleep = true;
    /// Threads a reader may use; 0 is one per core. With 2 or more, CSV parses each
    /// block in that many pieces at once and .cwa decodes its next chunks while the
    /// caller works on the last; .gt3x and .bin decode on one (they gained nothing).
    /// Results are the same for every count.
    int threads = 0;
};

/// The threads a read with these options uses (0 resolved to the cores), at least 1.
int readThreads(const ReadOptions& options);
/// The same for a count asked for (0: one per core this process may use).
int readThreads(int threads);

/// For the files of a folder: false, with the reason, when a text file's first lines are
/// plainly not a recording (a participant sheet: no column named x, y or z, and fewer
/// than three numbers on the first line). True for every other file, broken recordings
/// included, so that their run fails with its own message.
bool looksLikeRecordingFile(const std::string& path, std::string& whyNot);

/// The first count bytes of a file as the readers see them (decompressed when gzip):
/// for a preview of a text file.
std::string firstBytes(const std::string& path, std::size_t count);

/// Opens path read-only with the reader its content calls for. Throws Error when the
/// file cannot be read or is not a recording accelcal understands.
std::unique_ptr<SampleReader> openRecording(const std::string& path,
                                            const ReadOptions& options = {});

}  // namespace accelcal
