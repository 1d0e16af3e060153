// SPDX-License-Identifier: GPL-3.0-or-later
// Benchmarks of the core: they print figures, they assert nothing about time.
//
//   accelcal-bench [--quick] [--work DIR] [--only features|csv|fits|end-to-end|batch]
//
// features      window features in samples per second (in-memory samples)
// csv           CSV parsing in MB/s (plain and gzip), read only
// fits          each fit method on 60,000 still windows
// end-to-end    accelcal-cli calibrate on a simulated 7-day 100 Hz CSV: wall time, peak memory;
//               then the corrected export of a 7-day .cwa in each form (MB/s)

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "accelcal/calibration.h"
#include "accelcal/features.h"
#include "accelcal/identifiability.h"
#include "accelcal/readers.h"
#include "accelcal/simulate.h"
#include "accelcal/stillness.h"
#include "child_run.h"

using namespace accelcal;
using Clock = std::chrono::steady_clock;

namespace {

double seconds(Clock::time_point since) {
    return std::chrono::duration<double>(Clock::now() - since).count();
}

std::vector<SampleChunk> simulatedChunks(double days, double rateHz) {
    SimulationOptions o;
    o.days = days;
    o.rateHz = rateHz;
    SimulatedRecording rec(o, 1 << 20);
    std::vector<SampleChunk> chunks;
    SampleChunk c;
    while (rec.read(c))
        chunks.push_back(c);
    return chunks;
}

void benchFeatures(bool quick) {
    const std::vector<SampleChunk> chunks =
        simulatedChunks(quick ? 0.05 : 0.25, 100);  // 6 h at 100 Hz
    std::size_t samples = 0;
    for (const auto& c : chunks)
        samples += c.size();
    const int passes = quick ? 1 : 10;
    double best = 1e9;
    for (int pass = 0; pass < passes; ++pass) {
        FeatureExtractor fx(FeatureOptions{}, 100, true);
        const auto start = Clock::now();
        for (const auto& c : chunks)
            fx.add(c);
        const FeatureSet f = fx.finish();
        best = std::min(best, seconds(start));
        if (f.windows.empty()) std::printf("no windows?\n");
    }
    std::printf(
        "features     %.1f M samples/s (x, y, z, temperature; %zu samples, best of %d passes)\n",
        samples / best / 1e6, samples, passes);
}

double readAll(const std::string& path, std::uint64_t& samples) {
    const auto start = Clock::now();
    auto reader = openRecording(path);
    SampleChunk c;
    samples = 0;
    while (reader->read(c))
        samples += c.size();
    return seconds(start);
}

void benchCsv(const std::filesystem::path& work, bool quick) {
    for (const char* name : {"bench-csv.csv", "bench-csv.csv.gz"}) {
        const std::filesystem::path path = work / name;
        SimulationOptions o;
        o.days = quick ? 0.02 : 0.5;
        o.rateHz = 100;
        if (!std::filesystem::exists(path)) writeSimulatedCsv(o, path.string());
        const double mb = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
        std::uint64_t samples = 0;
        double best = 1e9;
        for (int pass = 0; pass < (quick ? 1 : 3); ++pass)
            best = std::min(best, readAll(path.string(), samples));
        std::printf(
            "csv          %-18s %7.1f MB in %.2f s: %.0f MB/s, %.1f M rows/s (file bytes)\n", name,
            mb, best, mb / best, samples / best / 1e6);
    }
}

void benchFits(bool quick) {
    // 12 days at 5 Hz give more than 60,000 still windows in many orientations.
    SimulationOptions o;
    o.days = quick ? 1 : 12;
    o.rateHz = 5;
    SimulatedRecording rec(o);
    const FeatureSet f = extractFeatures(rec, FeatureOptions{});
    StillPoints p = gatherStillPoints(f, selectStill(f, StillnessOptions{}));
    const std::size_t n = quick ? std::min<std::size_t>(p.size(), 5000) : 60000;
    if (p.size() < n) {
        std::printf("fits         only %zu still windows\n", p.size());
        return;
    }
    p.meanG.resize(n);
    p.temperatureC.resize(n);
    for (FitMethod m : {FitMethod::Ggir, FitMethod::Converged, FitMethod::Robust}) {
        CalibrationOptions options;
        options.method = m;
        const auto start = Clock::now();
        const CalibrationResult r = calibrate(p, options);
        const double s = seconds(start);
        std::printf(
            "fit          %-9s on %zu windows: %7.1f ms, %4d iterations, %.2f -> %.3f mg, "
            "uncertainty %.2f mg\n",
            methodName(m), n, s * 1000, r.iterations, r.errorBeforeMg, r.errorAfterMg,
            r.calibrationUncertaintyMg);
        if (m != FitMethod::Robust) continue;
        // What the identifiability check costs within that: clusters and the jackknife.
        const auto check = Clock::now();
        const OrientationClusters clusters =
            clusterOrientations(p.meanG, options.identifiability.orientationRadiusDeg);
        const CalibrationUncertainty u =
            calibrationUncertainty(p, std::vector<double>(p.size(), 1.0), r.coefficients, clusters);
        const double c = seconds(check);
        std::printf(
            "identifiability on %zu windows: %7.1f ms (%.0f %% of the robust fit), %zu "
            "orientations, %.2f mg\n",
            n, c * 1000, 100 * c / s, clusters.count(), u.boundMg);
    }
}

using bench::ChildRun;
using bench::runChild;

void benchExports(const std::filesystem::path& work, const std::string& days);

void benchEndToEnd(const std::filesystem::path& work, bool quick) {
    const std::string days = quick ? "0.02" : "7";
    const std::filesystem::path csv = work / ("bench-" + days + "d-100hz.csv");
    if (!std::filesystem::exists(csv)) {
        const ChildRun sim = runChild(
            {ACCELCAL_CLI, "simulate", "--days", days, "--rate", "100", "--quiet", csv.string()});
        std::printf("simulate     %s days at 100 Hz: %.1f s, %.0f MB peak\n", days.c_str(),
                    sim.wallS, sim.peakMb);
    }
    const double gb = static_cast<double>(std::filesystem::file_size(csv)) / 1e9;
    const std::string results = (work / "bench-results").string();
    for (const char* method : {"converged", "robust"}) {
        const ChildRun run = runChild({ACCELCAL_CLI, "calibrate", "--quiet", "--force", "--method",
                                       method, csv.string(), "--out", results});
        std::printf(
            "end-to-end   calibrate %s days at 100 Hz (%.2f GB CSV), %s: %.2f s wall, %.0f MB "
            "peak, "
            "exit %d\n",
            days.c_str(), gb, method, run.wallS, run.peakMb, run.status);
    }
    benchExports(work, days);
}

// The corrected export of a simulated .cwa week in each form: a second pass over the
// input, values applied and written. From a .cwa, whose reading costs 0.2 s a week, so
// that the figure is the export's (from the CSV week it would be mostly parsing again).
// Each form is timed beside --force-identity without an export, in the same run.
void benchExports(const std::filesystem::path& work, const std::string& days) {
    const std::filesystem::path cwa = work / ("bench-" + days + "d-100hz.cwa");
    if (!std::filesystem::exists(cwa))
        runChild({ACCELCAL_CLI, "simulate", "--days", days, "--quiet", cwa.string()});
    const std::string results = (work / "bench-export-results").string();
    const std::vector<std::string> base = {ACCELCAL_CLI, "calibrate", "--quiet", "--force",
                                           "--force-identity"};
    std::vector<std::string> plain = base;
    plain.insert(plain.end(), {cwa.string(), "--out", results});
    const double calibrateS = runChild(plain).wallS;
    std::printf("export       calibrating the %s-day .cwa (%.0f MB) without an export: %.2f s\n",
                days.c_str(), std::filesystem::file_size(cwa) / 1e6, calibrateS);
    const std::vector<std::pair<std::vector<std::string>, std::string>> forms = {
        {{"--corrected"}, ".corrected.csv"},
        {{"--gzip"}, ".corrected.csv.gz"},
        {{"--corrected-format", "npy"}, ".corrected.npy"},
        {{"--corrected-format", "hdf5"}, ".corrected.h5"}};
    std::uint64_t textBytes = 0;  // of the plain CSV, for the gzip's text rate
    for (const auto& [flags, suffix] : forms) {
        std::vector<std::string> command = base;
        command.insert(command.end(), flags.begin(), flags.end());
        command.insert(command.end(), {cwa.string(), "--out", results});
        const ChildRun run = runChild(command);
        // <file name>.<tag><suffix>
        std::filesystem::path written;
        for (const auto& entry : std::filesystem::directory_iterator(results)) {
            const std::string name = entry.path().filename().string();
            if (name.rfind(cwa.filename().string() + ".", 0) == 0 && name.size() > suffix.size() &&
                name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
                written = entry.path();
        }
        const std::uint64_t bytes = written.empty() ? 0 : std::filesystem::file_size(written);
        if (suffix == ".corrected.csv") textBytes = bytes;
        const double exportS = std::max(1e-3, run.wallS - calibrateS);
        std::printf(
            "export       corrected %s days at 100 Hz as %s: %.2f s wall (%.2f s more than "
            "calibrating), %.0f MB written: %.0f MB/s",
            days.c_str(), suffix.c_str() + 11, run.wallS, exportS, bytes / 1e6,
            bytes / 1e6 / exportS);
        if (suffix == ".corrected.csv.gz" && textBytes)
            std::printf(" (%.0f MB/s of CSV text)", textBytes / 1e6 / exportS);
        std::printf(", %.1f M samples/s; %.0f MB peak, exit %d\n",
                    std::stod(days) * 86400 * 100 / exportS / 1e6, run.peakMb, run.status);
        if (!written.empty()) std::filesystem::remove(written);  // gigabytes
    }
}

// Files per minute for a study of one-day recordings, on one core and on both.
void benchBatch(const std::filesystem::path& work, bool quick) {
    const int files = quick ? 3 : 12;
    const std::string days = quick ? "0.05" : "1";
    const std::filesystem::path study = work / "bench-study";
    std::filesystem::create_directories(study);
    for (int i = 0; i < files; ++i) {
        const std::filesystem::path f = study / ("day-" + std::to_string(i) + ".csv");
        if (!std::filesystem::exists(f))
            runChild({ACCELCAL_CLI, "simulate", "--days", days, "--rate", "30", "--seed",
                      std::to_string(i + 1), "--quiet", f.string()});
    }
    for (const char* jobs : {"1", "2"}) {
        const ChildRun run =
            runChild({ACCELCAL_CLI, "calibrate", "--quiet", "--force", "--jobs", jobs,
                      study.string(), "--out", (work / "bench-study-results").string()});
        std::printf(
            "batch        %d files of %s days at 30 Hz (CSV), --jobs %s: %.2f s wall, %.0f "
            "files/min, %.0f MB "
            "peak, exit %d\n",
            files, days.c_str(), jobs, run.wallS, files / run.wallS * 60, run.peakMb, run.status);
    }
}

}  // namespace

int main(int argc, char** argv) {
    bool quick = false;
    std::string only;  // one section: features, csv, fits, end-to-end, batch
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
            std::fprintf(stderr, "usage: accelcal-bench [--quick] [--work DIR] [--only SECTION]\n");
            return 2;
        }
    }
    std::filesystem::create_directories(work);
    std::printf("accelcal core benchmarks%s (one core; data in %s)\n", quick ? " (quick)" : "",
                work.c_str());
    const auto section = [&](const char* name) { return only.empty() || only == name; };
    if (section("features")) benchFeatures(quick);
    if (section("csv")) benchCsv(work, quick);
    if (section("fits")) benchFits(quick);
    if (section("end-to-end")) benchEndToEnd(work, quick);
    if (section("batch")) benchBatch(work, quick);
    return 0;
}
