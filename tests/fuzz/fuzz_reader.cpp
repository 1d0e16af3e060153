// One fuzz target per reader, and one for format detection: the bytes libFuzzer makes
// are handed to the reader as a file (an anonymous in-memory one) and read to the end.
// A reader may refuse the bytes with an accelcal::Error; anything else it throws, any
// crash, hang, sanitizer report or broken invariant of what it returns is a bug.
// ACCELCAL_FUZZ_FORMAT picks the reader: csv, cwa, bin, gt3x, actilife or detect.
#include <sys/mman.h>
#include <unistd.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "accelcal/error.h"
#include "accelcal/readers.h"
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

void check(bool ok, const char* what) {
    if (ok) return;
    std::fprintf(stderr, "broken invariant: %s\n", what);
    std::abort();
}

// What every reader promises of the samples it hands out (recording.h).
void readToTheEnd(SampleReader& reader) {
    SampleChunk chunk;
    double lastTimeS = -INFINITY;
    const bool withTemperature = reader.info().hasTemperature;
    while (reader.read(chunk)) {
        check(!chunk.empty(), "read() returned true with an empty chunk");
        const std::size_t n = chunk.size();
        check(chunk.x.size() == n && chunk.y.size() == n && chunk.z.size() == n, "axes of different lengths");
        check(chunk.temperatureC.size() == (withTemperature ? n : 0), "temperature of the wrong length");
        for (std::size_t i = 0; i < n; ++i) {
            check(std::isfinite(chunk.timeS[i]), "a time that is not finite");
            check(chunk.timeS[i] >= lastTimeS, "times out of order");
            lastTimeS = chunk.timeS[i];
            check(std::isfinite(chunk.x[i]) && std::isfinite(chunk.y[i]) && std::isfinite(chunk.z[i]),
                  "an acceleration that is not finite");
        }
        const double fraction = reader.fractionRead();
        check(fraction >= 0 && fraction <= 1.000001, "fractionRead() outside 0..1");
    }
    check(chunk.empty(), "read() returned false with samples in the chunk");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    MemoryFile file(data, size);
    try {
        auto reader = open(file.path());
        readToTheEnd(*reader);
    } catch (const Error&) {
        // A clear refusal is the right answer to most of what a fuzzer makes.
    }
    return 0;
}
