// SPDX-License-Identifier: GPL-3.0-or-later
#include <QGuiApplication>

#include <atomic>
#include <csignal>
#include <memory>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>

#include "accelcal/error.h"
#include "accelcal/exclusions.h"
#include "accelcal/output_file.h"
#include "accelcal/pipeline.h"
#include "arguments.h"
#include "batch.h"
#include "commands.h"
#include "inputs.h"
#include "progress_line.h"

namespace accelcal::cli {

const char* const kCalibrateHelp = R"(usage: accelcal-cli calibrate [options] INPUT... --out DIR

Calibrates each recording and writes DIR/<file name>.calibration.json, then a
summary of the run (DIR/accelcal-summary.csv: a row per file) and the
coefficients in GGIR's backup.cal.coef form (DIR/accelcal-ggir-coefficients.csv).
INPUT is a file, a folder (its .csv, .cwa, .bin, .gt3x recordings) or a quoted
glob pattern. A file that fails is reported on stderr (one line naming it) and
the others go on. Files whose result is already in DIR, newer than the file and
made with the same options, are skipped (--force redoes them). Ctrl-C stops
cleanly: no half-written file is left.

Inputs and outputs
  --out DIR            folder for the results (created when missing)
  --list FILE          also the recordings listed in FILE, one path per line
  --recursive          look for recordings in subfolders of a folder too
  --corrected          also write DIR/<file name>.corrected.csv: the recording
                       with the calibration applied (time,x,y,z[,temperature])
  --gzip               ... compressed (.corrected.csv.gz)
  --force-identity     write the corrected file even when the calibration is
                       refused (the values then pass unchanged)
  --coefficients FILE  apply these coefficients instead of fitting: an accelcal
                       JSON result, or a GGIR CSV (the row named after each file,
                       or its only row); the still windows only judge them
  --report             also write DIR/<file name>.report.png: the one-page report
                       (drawn without a screen: no X server needed)
  --force              redo files whose results are up to date
  --jobs N             calibrate N files at once (default 1; 2 uses both cores)
  --summary NAME       name of the summary CSV in DIR (accelcal-summary.csv)
  --ggir-csv NAME      name of the GGIR CSV in DIR (accelcal-ggir-coefficients.csv)
  --quiet              no progress, no result lines
Still windows
  --window S           window length in seconds (default 10)
  --threshold MG       still when the SD of every axis is below this, in mg (13)
  --guard G            ... and |mean| of every axis below this, in g (2)
  --min-sd MG          ... and the SD of every axis at least this, in mg (0: off)
  --keep-repeated      keep windows identical to the one before (dropped by default)
  --exclude FILE       stretches never taken as still nor as data, one a line:
                       start,end[,reason] (ISO-8601 or Unix seconds), as the
                       desktop application saves them
Fit and acceptance
  --method M           robust | converged | ggir (default robust)
  --no-temperature     fit no temperature terms
  --accept-mg MG       accept only when the error after is below this (10)
  --min-still N        still windows needed (10)
  --sphere G           every axis needs still means below -G and above +G (0.3)
  --max-uncertainty-mg MG
                       refuse when the calibration uncertainty (95 % bound on
                       the corrected norm's error, worst direction) is above
                       this (5)
  --min-orientations N distinct orientations (postures 15 degrees apart) the
                       still windows need (8)
CSV input
  --units U            auto | g | m/s2 (auto: from the median vector magnitude)
  --columns LIST       1-based positions, e.g. time=1,x=2,y=3,z=4,temperature=5;
                       time=none for files without times, temperature=none
  --rate HZ            sample rate, for files without times
  --delimiter C        , or ; or tab (default: detected)

Exit status: 0 when every file was processed (a refused calibration is a
result), 1 when some file could not be, 2 when the command line is wrong,
130 when interrupted.
)";

namespace {

CsvColumns parseColumns(const std::string& list) {
    CsvColumns c;
    std::size_t start = 0;
    while (start <= list.size()) {
        const std::size_t comma = std::min(list.find(',', start), list.size());
        const std::string item = list.substr(start, comma - start);
        const std::size_t eq = item.find('=');
        if (eq == std::string::npos) throw UsageError("--columns: '" + item + "' is not name=position");
        const std::string name = item.substr(0, eq), value = item.substr(eq + 1);
        int* slot = name == "time" ? &c.time
                    : name == "x" ? &c.x
                    : name == "y" ? &c.y
                    : name == "z" ? &c.z
                    : name == "temperature" ? &c.temperature
                                            : nullptr;
        if (!slot) throw UsageError("--columns: unknown column '" + name + "'");
        if (value == "none") {
            if (name == "time") c.noTime = true;
            else if (name == "temperature") c.noTemperature = true;
            else throw UsageError("--columns: " + name + " cannot be none");
        } else {
            int position = 0;
            try {
                position = std::stoi(value);
            } catch (...) {
                position = 0;
            }
            if (position < 1) throw UsageError("--columns: " + name + " needs a position from 1");
            *slot = position - 1;
        }
        start = comma + 1;
    }
    return c;
}

PipelineOptions parseOptions(const Arguments& a) {
    PipelineOptions o;
    o.features.windowS = a.positiveNumber("window", o.features.windowS);
    o.stillness.sdThresholdG = a.positiveNumber("threshold", 13) / 1000;
    o.stillness.meanGuardG = a.positiveNumber("guard", o.stillness.meanGuardG);
    o.stillness.minSdG = a.number("min-sd", 0) / 1000;
    o.stillness.dropRepeated = !a.has("keep-repeated");
    if (a.has("exclude")) {
        try {
            o.stillness.exclusions = readExclusions(a.text("exclude", ""));
        } catch (const Error& e) {
            throw UsageError(std::string("--exclude: ") + e.what());
        }
    }
    try {
        o.calibration.method = parseMethod(a.text("method", "robust"));
    } catch (const Error& e) {
        throw UsageError("--method: " + e.problem() + " (" + e.hint() + ")");
    }
    o.calibration.useTemperature = !a.has("no-temperature");
    o.calibration.acceptErrorMg = a.positiveNumber("accept-mg", o.calibration.acceptErrorMg);
    const long long minStill = a.integer("min-still", 10);
    if (minStill < 1) throw UsageError("--min-still must be at least 1");
    o.calibration.gates.minStillWindows = static_cast<std::size_t>(minStill);
    o.calibration.gates.sphereCriterionG = a.number("sphere", 0.3);
    IdentifiabilityOptions& id = o.calibration.identifiability;
    id.maxUncertaintyMg = a.positiveNumber("max-uncertainty-mg", id.maxUncertaintyMg);
    const long long minOrientations = a.integer("min-orientations", static_cast<long long>(id.minOrientations));
    if (minOrientations < 1) throw UsageError("--min-orientations must be at least 1");
    id.minOrientations = static_cast<std::size_t>(minOrientations);
    const std::string units = a.text("units", "auto");
    if (units == "auto") o.read.units = Units::Auto;
    else if (units == "g") o.read.units = Units::G;
    else if (units == "m/s2" || units == "m/s^2" || units == "mps2") o.read.units = Units::MetersPerSecondSquared;
    else throw UsageError("--units: use auto, g or m/s2");
    if (a.has("columns")) o.read.columns = parseColumns(a.text("columns", ""));
    o.read.rateHz = a.has("rate") ? a.positiveNumber("rate", 0) : 0;
    const std::string d = a.text("delimiter", "");
    if (d == "tab" || d == "\\t") o.read.delimiter = '\t';
    else if (d == "," || d == ";") o.read.delimiter = d[0];
    else if (!d.empty()) throw UsageError("--delimiter: use , ; or tab");
    return o;
}

std::atomic<bool> interrupted{false};

extern "C" void onInterrupt(int) {
    interrupted = true;
    std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C stops at once
}

}  // namespace

int runCalibrate(const std::vector<std::string>& args) {
    const Arguments a(args,
                      {"out", "window", "threshold", "guard", "min-sd", "method", "accept-mg", "min-still", "sphere",
                       "max-uncertainty-mg", "min-orientations", "exclude",
                       "units", "columns", "rate", "delimiter", "coefficients", "jobs", "list", "summary", "ggir-csv"},
                      {"quiet", "keep-repeated", "no-temperature", "help", "corrected", "gzip", "force-identity",
                       "force", "recursive", "report"});
    if (a.has("help")) {
        std::cout << kCalibrateHelp;
        return kExitOk;
    }
    PipelineOptions options = parseOptions(a);
    if (a.has("coefficients")) {
        options.coefficientsFile = a.text("coefficients", "");
        std::error_code ec;
        if (!std::filesystem::is_regular_file(options.coefficientsFile, ec))
            throw UsageError("--coefficients: " + options.coefficientsFile + " is not a file");
    }
    BatchOptions batch;
    batch.corrected = a.has("corrected") || a.has("gzip");
    batch.gzip = a.has("gzip");
    batch.forceIdentity = a.has("force-identity");
    batch.report = a.has("report");
    batch.force = a.has("force");
    batch.quiet = a.has("quiet");
    const long long jobs = a.integer("jobs", 1);
    if (jobs < 1 || jobs > 256) throw UsageError("--jobs must be from 1 to 256");
    batch.jobs = static_cast<int>(jobs);
    batch.summaryName = a.text("summary", batch.summaryName);
    batch.ggirName = a.text("ggir-csv", batch.ggirName);
    for (const std::string& name : {batch.summaryName, batch.ggirName})
        if (name.empty() || name.find('/') != std::string::npos)
            throw UsageError("--summary and --ggir-csv take a file name (written in --out DIR), not '" + name + "'");
    std::vector<std::string> lists;
    if (a.has("list")) lists.push_back(a.text("list", ""));
    const std::vector<std::string> inputs = expandInputs(a.positional(), lists, {a.has("recursive")});
    if (inputs.empty())
        throw UsageError(a.positional().empty() && lists.empty() ? "calibrate needs at least one FILE"
                                                                 : "no recordings found in the inputs given");
    if (!a.has("out")) throw UsageError("calibrate needs --out DIR: results are never written next to the inputs unasked");
    batch.outDir = a.text("out", "");
    std::error_code ec;
    std::filesystem::create_directories(batch.outDir, ec);
    if (ec || !std::filesystem::is_directory(batch.outDir)) {
        std::cerr << "accelcal-cli: " << batch.outDir << ": cannot create the output folder"
                  << (ec ? ": " + ec.message() : "") << "\n";
        return kExitFileFailed;
    }
    // The report is drawn with Qt: an application on the offscreen platform, no screen.
    std::unique_ptr<QGuiApplication> gui;
    if (batch.report) {
        static int argc = 1;
        static char name[] = "accelcal-cli";
        static char* argv[] = {name, nullptr};
        qputenv("QT_QPA_PLATFORM", "offscreen");
        // Qt's notes about the desktop (no XDG_RUNTIME_DIR on a cluster node...) are not
        // the user's business here; its errors still are.
        qInstallMessageHandler([](QtMsgType type, const QMessageLogContext&, const QString& message) {
            if (type == QtCriticalMsg || type == QtFatalMsg) std::fprintf(stderr, "accelcal-cli: Qt: %s\n", qPrintable(message));
        });
        gui = std::make_unique<QGuiApplication>(argc, argv);
    }
    interrupted = false;
    std::signal(SIGINT, onInterrupt);
    ProgressLine progress(!batch.quiet);
    const std::vector<FileOutcome> outcomes = runBatch(inputs, options, batch, progress, interrupted);
    std::signal(SIGINT, SIG_DFL);
    std::map<FileStatus, int> count;
    for (const FileOutcome& o : outcomes) ++count[o.status];
    const std::filesystem::path out = batch.outDir;
    try {
        writeFileAtomically((out / batch.summaryName).string(), summaryCsv(outcomes));
        writeFileAtomically((out / batch.ggirName).string(), ggirCsv(outcomes));
    } catch (const Error& e) {
        std::cerr << "accelcal-cli: error: " << e.what() << "\n";
        return kExitFileFailed;
    }
    if (!batch.quiet && (outcomes.size() > 1 || interrupted))
        std::cout << outcomes.size() << " files: " << count[FileStatus::Calibrated] << " calibrated, "
                  << count[FileStatus::Refused] << " refused, " << count[FileStatus::Skipped] << " up to date, "
                  << count[FileStatus::Failed] << " failed"
                  << (count[FileStatus::Cancelled] ? ", " + std::to_string(count[FileStatus::Cancelled]) + " interrupted" : "")
                  << "; summary in " << (out / batch.summaryName).string() << "\n";
    if (interrupted) return kExitInterrupted;
    return count[FileStatus::Failed] ? kExitFileFailed : kExitOk;
}

}  // namespace accelcal::cli
