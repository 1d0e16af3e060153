// SPDX-License-Identifier: GPL-3.0-or-later
#include <atomic>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <memory>
#include <set>

#include <signal.h>
#include <unistd.h>

#include "accelcal/error.h"
#include "accelcal/exclusions.h"
#include "accelcal/formats.h"
#include "accelcal/input_identity.h"
#include "accelcal/option_table.h"
#include "accelcal/output_file.h"
#include "accelcal/pipeline.h"
#include "accelcal/read_option_text.h"
#include "arguments.h"
#include "batch.h"
#include "commands.h"
#include "inputs.h"
#include "progress_line.h"
#include "report_loader.h"

namespace accelcal::cli {

namespace {

const char* const kHelpHead = R"(usage: accelcal-cli calibrate [options] INPUT... --out DIR

Calibrates each recording and writes DIR/<file name>.<tag>.calibration.json
(tag: 8 hex digits of the input's absolute path, so that siteA/P01.csv and
siteB/P01.csv never share a result), then rebuilds from every result in DIR a
summary (DIR/accelcal-summary.csv: a row per recording) and the coefficients in
GGIR's backup.cal.coef form (DIR/accelcal-ggir-coefficients.csv) and in
biobank's files.csv form (DIR/accelcal-biobank-files.csv). INPUT is a
file, a folder (its recordings, by --extensions; CSV files whose first lines
are not a recording are listed as skipped) or a quoted glob pattern. A
file that fails is reported on stderr (one line naming it) and the others go
on. A result in DIR of the same file (path, size, modification time, first and
last blocks) made with the same options is kept (--force redoes it). Ctrl-C,
SIGTERM or SIGHUP stop cleanly; a second one at once; no half-written file is
left, and one a killed run left is removed by the next run in DIR.

Inputs and outputs
  -o, --out DIR        folder for the results (created when missing)
  --list FILE          also the recordings listed in FILE, one path per line
                       (may be given more than once)
  --recursive          look for recordings in subfolders of a folder too
  --extensions LIST    the extensions taken from folders and patterns
)";
// Then the default extensions, from the formats' table (formats.h).
const char* const kHelpOutputs =
    R"(  --corrected          also write DIR/<file name>.<tag>.corrected.csv: the
                       recording with the calibration applied
                       (time,x,y,z[,temperature])
  --gzip               ... compressed (.corrected.csv.gz)
  --corrected-format F ... as csv (the default), npy: a NumPy structured array
                       (.corrected.npy; time float64, x, y, z and temperature
                       float32) that numpy.load reads without parsing, or hdf5:
                       the same columns as datasets of an HDF5 file (.corrected.h5)
  --force-identity     write the corrected file even when the calibration is
                       refused (the values then pass unchanged)
  --coefficients FILE  apply these coefficients instead of fitting: an accelcal
                       JSON result, or a GGIR CSV (the row named after each file,
                       or its only row); the still windows only judge them.
                       Coefficients of another device serial are refused
  --coefficients DIR   ... from a folder of accelcal results: for each file, the
                       accepted result of its device serial nearest in time
  --any-device         apply given coefficients of another serial too
  --still-points       also write DIR/<file name>.<tag>.still-points.csv: every
                       still window (time, means, SDs, temperature, used or not)
                       for others to pool or re-fit
  --pool TABLE         fit this recording's still windows together with those of
                       another recording's still-points table of the same device
                       (may be given more than once): a device calibrated from
                       several short recordings
  --report             also write DIR/<file name>.<tag>.report.png: the one-page
                       report (drawn without a screen: no X server needed; by
                       the report plugin, which the package accelcal installs)
  -f, --force          redo files whose results are up to date
  -j, --jobs N         calibrate N files at once (default 1; 2 uses both cores)
  --threads N          threads each file is read with (default: the cores
                       shared among the --jobs); results are the same for any N
  --summary NAME       name of the summary CSV in DIR (accelcal-summary.csv)
  --ggir-csv NAME      name of the GGIR CSV in DIR (accelcal-ggir-coefficients.csv)
  --ggir-csv-accepted-only
                       give the GGIR CSV rows for accepted calibrations only
                       (GGIR then fits the refused files itself instead of
                       applying their identity rows)
  --keep-personal-metadata
                       copy the header's participant fields (subject name,
                       sex, height, mass, age, handedness, date of birth) into
                       the results; left out by default
  -q, --quiet          no progress, no result lines
  -h, --help           this help
  --                   the arguments after it are inputs, whatever they look like
)";

const char* const kHelpStill =
    R"(  --keep-repeated      keep windows identical to the one before (dropped by default)
  --ggir-windows       choose windows as GGIR does, to reproduce it (with
                       --method ggir): whole hours of samples only, never the
                       first window
  --exclude FILE       stretches never taken as still nor as data, one a line:
                       start,end[,reason] (ISO-8601 or Unix seconds), as the
                       desktop application saves them
)";

const char* const kHelpFit = R"(  --method M           robust | converged | ggir (default robust)
  --no-temperature     fit no temperature terms
)";

const char* const kHelpTail = R"(CSV input
  --units U            auto | g | m/s2 | mg (auto: g or m/s2, from the median
                       vector magnitude; mg is never guessed)
  --columns LIST       1-based positions, e.g. time=1,x=2,y=3,z=4,temperature=5;
                       time=none for files without times, temperature=none
  --rate HZ            sample rate, for files without times
  --delimiter C        , or ; or tab (default: detected)

Exit status: 0 when every file was processed (a refused calibration is a
result), 1 when some file could not be, 2 when the command line is wrong,
130 when interrupted (128 + the signal when stopped at once).
)";

// "  --name METAVAR       help (default D; from A to B)", wrapped at 79 columns.
std::string numberOptionHelp(const NumberOption& n) {
    constexpr std::size_t kIndent = 23, kWidth = 79;
    std::string lead = "  --" + std::string(n.name) + " " + std::string(n.metavar);
    std::string text = std::string(n.help) + " (default " + n.format(n.defaultValue()) + "; " +
                       n.rangeText() + ")";
    std::string out;
    if (lead.size() + 1 > kIndent) {
        out = lead + "\n";
        lead.clear();
    }
    std::string line = lead + std::string(kIndent - lead.size(), ' ');
    std::size_t start = 0;
    while (start < text.size()) {
        std::size_t end = text.find(' ', start);
        if (end == std::string::npos) end = text.size();
        const std::string word = text.substr(start, end - start);
        if (line.size() > kIndent && line.size() + 1 + word.size() > kWidth) {
            out += line + "\n";
            line = std::string(kIndent, ' ');
        }
        line += (line.size() > kIndent ? " " : "") + word;
        start = end + 1;
    }
    return out + line + "\n";
}

std::string numberOptionsHelp(std::string_view group) {
    std::string out;
    for (const NumberOption& n : numberOptions())
        if (n.group == group) out += numberOptionHelp(n);
    return out;
}

}  // namespace

std::string calibrateHelp() {
    std::string extensions;
    for (const std::string& e : recordingExtensions())
        extensions += (extensions.empty() ? "" : ",") + e;
    return std::string(kHelpHead) + "                       (default " + extensions + ")\n" +
           kHelpOutputs + "Still windows\n" + numberOptionsHelp("Still windows") + kHelpStill +
           "Fit and acceptance\n" + kHelpFit + numberOptionsHelp("Fit and acceptance") + kHelpTail;
}

namespace {

// The read options' text forms are the core's (read_option_text.h); their messages get
// the option's name here.
template <typename Parse>
auto readOption(const std::string& option, const std::string& text, Parse parse) {
    try {
        return parse(text);
    } catch (const Error& e) {
        throw UsageError("--" + option + ": " + e.problem());
    }
}

PipelineOptions parseOptions(const Arguments& a) {
    PipelineOptions o;
    // The numbers from their table: the range checked here names the option as typed.
    for (const NumberOption& n : numberOptions()) {
        const std::string name(n.name);
        if (!a.has(name)) continue;
        const double v = a.number(name, 0);
        if (v < n.min || v > n.max)
            throw UsageError("--" + name + " " + a.text(name, "") + ": it must be " +
                             n.rangeText());
        if (n.decimals == 0 && v != std::floor(v))
            throw UsageError("--" + name + " needs a whole number");
        n.set(o, v);
    }
    o.stillness.dropRepeated = !a.has("keep-repeated");
    o.stillness.ggirWindows = a.has("ggir-windows");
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
    o.read.units = readOption("units", a.text("units", "auto"), parseUnits);
    if (a.has("columns"))
        o.read.columns = readOption("columns", a.text("columns", ""), parseCsvColumns);
    o.read.rateHz = a.has("rate") ? a.positiveNumber("rate", 0) : 0;
    o.read.delimiter = readOption("delimiter", a.text("delimiter", ""), parseDelimiter);
    try {
        validate(o);  // the rules between options (the table's ranges are checked above)
    } catch (const Error& e) {
        throw UsageError(e.problem());
    }
    return o;
}

std::atomic<bool> interrupted{false};
constexpr int kStopSignals[] = {SIGINT, SIGTERM, SIGHUP};

// The first Ctrl-C, SIGTERM (Slurm, timeout) or SIGHUP stops cleanly: the files being
// written are given up and the tables rebuilt. A second one stops at once, still
// removing the temporary files (only async-signal-safe calls here).
extern "C" void onStopSignal(int signal) {
    if (!interrupted.exchange(true)) return;
    removePartialFilesNow();
    ::_exit(128 + signal);
}

void catchStopSignals(bool on) {
    struct sigaction action {};
    action.sa_handler = on ? onStopSignal : SIG_DFL;
    sigemptyset(&action.sa_mask);
    for (const int s : kStopSignals)
        ::sigaction(s, &action, nullptr);
}

// One path given twice (a folder and a list naming the same file) is run once.
std::vector<std::string> withoutRepeats(const std::vector<std::string>& inputs) {
    std::vector<std::string> out;
    std::set<std::string> seen;
    for (const std::string& input : inputs)
        if (seen.insert(canonicalInputPath(input)).second) out.push_back(input);
    return out;
}

// Nothing may be written over an input or over another output: checked before anything
// runs (--summary rec.csv with --out the input folder, an input named like the summary).
void refuseOverlappingPaths(const std::vector<std::string>& inputs, const BatchOptions& b,
                            const PipelineOptions& options) {
    const std::string& coefficientsFile = options.coefficientsFile;
    const std::filesystem::path out = b.outDir;
    std::map<std::string, std::string> written;  // canonical path -> what writes it
    auto add = [&](const std::string& path, const std::string& what) {
        const auto [it, fresh] = written.emplace(canonicalInputPath(path), what);
        if (!fresh)
            throw UsageError(path + " would be written twice: as " + it->second + " and as " +
                             what);
    };
    add((out / b.tables.summaryName).string(), "the summary (--summary)");
    add((out / b.tables.ggirName).string(), "the GGIR CSV (--ggir-csv)");
    add((out / b.tables.biobankName).string(), "biobank's files.csv");
    for (const std::string& input : inputs) {
        add((out / resultName(input)).string(), "the result of " + input);
        if (b.corrected)
            add((out / correctedName(input, b.correctedFormat)).string(),
                "the corrected file of " + input);
        if (b.report) add((out / reportName(input)).string(), "the report of " + input);
        if (b.stillPoints)
            add((out / stillPointsName(input)).string(), "the still-point table of " + input);
    }
    auto refuseIfWritten = [&](const std::string& path, const std::string& what) {
        const auto it = written.find(canonicalInputPath(path));
        if (it != written.end())
            throw UsageError(it->second + " would be written over " + what + " " + path +
                             "; choose another name or --out folder");
    };
    for (const std::string& input : inputs)
        refuseIfWritten(input, "the input");
    if (!coefficientsFile.empty())
        refuseIfWritten(coefficientsFile, "the coefficient file (--coefficients)");
    for (const std::string& table : options.poolTables)
        refuseIfWritten(table, "the still-point table (--pool)");
    // Results written into the folder the coefficients are chosen from would change the
    // choice as the run goes.
    std::error_code ec;
    if (!coefficientsFile.empty() && std::filesystem::is_directory(coefficientsFile, ec) &&
        canonicalInputPath(coefficientsFile) == canonicalInputPath(b.outDir))
        throw UsageError("--coefficients " + coefficientsFile +
                         " is the --out folder: the run would choose among the results it writes; "
                         "write into another "
                         "folder");
}

}  // namespace

int runCalibrate(const std::vector<std::string>& args) {
    ArgumentSpec spec;
    spec.valued = {"out",      "method",     "exclude",   "units",
                   "columns",  "rate",       "delimiter", "coefficients",
                   "jobs",     "list",       "pool",      "summary",
                   "ggir-csv", "extensions", "threads",   "corrected-format"};
    for (const NumberOption& n : numberOptions())
        spec.valued.insert(std::string(n.name));
    spec.flags = {"quiet",        "keep-repeated",
                  "ggir-windows", "no-temperature",
                  "help",         "corrected",
                  "gzip",         "force-identity",
                  "force",        "recursive",
                  "report",       "keep-personal-metadata",
                  "any-device",   "ggir-csv-accepted-only",
                  "still-points"};
    spec.repeatable = {"list", "pool"};
    spec.shorts = {{'o', "out"}, {'j', "jobs"}, {'q', "quiet"}, {'h', "help"}, {'f', "force"}};
    const Arguments a(args, spec);
    if (a.has("help")) {
        std::cout << calibrateHelp();
        return kExitOk;
    }
    PipelineOptions options = parseOptions(a);
    if (a.has("coefficients")) {
        options.coefficientsFile = a.text("coefficients", "");
        std::error_code ec;
        if (!std::filesystem::is_regular_file(options.coefficientsFile, ec) &&
            !std::filesystem::is_directory(options.coefficientsFile, ec))
            throw UsageError("--coefficients: " + options.coefficientsFile +
                             " is neither a file nor a folder");
        // Absolute in the result's options, so that the study view, started anywhere,
        // opens the recording with the same file.
        options.coefficientsFile = canonicalInputPath(options.coefficientsFile);
    }
    for (const std::string& table : a.all("pool")) {
        std::error_code ec;
        if (!std::filesystem::is_regular_file(table, ec))
            throw UsageError("--pool: " + table + " is not a file");
        options.poolTables.push_back(canonicalInputPath(table));
    }
    if (!options.poolTables.empty() && !options.coefficientsFile.empty())
        throw UsageError(
            "--pool and --coefficients exclude each other: fit on pooled still windows, or apply "
            "given "
            "coefficients");
    options.anyDevice = a.has("any-device");
    if (options.anyDevice && options.coefficientsFile.empty() && options.poolTables.empty())
        throw UsageError("--any-device goes with --coefficients or --pool");
    BatchOptions batch;
    batch.corrected = a.has("corrected") || a.has("gzip") || a.has("corrected-format");
    const std::string format = a.text("corrected-format", "csv");
    if (format == "npy" || format == "hdf5") {
        if (a.has("gzip"))
            throw UsageError("--gzip compresses the CSV; " + format +
                             " is written uncompressed (numpy.load cannot read a compressed "
                             ".npy, and an HDF5 file is binary already)");
        batch.correctedFormat = format == "npy" ? CorrectedFormat::Npy : CorrectedFormat::Hdf5;
    } else if (format == "csv") {
        batch.correctedFormat = a.has("gzip") ? CorrectedFormat::CsvGzip : CorrectedFormat::Csv;
    } else {
        throw UsageError("--corrected-format is csv, npy or hdf5, not '" + format + "'");
    }
    batch.forceIdentity = a.has("force-identity");
    // Loaded only when asked, before any work: the command line itself has no Qt or VTK.
    std::unique_ptr<ReportWriter> reportWriter;
    if (a.has("report")) {
        try {
            reportWriter = std::make_unique<ReportWriter>();
        } catch (const Error& e) {
            std::cerr << "accelcal-cli: error: " << e.what() << "\n";
            return kExitFileFailed;
        }
        batch.report = reportWriter.get();
    }
    batch.stillPoints = a.has("still-points");
    batch.force = a.has("force");
    batch.quiet = a.has("quiet");
    batch.keepPersonalMetadata = a.has("keep-personal-metadata");
    batch.tables.ggirAcceptedOnly = a.has("ggir-csv-accepted-only");
    const long long jobs = a.integer("jobs", 1);
    if (jobs < 1 || jobs > 256) throw UsageError("--jobs must be from 1 to 256");
    batch.jobs = static_cast<int>(jobs);
    const long long threads = a.integer("threads", 0);
    if (a.has("threads") && (threads < 1 || threads > 256))
        throw UsageError("--threads must be from 1 to 256");
    // Each job reads with its share of the cores, so that --jobs 2 does not run 4 threads on 2.
    options.read.threads = a.has("threads") ? static_cast<int>(threads)
                                            : std::max(1, readThreads(ReadOptions{}) / batch.jobs);
    batch.tables.summaryName = a.text("summary", batch.tables.summaryName);
    batch.tables.ggirName = a.text("ggir-csv", batch.tables.ggirName);
    for (const std::string& name : {batch.tables.summaryName, batch.tables.ggirName}) {
        if (name.empty() || name.find('/') != std::string::npos)
            throw UsageError(
                "--summary and --ggir-csv take a file name (written in --out DIR), not '" + name +
                "'");
        if (name.size() >= std::string(kResultSuffix).size() &&
            name.compare(name.size() - std::string(kResultSuffix).size(), std::string::npos,
                         kResultSuffix) == 0)
            throw UsageError("'" + name + "' is named like a result (" + kResultSuffix +
                             "): choose another name");
    }
    const std::vector<std::string> lists = a.all("list");
    InputOptions inputOptions;
    inputOptions.recursive = a.has("recursive");
    if (a.has("extensions")) inputOptions.extensions = parseExtensions(a.text("extensions", ""));
    const Inputs found = expandInputs(a.positional(), lists, inputOptions);
    const std::vector<std::string> inputs = withoutRepeats(found.recordings);
    if (inputs.empty())
        throw UsageError(a.positional().empty() && lists.empty()
                             ? "calibrate needs at least one FILE"
                             : "no recordings found in the inputs given");
    if (!a.has("out"))
        throw UsageError(
            "calibrate needs --out DIR: results are never written next to the inputs unasked");
    batch.outDir = a.text("out", "");
    refuseOverlappingPaths(inputs, batch, options);
    std::error_code ec;
    std::filesystem::create_directories(batch.outDir, ec);
    if (ec || !std::filesystem::is_directory(batch.outDir)) {
        std::cerr << "accelcal-cli: " << batch.outDir << ": cannot create the output folder"
                  << (ec ? ": " + ec.message() : "") << "\n";
        return kExitFileFailed;
    }
    interrupted = false;
    catchStopSignals(true);
    std::unique_ptr<FolderLock> runLock;
    try {
        runLock = std::make_unique<FolderLock>(batch.outDir, FolderLock::Kind::Run);
    } catch (const Error& e) {
        catchStopSignals(false);
        std::cerr << "accelcal-cli: error: " << e.what() << "\n";
        return kExitFileFailed;
    }
    if (!runLock->removedPartials().empty() && !batch.quiet)
        std::cerr << "accelcal-cli: removed " << runLock->removedPartials().size()
                  << " unfinished file(s) an interrupted run left in " << batch.outDir << "\n";
    ProgressLine progress(!batch.quiet);
    std::vector<FileOutcome> outcomes = runBatch(inputs, options, batch, progress, interrupted);
    for (const SkippedInput& skipped : found.skipped) {
        FileOutcome o;
        o.input = skipped.path;
        o.status = FileStatus::NotRecording;
        o.message = skipped.why;
        if (!batch.quiet) std::cout << o.input << ": skipped, " << o.message << "\n";
        outcomes.push_back(std::move(o));
    }
    std::map<FileStatus, int> count;
    for (const FileOutcome& o : outcomes)
        ++count[o.status];
    const std::filesystem::path out = batch.outDir;
    int tablesFailed = 0;
    try {
        // Rebuilt from every result in the folder, after a Ctrl-C too: no row is lost.
        const StudyTables tables = writeStudyTables(batch.outDir, outcomes, batch.tables);
        reportTableWarnings(tables, batch.tables);
    } catch (const Error& e) {
        std::cerr << "accelcal-cli: error: " << e.what() << "\n";
        tablesFailed = 1;
    }
    runLock.reset();
    catchStopSignals(false);
    if (tablesFailed) return kExitFileFailed;
    if (!batch.quiet && (outcomes.size() > 1 || interrupted))
        std::cout << outcomes.size() << " files: " << count[FileStatus::Calibrated]
                  << " calibrated, " << count[FileStatus::Refused] << " refused, "
                  << count[FileStatus::Skipped] << " up to date, " << count[FileStatus::Failed]
                  << " failed"
                  << (count[FileStatus::NotRecording]
                          ? ", " + std::to_string(count[FileStatus::NotRecording]) +
                                " skipped (not recordings)"
                          : "")
                  << (count[FileStatus::Cancelled]
                          ? ", " + std::to_string(count[FileStatus::Cancelled]) + " interrupted"
                          : "")
                  << "; summary in " << (out / batch.tables.summaryName).string() << "\n";
    if (interrupted) return kExitInterrupted;
    return count[FileStatus::Failed] ? kExitFileFailed : kExitOk;
}

}  // namespace accelcal::cli
