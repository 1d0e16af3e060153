#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>

#include "accelcal/error.h"
#include "accelcal/output_file.h"
#include "accelcal/pipeline.h"
#include "accelcal/result_json.h"
#include "arguments.h"
#include "commands.h"
#include "progress_line.h"

namespace accelcal::cli {

const char* const kCalibrateHelp = R"(usage: accelcal-cli calibrate [options] FILE... --out DIR

Calibrates each recording and writes DIR/<file name>.calibration.json. A file
that fails is reported on stderr (one line naming it) and the others go on.

Output
  --out DIR            folder for the results (created when missing)
  --quiet              no progress, no summary lines
Still windows
  --window S           window length in seconds (default 10)
  --threshold MG       still when the SD of every axis is below this, in mg (13)
  --guard G            ... and |mean| of every axis below this, in g (2)
  --min-sd MG          ... and the SD of every axis at least this, in mg (0: off)
  --keep-repeated      keep windows identical to the one before (dropped by default)
Fit and acceptance
  --method M           robust | converged | ggir (default robust)
  --no-temperature     fit no temperature terms
  --accept-mg MG       accept only when the error after is below this (10)
  --min-still N        still windows needed (10)
  --sphere G           every axis needs still means below -G and above +G (0.3)
CSV input
  --units U            auto | g | m/s2 (auto: from the median vector magnitude)
  --columns LIST       1-based positions, e.g. time=1,x=2,y=3,z=4,temperature=5;
                       time=none for files without times, temperature=none
  --rate HZ            sample rate, for files without times
  --delimiter C        , or ; or tab (default: detected)

Exit status: 0 when every file was processed (a refused calibration is a
result), 1 when some file could not be, 2 when the command line is wrong.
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

std::string resultName(const std::string& input) {
    return std::filesystem::path(input).filename().string() + ".calibration.json";
}

}  // namespace

int runCalibrate(const std::vector<std::string>& args) {
    const Arguments a(args,
                      {"out", "window", "threshold", "guard", "min-sd", "method", "accept-mg",
                       "min-still", "sphere", "units", "columns", "rate", "delimiter"},
                      {"quiet", "keep-repeated", "no-temperature", "help"});
    if (a.has("help")) {
        std::cout << kCalibrateHelp;
        return kExitOk;
    }
    const PipelineOptions options = parseOptions(a);
    if (a.positional().empty()) throw UsageError("calibrate needs at least one FILE");
    if (!a.has("out")) throw UsageError("calibrate needs --out DIR: results are never written next to the inputs unasked");
    const std::filesystem::path outDir = a.text("out", "");
    std::error_code ec;
    std::filesystem::create_directories(outDir, ec);
    if (ec || !std::filesystem::is_directory(outDir)) {
        std::cerr << "accelcal-cli: " << outDir.string() << ": cannot create the output folder"
                  << (ec ? ": " + ec.message() : "") << "\n";
        return kExitFileFailed;
    }
    const bool quiet = a.has("quiet");
    ProgressLine progress(!quiet);
    std::map<std::string, std::string> owners;  // result name -> input, to avoid overwrites
    int failed = 0, accepted = 0, refused = 0;
    const std::size_t n = a.positional().size();
    for (std::size_t i = 0; i < n; ++i) {
        const std::string& file = a.positional()[i];
        const std::string name = resultName(file);
        const std::string out = (outDir / name).string();
        try {
            if (auto [it, fresh] = owners.emplace(name, file); !fresh)
                throw Error(file, "", "its result would overwrite that of " + it->second,
                            "give files with different names, or run them into different folders");
            const std::string label = "[" + std::to_string(i + 1) + "/" + std::to_string(n) + "] " +
                                      std::filesystem::path(file).filename().string();
            const FileCalibration c = calibrateFile(file, options, progress.progressFor(label));
            writeFileAtomically(out, resultToJson(c));
            progress.clear();
            (c.result.accepted ? accepted : refused)++;
            if (!quiet)
                std::cout << file << ": " << c.result.briefReport() << " -> " << out << "\n"
                          << std::flush;
        } catch (const Error& e) {
            progress.clear();
            ++failed;
            std::cerr << "accelcal-cli: error: " << (e.file().empty() ? file + ": " : "") << e.what() << "\n";
        } catch (const std::exception& e) {
            progress.clear();
            ++failed;
            std::cerr << "accelcal-cli: error: " << file << ": " << e.what() << "\n";
        }
    }
    if (!quiet && n > 1)
        std::cout << n << " files: " << accepted << " accepted, " << refused << " refused, "
                  << failed << " failed; results in " << outDir.string() << "\n";
    return failed ? kExitFileFailed : kExitOk;
}

}  // namespace accelcal::cli
