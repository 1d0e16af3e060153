// SPDX-License-Identifier: GPL-3.0-or-later
// The recordings a batch runs on, from what the user typed: files, folders (their
// recordings, by extension), glob patterns the shell left alone, and list files (one
// path per line, for GNU parallel or a Slurm array to split a study between machines).
// A file named on its own is always run; of a folder's or a pattern's files, those with
// a recording's extension, and of its CSV files those whose first lines look like a
// recording (a participant sheet beside the recordings is listed as skipped).
#pragma once

#include <string>
#include <vector>

#include "accelcal/formats.h"

namespace accelcal::cli {

struct InputOptions {
    bool recursive = false;  // folders: descend into subfolders
    /// Extensions taken from folders and patterns (any case; ".gz" of any of them too).
    std::vector<std::string> extensions = recordingExtensions();
};

struct SkippedInput {
    std::string path, why;
};

struct Inputs {
    std::vector<std::string> recordings;  // in the order given (sorted within a folder)
    std::vector<SkippedInput> skipped;    // a folder's files that are not recordings
};

/// A path that names nothing is kept as it is, so that its run fails with a message
/// naming it. Throws UsageError when a list file cannot be read.
Inputs expandInputs(const std::vector<std::string>& arguments,
                    const std::vector<std::string>& listFiles, const InputOptions& options = {});

/// "cwa,bin,csv.gz" as {"cwa", "bin", "csv.gz"}; throws UsageError for an empty item.
std::vector<std::string> parseExtensions(const std::string& list);

}  // namespace accelcal::cli
