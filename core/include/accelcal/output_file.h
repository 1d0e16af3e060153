// SPDX-License-Identifier: GPL-3.0-or-later
// Every file accelcal writes goes through OutputFile: it is written under a temporary
// name in the destination folder and renamed only by commit(), so a failed or
// cancelled write never leaves a partial file, and an existing file is replaced whole.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

namespace accelcal {

class OutputFile {
public:
    /// Opens a temporary file beside path; gzip-compressed when gzip is true (always
    /// written behind the caller, gzipThreads members compressed at once).
    /// Throws Error naming path when the folder is not writable.
    explicit OutputFile(std::string path, bool gzip = false, int gzipThreads = 1);
    ~OutputFile();  // removes the temporary file unless committed
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    /// Throws Error (with the path and the system's reason, e.g. disk full), here or,
    /// for text written behind, at a later write or commit().
    void write(std::string_view bytes);
    /// Takes the text whole and writes it behind the caller, on a thread of its own, in
    /// the order handed over (for the exports, which format the next stretch meanwhile).
    void handOver(std::string&& text);
    /// An empty string with the capacity of a text written behind already, to fill and
    /// hand back with handOver() (memory a big export touches once).
    std::string takeBuffer();
    /// Overwrites the first bytes written with these (as many), for a header whose
    /// content is known only at the end (a .npy's shape). Not for a gzip file.
    void overwriteStart(std::string_view bytes);
    /// Flushes, syncs and renames to the final path. Throws Error on failure.
    void commit();
    const std::string& path() const { return path_; }
    /// The temporary file, for a library that writes a file by name itself (HDF5): it
    /// must have closed it before commit(), which syncs and renames what it wrote.
    const std::string& temporaryPath() const { return tempPath_; }

    static bool wantsGzip(std::string_view path);  // name ends in ".gz"

private:
    void writeRaw(const char* data, std::size_t size);
    void startWriteback();                 // asks the kernel to write what is finished to disk now
    void enqueue(std::string&& text);      // to the thread behind, once there is room
    void writeBehind();                    // that thread
    void put(std::string_view text);       // written (compressed first in gzip) on it
    void compressMembers(bool finishing);  // gzip: the whole members of the text put
    void stopBehind(bool abandon);         // it writes what was handed over, or drops it
    std::string path_, tempPath_;
    int fd_ = -1;
    int partialSlot_ = -1;  // in the table removePartialFilesNow() empties
    bool committed_ = false;
    std::uint64_t written_ = 0;        // bytes written to the file so far
    std::uint64_t writebackFrom_ = 0;  // where the next stretch handed to the disk starts
    struct Deflater;
    std::unique_ptr<Deflater> deflater_;
    struct Behind;
    std::unique_ptr<Behind> behind_;  // started by the first text written behind
};

/// Removes every temporary file of an OutputFile still being written, at once. Only
/// async-signal-safe calls: for a second Ctrl-C or SIGTERM that cannot wait for the
/// writers to unwind.
void removePartialFilesNow() noexcept;

/// The permissions a new file gets: 0666 less the process's umask (a temporary file is
/// created 0600 and opened up to this when it is committed).
unsigned newFileMode();

/// "NAME.partial-XXXXXX": the temporary name of an OutputFile for NAME (for cleaning up
/// after a run that was killed).
bool isPartialFileName(const std::string& fileName);

/// Writes text to path through an OutputFile.
void writeFileAtomically(const std::string& path, std::string_view text);

}  // namespace accelcal
