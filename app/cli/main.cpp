// SPDX-License-Identifier: GPL-3.0-or-later
// accelcal-cli: calibrate recordings, or simulate one, from the command line.
#include <iostream>
#include <string>
#include <vector>

#include "accelcal/version.h"
#include "arguments.h"
#include "commands.h"

namespace {
const char* const kHelp = R"(usage: accelcal-cli COMMAND [options]

Auto-calibration of accelerometer recordings (van Hees et al. 2014).

Commands
  calibrate INPUT... --out DIR  fit (or apply given coefficients), write a JSON
                                result per file, a summary, and corrected data
  summarize DIR                 one summary of the results in DIR
  simulate OUT.csv              write a synthetic recording with a known truth

  accelcal-cli COMMAND --help   the options of a command
  accelcal-cli --version        the version
)";
}  // namespace

int main(int argc, char** argv) {
    using namespace accelcal::cli;
    std::vector<std::string> args(argv + 1, argv + argc);
    if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
        std::cout << kHelp;
        return args.empty() ? kExitUsage : kExitOk;
    }
    if (args[0] == "--version") {
        std::cout << "accelcal-cli " << ACCELCAL_VERSION << "\n";
        return kExitOk;
    }
    const std::string command = args[0];
    args.erase(args.begin());
    try {
        if (command == "calibrate") return runCalibrate(args);
        if (command == "simulate") return runSimulate(args);
        if (command == "summarize") return runSummarize(args);
        throw UsageError("unknown command '" + command + "'");
    } catch (const UsageError& e) {
        std::cerr << "accelcal-cli: " << e.what() << "\n(see accelcal-cli "
                  << (command == "calibrate" || command == "simulate" || command == "summarize"
                          ? command + " "
                          : "")
                  << "--help)\n";
        return kExitUsage;
    }
}
