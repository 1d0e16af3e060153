// SPDX-License-Identifier: GPL-3.0-or-later
// Benchmarks of the device readers: they print figures, they assert nothing about time.
//
//   accelcal-bench-readers [--quick] [--work DIR] [--only decode|faults]
//
// For each format, a simulated week at 100 Hz (a day for .bin, whose text is 13 bytes
// a sample) is written once in DIR; then decoding alone and decoding + window features
// are timed, in samples per second on one core; then accelcal-cli calibrates the .cwa
// week end to end (wall time, peak memory); and the peak memory of the .gt3x faults
// that once took gigabytes (a gap between records, an info.txt bomb).

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "accelcal/features.h"
#include "accelcal/readers.h"
#include "accelcal/simulate.h"
#include "child_run.h"
#include "device_writers.h"

using namespace accelcal;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::time_point since) {
    return std::chrono::duration<double>(Clock::now() - since).count();
}

struct Pass {
    double s = 1e9;
    std::uint64_t samples = 0;
};

Pass decode(const std::string& path, bool features) {
    const auto start = Clock::now();
    auto reader = openRecording(path);
    Pass p;
    if (features) {
        p.samples = extractFeatures(*reader, FeatureOptions{}).timeline.samples;
    } else {
        SampleChunk c;
        while (reader->read(c))
            p.samples += c.size();
    }
    p.s = seconds(start);
    return p;
}

void benchFormat(const char* format, double days, const std::filesystem::path& work, bool quick) {
    const std::filesystem::path path =
        work /
        (std::string("bench-") + std::to_string(static_cast<int>(days * 24)) + "h-100hz." + format);
    if (!std::filesystem::exists(path)) {
        SimulationOptions o;
        o.days = days;
        o.rateHz = 100;
        if (std::string(format) == "gt3x") o.temperature = false;
        SimulatedRecording source(o);
        const auto start = Clock::now();
        if (std::string(format) == "cwa")
            test::writeCwa(source, path.string());
        else if (std::string(format) == "bin")
            test::writeGeneactivBin(source, path.string());
        else
            test::writeGt3x(source, path.string());
        std::printf("  (wrote %s in %.1f s)\n", path.filename().c_str(), seconds(start));
    }
    const double mb = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
    Pass best[2];
    for (int f = 0; f < 2; ++f)
        for (int pass = 0; pass < (quick ? 1 : 3); ++pass) {
            const Pass p = decode(path.string(), f == 1);
            if (p.s < best[f].s) best[f] = p;
        }
    std::printf(
        "%-5s %7.1f MB, %6.1f M samples: decode %6.1f M samples/s; decode + features %6.1f M "
        "samples/s (%.2f s)\n",
        format, mb, best[0].samples / 1e6, best[0].samples / best[0].s / 1e6,
        best[1].samples / best[1].s / 1e6, best[1].s);
}

// accelcal-cli calibrate on one file, as its own process.
bench::ChildRun calibrateInChild(const std::filesystem::path& path,
                                 const std::filesystem::path& out) {
    return bench::runChild(
        {ACCELCAL_CLI, "calibrate", "--quiet", "--force", path.string(), "--out", out.string()});
}

// The files the readers once spent memory on: .gt3x gaps between records (the idle-sleep
// fill was allocated whole) and an info.txt that inflates to 1.5 GB; each against the
// same recording without the fault, in the same run.
void faults(const std::filesystem::path& work, bool quick) {
    SimulationOptions o;
    o.days = quick ? 0.05 : 1;
    o.rateHz = 30;
    const auto write = [&](const char* name, const test::DeviceFileFaults& f) {
        const std::filesystem::path path = work / name;
        if (!std::filesystem::exists(path)) {
            SimulatedRecording source(o);
            test::writeGt3x(source, path.string(), f);
        }
        return path;
    };
    const long middle = static_cast<long>(o.days * 86400 / 2);
    struct Case {
        const char* name;
        test::DeviceFileFaults faults;
    };
    const Case cases[] = {
        {"fault-none.gt3x", {}},
        {"fault-gap-20h.gt3x", {.gapFromBlock = middle, .gapS = 20 * 3600.0}},
        {"fault-gap-5d.gt3x", {.gapFromBlock = middle, .gapS = 5 * 86400.0}},
        {"fault-gap-60d.gt3x", {.gapFromBlock = middle, .gapS = 60 * 86400.0}},
        {"fault-info-bomb.gt3x",
         {.infoPaddingBytes = (quick ? std::size_t(64) : std::size_t(1536)) << 20}},
    };
    double baseline = 0;
    for (const Case& c : cases) {
        const std::filesystem::path path = write(c.name, c.faults);
        const bench::ChildRun r = calibrateInChild(path, work / "fault-results");
        if (baseline == 0) baseline = r.peakMb;
        std::printf(
            "faults %-22s %8.1f MB on disk: %.2f s, %4.0f MB peak (%.2fx the clean file), exit "
            "%d\n",
            c.name, std::filesystem::file_size(path) / 1e6, r.wallS, r.peakMb, r.peakMb / baseline,
            r.status);
    }
}

void endToEnd(const std::filesystem::path& work, double days) {
    const std::filesystem::path path =
        work / ("bench-" + std::to_string(static_cast<int>(days * 24)) + "h-100hz.cwa");
    const bench::ChildRun r = calibrateInChild(path, work / "results");
    std::printf("end-to-end calibrate %s: %.2f s wall, %.0f MB peak, exit %d\n",
                path.filename().c_str(), r.wallS, r.peakMb, r.status);
}

}  // namespace

int main(int argc, char** argv) {
    bool quick = false;
    std::string only;  // one section: decode (the three formats and the end-to-end week), faults
    std::filesystem::path work = "bench-data";
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--quick")
            quick = true;
        else if (a == "--work" && i + 1 < argc)
            work = argv[++i];
        else if (a == "--only" && i + 1 < argc)
            only = argv[++i];
        else {
            std::fprintf(
                stderr,
                "usage: accelcal-bench-readers [--quick] [--work DIR] [--only decode|faults]\n");
            return 2;
        }
    }
    std::filesystem::create_directories(work);
    const double week = quick ? 0.05 : 7;
    std::printf("accelcal reader benchmarks%s (one core; data in %s)\n", quick ? " (quick)" : "",
                work.c_str());
    if (only.empty() || only == "decode") {
        benchFormat("cwa", week, work, quick);
        benchFormat("gt3x", week, work, quick);
        benchFormat("bin", quick ? 0.05 : 1, work, quick);
        endToEnd(work, week);
    }
    if (only.empty() || only == "faults") faults(work, quick);
    return 0;
}
