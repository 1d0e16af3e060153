// SPDX-License-Identifier: GPL-3.0-or-later
#include "out_folder.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>

#include "accelcal/error.h"
#include "accelcal/output_file.h"

namespace accelcal::cli {

namespace fs = std::filesystem;

namespace {

int lockOnce(int fd, int operation) {
    int rc;
    while ((rc = ::flock(fd, operation)) != 0 && errno == EINTR) {
    }
    return rc;
}

// No other run holds the folder: every partial file of ours older than now is a dead
// run's (SIGKILL, a power cut); newer ones may be another program's write in progress.
std::vector<std::string> removeDeadPartials(const fs::path& dir) {
    std::vector<std::string> removed;
    const auto lockTime = fs::file_time_type::clock::now();
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
        const std::string name = it->path().filename().string();
        std::error_code e2;
        if (!isPartialFileName(name) || !it->is_regular_file(e2)) continue;
        if (it->last_write_time(e2) >= lockTime || e2) continue;
        if (fs::remove(it->path(), e2)) removed.push_back(it->path().string());
    }
    return removed;
}

}  // namespace

FolderLock::FolderLock(const std::string& dir, Kind kind) {
    const fs::path path =
        fs::path(dir) / (kind == Kind::Run ? ".accelcal-run.lock" : ".accelcal-tables.lock");
    fd_ = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, newFileMode());
    if (fd_ < 0)
        throw Error(path.string(), "",
                    std::string("cannot create the lock file: ") + std::strerror(errno),
                    "the --out folder must be writable");
    if (kind == Kind::Tables) {
        lockOnce(fd_, LOCK_EX);
        return;
    }
    if (lockOnce(fd_, LOCK_EX | LOCK_NB) == 0) {
        removed_ = removeDeadPartials(dir);
        lockOnce(fd_, LOCK_SH);  // converting lets other runs in now
    } else {
        lockOnce(fd_, LOCK_SH);  // another run is at work: its partial files are live
    }
}

FolderLock::~FolderLock() {
    if (fd_ >= 0) ::close(fd_);  // closing releases the lock
}

}  // namespace accelcal::cli
