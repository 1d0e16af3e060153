// SPDX-License-Identifier: GPL-3.0-or-later
// The recordings a batch runs on, from what the user typed: files, folders (their
// recordings, by extension), glob patterns the shell left alone, and list files (one
// path per line, for GNU parallel or a Slurm array to split a study between machines).
#pragma once

#include <string>
#include <vector>

namespace accelcal::cli {

struct InputOptions {
    bool recursive = false;  // folders: descend into subfolders
};

/// Paths in the order given (folders and patterns sorted within; of their files, those
/// that look like recordings). A path that names nothing is kept as it is, so that its
/// run fails with a message naming it.
/// Throws UsageError when a list file cannot be read.
std::vector<std::string> expandInputs(const std::vector<std::string>& arguments, const std::vector<std::string>& listFiles,
                                      const InputOptions& options = {});

/// True for names accelcal reads: .csv, .cwa, .bin, .gt3x (any case, optionally .gz),
/// but not the CSV files accelcal writes itself (corrected recordings, summaries).
bool looksLikeRecording(const std::string& fileName);

}  // namespace accelcal::cli
