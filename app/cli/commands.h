// The subcommands of accelcal-cli. Each parses its own options and returns the exit
// status: 0 all went well, 1 some file failed, 2 the command line was wrong.
#pragma once

#include <string>
#include <vector>

namespace accelcal::cli {

constexpr int kExitOk = 0;
constexpr int kExitFileFailed = 1;
constexpr int kExitUsage = 2;

int runCalibrate(const std::vector<std::string>& args);
int runSimulate(const std::vector<std::string>& args);

extern const char* const kCalibrateHelp;
extern const char* const kSimulateHelp;

}  // namespace accelcal::cli
