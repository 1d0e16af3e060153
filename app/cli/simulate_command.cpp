// SPDX-License-Identifier: GPL-3.0-or-later
#include <iostream>
#include <string>

#include "accelcal/error.h"
#include "accelcal/output_file.h"
#include "accelcal/result_json.h"
#include "accelcal/simulate.h"
#include "arguments.h"
#include "commands.h"
#include "progress_line.h"

namespace accelcal::cli {

const char* const kSimulateHelp = R"(usage: accelcal-cli simulate [options] OUT.csv[.gz]|OUT.cwa

Writes a realistic synthetic recording with a known miscalibration, and its truth
as OUT.truth.json: days of wear with sleep, rests, walking and non-wear, sensor
noise and a daily temperature cycle. The same seed gives the same recording.
OUT.cwa is an Axivity AX3 file (packed, 1/256 g, the temperature per block).

  --days D                     length in days (default 3)
  --rate HZ                    sample rate (default 30; 100 for .cwa, which
                               holds 6.25 * 2^k Hz: 12.5, 25, 50, 100, 200...)
  --seed S                     random seed (default 1)
  --noise MG                   sensor noise SD per axis in mg (default 4)
  --non-wear H                 hours off the wrist per day (default 1.5)
  --offset X,Y,Z               true offsets in g (default -0.025,0.018,0.032)
  --scale X,Y,Z                true scales (default 1.021,0.985,1.012)
  --temperature-coefficient X,Y,Z
                               true slopes in g/°C (default 0.0008,-0.0005,0.0012)
  --reference-temperature C    temperature of the slopes' zero (default 25)
  --no-temperature             write no temperature column (the sensor still drifts)
  --quiet                      no progress

The model: true = (raw + offset) * scale + (T - reference) * coefficient.
)";

namespace {
// The .cwa rate when none is asked for: the AX3's usual setting.
constexpr double kCwaDefaultRateHz = 100;

std::string truthPath(std::string out) {
    for (const char* ext : {".gz", ".csv", ".cwa"})
        if (out.size() > std::string(ext).size() && out.ends_with(ext))
            out.resize(out.size() - std::string(ext).size());
    return out + ".truth.json";
}
}  // namespace

int runSimulate(const std::vector<std::string>& args) {
    ArgumentSpec spec;
    spec.valued = {"days",
                   "rate",
                   "seed",
                   "noise",
                   "non-wear",
                   "offset",
                   "scale",
                   "temperature-coefficient",
                   "reference-temperature"};
    spec.flags = {"no-temperature", "quiet", "help"};
    spec.shorts = {{'q', "quiet"}, {'h', "help"}};
    const Arguments a(args, spec);
    if (a.has("help")) {
        std::cout << kSimulateHelp;
        return kExitOk;
    }
    if (a.positional().size() != 1) throw UsageError("simulate needs exactly one OUT file");
    SimulationOptions o;
    o.days = a.positiveNumber("days", o.days);
    const std::string out = a.positional()[0];
    if (simulatedFormFor(out) == SimulatedForm::None)
        throw UsageError("simulate writes OUT.csv, OUT.csv.gz or OUT.cwa, not " + out);
    o.rateHz = a.positiveNumber(
        "rate", simulatedFormFor(out) == SimulatedForm::Cwa ? kCwaDefaultRateHz : o.rateHz);
    const long long seed = a.integer("seed", 1);
    if (seed < 0) throw UsageError("--seed must not be negative");
    o.seed = static_cast<std::uint64_t>(seed);
    o.noiseSdG = a.number("noise", 4) / 1000;
    if (o.noiseSdG < 0) throw UsageError("--noise must not be negative");
    o.nonWearHoursPerDay = a.number("non-wear", o.nonWearHoursPerDay);
    if (o.nonWearHoursPerDay < 0 || o.nonWearHoursPerDay > 6)
        throw UsageError("--non-wear must be between 0 and 6 hours");
    o.truth.offsetG = a.triple("offset", o.truth.offsetG);
    o.truth.scale = a.triple("scale", o.truth.scale);
    o.truth.temperatureCoefficientGPerC =
        a.triple("temperature-coefficient", o.truth.temperatureCoefficientGPerC);
    o.truth.referenceTemperatureC =
        a.number("reference-temperature", o.truth.referenceTemperatureC);
    o.temperature = !a.has("no-temperature");
    for (double s : o.truth.scale)
        if (!(s > 0)) throw UsageError("--scale values must be positive");

    try {
        ProgressLine progress(!a.has("quiet"));
        const SimulationSummary summary = writeSimulated(o, out, progress.task(0, out));
        progress.clear();
        const std::string truth = truthPath(out);
        writeFileAtomically(truth, simulationTruthToJson(o, summary));
        if (!a.has("quiet"))
            std::cout << "wrote " << out << " (" << summary.samples << " samples) and " << truth
                      << "\n";
    } catch (const Error& e) {
        std::cerr << "accelcal-cli: error: " << e.what() << "\n";
        return kExitFileFailed;
    }
    return kExitOk;
}

}  // namespace accelcal::cli
