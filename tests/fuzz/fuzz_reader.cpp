// SPDX-License-Identifier: GPL-3.0-or-later
// One fuzz target per reader, and one for format detection: the bytes libFuzzer makes
// are handed to the reader as a file (an anonymous in-memory one) and read to the end.
// A reader may refuse the bytes with an accelcal::Error; anything else it throws, any
// crash, hang, sanitizer report or broken invariant of what it returns is a bug.
// ACCELCAL_FUZZ_FORMAT picks the reader: csv, cwa, bin, gt3x, actilife or detect.
#include <sys/mman.h>
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "accelcal/error.h"
#include "accelcal/readers.h"
#include "reader_promises.h"
#include "readers/actilife_csv.h"
#include "readers/csv_reader.h"
#include "readers/cwa_reader.h"
#include "readers/geneactiv_reader.h"
#include "readers/gt3x_reader.h"

namespace {

using namespace accelcal;

// The input as a file with a path, without touching the disk.
class MemoryFile {
public:
    MemoryFile(const std::uint8_t* data, std::size_t size) {
        fd_ = memfd_create("accelcal-fuzz", 0);
        if (fd_ < 0) std::abort();
        for (std::size_t done = 0; done < size;) {
            const ssize_t n = ::write(fd_, data + done, size - done);
            if (n <= 0) std::abort();
            done += static_cast<std::size_t>(n);
        }
        path_ = "/proc/self/fd/" + std::to_string(fd_);
    }
    ~MemoryFile() { ::close(fd_); }
    const std::string& path() const { return path_; }

private:
    int fd_ = -1;
    std::string path_;
};

std::unique_ptr<SampleReader> open(const std::string& path) {
    ReadOptions options;
    const std::string format = ACCELCAL_FUZZ_FORMAT;
    if (format == "csv") return readers::openCsv(path, options);
    if (format == "cwa") return readers::openCwa(path, options);
    if (format == "bin") return readers::openGeneactiv(path, options);
    if (format == "gt3x") return readers::openGt3x(path, options);
    if (format == "actilife") return readers::openActilifeCsv(path, options);
    return openRecording(path, options);  // "detect": whatever the content says
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    MemoryFile file(data, size);
    try {
        auto reader = open(file.path());
        const test::ReadToTheEnd read = test::readToTheEnd(*reader);
        if (!read.broken.empty()) {
            std::fprintf(stderr, "broken invariant: %s\n", read.broken.c_str());
            std::abort();
        }
    } catch (const Error&) {
        // A clear refusal is the right answer to most of what a fuzzer makes.
    }
    return 0;
}
