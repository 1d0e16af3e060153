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
    ArgumentSpec spec;
    spec.valued = {"summary", "ggir-csv"};
    spec.flags = {"help"};
    spec.shorts = {{'h', "help"}};
    const Arguments a(args, spec);
    if (a.has("help")) {
        std::cout << kSummarizeHelp;
        return kExitOk;
    }
    if (a.positional().size() != 1) throw UsageError("summarize needs one folder");
    const std::filesystem::path dir = a.positional()[0];
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec)) throw UsageError("summarize: " + dir.string() + " is not a folder");
    const BatchOptions defaults;
    const std::string summaryName = a.text("summary", defaults.summaryName);
    const std::string ggirName = a.text("ggir-csv", defaults.ggirName);
    StudyTables tables;
    try {
        tables = writeStudyTables(dir.string(), {}, summaryName, ggirName);
    } catch (const Error& e) {
        std::cerr << "accelcal-cli: error: " << e.what() << "\n";
        return kExitFileFailed;
    }
    reportTableWarnings(tables, ggirName);
    const std::string summary = (dir / summaryName).string(), ggir = (dir / ggirName).string();
    std::cout << tables.rows << " results summarised in " << summary << " and " << ggir << "\n";
    return tables.unreadable.empty() ? kExitOk : kExitFileFailed;
}

}  // namespace accelcal::cli
