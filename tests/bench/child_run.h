// SPDX-License-Identifier: GPL-3.0-or-later
// A command run as its own process, as a user runs it: wall time, peak memory, exit
// status. The benchmarks time accelcal-cli this way.
#pragma once

#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <vector>

namespace accelcal::bench {

struct ChildRun {
    double wallS = 0;
    double peakMb = 0;
    int status = -1;  // the exit status; -1 when killed
};

inline ChildRun runChild(const std::vector<std::string>& args) {
    std::vector<char*> argv;
    for (const auto& a : args)
        argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    const auto start = std::chrono::steady_clock::now();
    const pid_t pid = fork();
    if (pid == 0) {
        execv(argv[0], argv.data());
        _exit(127);
    }
    int status = 0;
    struct rusage usage {};
    wait4(pid, &status, 0, &usage);
    return {std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count(),
            usage.ru_maxrss / 1024.0, WIFEXITED(status) ? WEXITSTATUS(status) : -1};
}

}  // namespace accelcal::bench
