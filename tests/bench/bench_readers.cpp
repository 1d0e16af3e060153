// SPDX-License-Identifier: GPL-3.0-or-later
// Benchmarks of the device readers: they print figures, they assert nothing about time.
//
//   accelcal-bench-readers [--quick] [--work DIR] [--only decode|faults|memory]
//
// For each format, a simulated week at 100 Hz (a day for .bin, whose text is 13 bytes
// a sample; 3 days for CSV, about 1 GB) is written once in DIR; then decoding alone and
// decoding + window features are timed, on one thread and on two; then accelcal-cli
// calibrates the .cwa week end to end (wall time, peak memory); and the peak memory of
// the .gt3x faults that once took gigabytes (a gap between records, an info.txt bomb).
// --only memory calibrates 1, 30 and 365 days of .cwa and prints the peak memory of each.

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

Pass decode(const std::string& path, bool features, int threads) {
    const auto start = Clock::now();
    ReadOptions read;
    read.threads = threads;
    auto reader = openRecording(path, read);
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

// For each format, a simulated recording at 100 Hz, decoded alone and decoded into window
// features, on one thread and on two (the best of 3 runs each, taken in turn), in
// samples per second and, for CSV, MB per second.
void benchFormat(const char* format, double days, const std::filesystem::path& work, bool quick) {
    const std::string f = format;
    const std::filesystem::path path =
        work / ("bench-" + std::to_string(static_cast<int>(days * 24)) + "h-100hz." + f);
    if (!std::filesystem::exists(path)) {
        SimulationOptions o;
        o.days = days;
        o.rateHz = 100;
        if (f == "gt3x") o.temperature = false;
        const auto start = Clock::now();
        if (f == "csv") {
            writeSimulatedCsv(o, path.string());
        } else {
            SimulatedRecording source(o);
            if (f == "cwa")
                test::writeCwa(source, path.string());
            else if (f == "bin")
                test::writeGeneactivBin(source, path.string());
            else
                test::writeGt3x(source, path.string());
        }
        std::printf("  (wrote %s in %.1f s)\n", path.filename().c_str(), seconds(start));
    }
    const double mb = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
    Pass best[2][2];  // [features][threads - 1]
    for (int pass = 0; pass < (quick ? 1 : 3); ++pass)
        for (int features = 0; features < 2; ++features)
            for (int threads = 1; threads <= 2; ++threads) {
                const Pass p = decode(path.string(), features == 1, threads);
                if (p.s < best[features][threads - 1].s) best[features][threads - 1] = p;
            }
    std::printf("%-5s %7.1f MB, %6.1f M samples\n", format, mb, best[0][0].samples / 1e6);
    const char* what[2] = {"decode           ", "decode + features"};
    for (int features = 0; features < 2; ++features) {
        const Pass& one = best[features][0];
        const Pass& two = best[features][1];
        std::printf("      %s  1 thread %6.1f M samples/s (%5.2f s", what[features],
                    one.samples / one.s / 1e6, one.s);
        if (f == "csv") std::printf(", %4.0f MB/s", mb / one.s);
        std::printf(");  2 threads %6.1f M samples/s (%5.2f s", two.samples / two.s / 1e6, two.s);
        if (f == "csv") std::printf(", %4.0f MB/s", mb / two.s);
        std::printf("): %.2fx\n", one.s / two.s);
    }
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

// Calibrating a simulated .cwa of 1, 30 and 365 days at 100 Hz, each as its own
// process: the peak memory, and what each day beyond the first adds. (A year is a
// 12.6 GB file, written once in the work folder in about 7 minutes.)
void memoryByLength(const std::filesystem::path& work, bool quick) {
    const std::vector<double> lengths =
        quick ? std::vector<double>{0.05, 0.2} : std::vector<double>{1, 30, 365};
    double firstMb = 0;
    for (const double days : lengths) {
        const std::filesystem::path path =
            work / ("bench-" + std::to_string(static_cast<int>(days * 24)) + "h-100hz.cwa");
        if (!std::filesystem::exists(path)) {
            SimulationOptions o;
            o.days = days;
            o.rateHz = 100;
            const auto start = Clock::now();
            SimulatedRecording source(o);
            test::writeCwa(source, path.string());
            std::printf("  (wrote %s in %.1f s)\n", path.filename().c_str(), seconds(start));
        }
        const bench::ChildRun r = calibrateInChild(path, work / "results");
        if (firstMb == 0) firstMb = r.peakMb;
        std::printf(
            "memory %6.2f days at 100 Hz (%7.2f GB .cwa): %6.1f s, %6.0f MB peak (%5.2f MB a day "
            "beyond the first), exit %d\n",
            days, std::filesystem::file_size(path) / 1e9, r.wallS, r.peakMb,
            days > lengths.front() ? (r.peakMb - firstMb) / (days - lengths.front()) : 0.0,
            r.status);
    }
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
            std::fprintf(stderr,
                         "usage: accelcal-bench-readers [--quick] [--work DIR] [--only "
                         "decode|faults|memory]\n");
            return 2;
        }
    }
    std::filesystem::create_directories(work);
    const double week = quick ? 0.05 : 7;
    std::printf("accelcal reader benchmarks%s (data in %s)\n", quick ? " (quick)" : "",
                work.c_str());
    if (only.empty() || only == "decode") {
        benchFormat("csv", quick ? 0.05 : 3, work, quick);
        benchFormat("cwa", week, work, quick);
        benchFormat("gt3x", week, work, quick);
        benchFormat("bin", quick ? 0.05 : 1, work, quick);
        endToEnd(work, week);
    }
    if (only.empty() || only == "faults") faults(work, quick);
    if (only == "memory") memoryByLength(work, quick);  // (a year: not run unless asked)
    return 0;
}
