// SPDX-License-Identifier: GPL-3.0-or-later
// accelcal-cli summarize: one summary for results written by several runs (machines of
// a cluster, each given part of a study) into one folder.
#include <algorithm>
#include <filesystem>
#include <iostream>

#include "accelcal/error.h"
#include "accelcal/output_file.h"
#include "arguments.h"
#include "batch.h"
#include "commands.h"

namespace accelcal::cli {

const char* const kSummarizeHelp = R"(usage: accelcal-cli summarize DIR [options]

Writes DIR/accelcal-summary.csv and DIR/accelcal-ggir-coefficients.csv from
every *.calibration.json in DIR. Run it once after a study was split between
machines (GNU parallel, a Slurm job array) that all wrote into DIR.

  --summary NAME       name of the summary CSV (accelcal-summary.csv)
  --ggir-csv NAME      name of the GGIR CSV (accelcal-ggir-coefficients.csv)
)";

int runSummarize(const std::vector<std::string>& args) {
    const Arguments a(args, {"summary", "ggir-csv"}, {"help"});
    if (a.has("help")) {
        std::cout << kSummarizeHelp;
        return kExitOk;
    }
    if (a.positional().size() != 1) throw UsageError("summarize needs one folder");
    const std::filesystem::path dir = a.positional()[0];
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) throw UsageError("summarize: " + dir.string() + " is not a folder");
    const std::string suffix = ".calibration.json";
    std::vector<std::string> results;
    for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
        const std::string name = e.path().filename().string();
        if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
            results.push_back(e.path().string());
    }
    std::sort(results.begin(), results.end());
    std::vector<FileOutcome> outcomes;
    int unreadable = 0;
    for (const std::string& path : results) {
        FileOutcome o;
        o.resultPath = path;
        try {
            o.record = readCoefficients(path);
        } catch (const Error& e) {
            std::cerr << "accelcal-cli: error: " << e.what() << "\n";
            ++unreadable;
            continue;
        }
        o.input = o.record.recording;
        o.status = o.record.accepted ? FileStatus::Calibrated : FileStatus::Refused;
        o.message = o.record.qc;
        for (bool gzip : {false, true})
            if (std::filesystem::exists(dir / correctedName(o.input, gzip), ec))
                o.correctedPath = (dir / correctedName(o.input, gzip)).string();
        outcomes.push_back(std::move(o));
    }
    const std::string summary = (dir / a.text("summary", "accelcal-summary.csv")).string();
    const std::string ggir = (dir / a.text("ggir-csv", "accelcal-ggir-coefficients.csv")).string();
    try {
        writeFileAtomically(summary, summaryCsv(outcomes));
        writeFileAtomically(ggir, ggirCsv(outcomes));
    } catch (const Error& e) {
        std::cerr << "accelcal-cli: error: " << e.what() << "\n";
        return kExitFileFailed;
    }
    std::cout << outcomes.size() << " results summarised in " << summary << " and " << ggir << "\n";
    return unreadable ? kExitFileFailed : kExitOk;
}

}  // namespace accelcal::cli
