// SPDX-License-Identifier: GPL-3.0-or-later
// The results folder shared by runs (a Slurm array, GNU parallel, a re-run after a
// kill): each run holds a shared lock on DIR/.accelcal-run.lock while it works; the
// first run to find no other one there removes the temporary files a killed run left
// (only names of OutputFile's own pattern, older than the lock). The summary and GGIR
// CSV are rebuilt under an exclusive lock on DIR/.accelcal-tables.lock, so two runs
// finishing together never interleave them (each rebuild reads every result anyway).
#pragma once

#include <string>
#include <vector>

namespace accelcal::cli {

class FolderLock {
public:
    enum class Kind { Run, Tables };
    /// Blocks until the lock is held. Throws Error naming the lock file when it cannot
    /// be created (a read-only folder).
    FolderLock(const std::string& dir, Kind kind);
    ~FolderLock();
    FolderLock(const FolderLock&) = delete;
    FolderLock& operator=(const FolderLock&) = delete;

    /// For a run's lock: the partial files of dead runs it removed.
    const std::vector<std::string>& removedPartials() const { return removed_; }

private:
    int fd_ = -1;
    std::vector<std::string> removed_;
};

}  // namespace accelcal::cli
