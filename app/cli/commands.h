// SPDX-License-Identifier: GPL-3.0-or-later
// The subcommands of accelcal-cli. Each parses its own options and returns the exit
// status: 0 all went well, 1 some file failed, 2 the command line was wrong, 130 interrupted.
#pragma once

#include <string>
#include <vector>

namespace accelcal::cli {

constexpr int kExitOk = 0;
constexpr int kExitFileFailed = 1;
constexpr int kExitUsage = 2;
constexpr int kExitInterrupted = 130;  // as a shell reports SIGINT

int runCalibrate(const std::vector<std::string>& args);
int runSimulate(const std::vector<std::string>& args);
int runSummarize(const std::vector<std::string>& args);

std::string calibrateHelp();
extern const char* const kSimulateHelp;
extern const char* const kSummarizeHelp;

}  // namespace accelcal::cli
