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

Writes DIR/accelcal-summary.csv, DIR/accelcal-ggir-coefficients.csv and
DIR/accelcal-biobank-files.csv from every *.calibration.json in DIR. Run it
once after a study was split between machines (GNU parallel, a Slurm job
array) that all wrote into DIR.

  --summary NAME       name of the summary CSV (accelcal-summary.csv)
  --ggir-csv NAME      name of the GGIR CSV (accelcal-ggir-coefficients.csv)
  --ggir-csv-accepted-only
                       give the GGIR CSV rows for accepted calibrations only
)";

int runSummarize(const std::vector<std::string>& args) {
    ArgumentSpec spec;
    spec.valued = {"summary", "ggir-csv"};
    spec.flags = {"help", "ggir-csv-accepted-only"};
    spec.shorts = {{'h', "help"}};
    const Arguments a(args, spec);
    if (a.has("help")) {
        std::cout << kSummarizeHelp;
        return kExitOk;
    }
    if (a.positional().size() != 1) throw UsageError("summarize needs one folder");
    const std::filesystem::path dir = a.positional()[0];
    std::error_code ec;
    if (!std::filesystem::is_directory(dir, ec))
        throw UsageError("summarize: " + dir.string() + " is not a folder");
    TableOptions options;
    options.summaryName = a.text("summary", options.summaryName);
    options.ggirName = a.text("ggir-csv", options.ggirName);
    options.ggirAcceptedOnly = a.has("ggir-csv-accepted-only");
    StudyTables tables;
    try {
        tables = writeStudyTables(dir.string(), {}, options);
    } catch (const Error& e) {
        std::cerr << "accelcal-cli: error: " << e.what() << "\n";
        return kExitFileFailed;
    }
    reportTableWarnings(tables, options);
    const std::string summary = (dir / options.summaryName).string(),
                      ggir = (dir / options.ggirName).string();
    std::cout << tables.rows << " results summarised in " << summary << " and " << ggir << "\n";
    return tables.unreadable.empty() ? kExitOk : kExitFileFailed;
}

}  // namespace accelcal::cli
