// SPDX-License-Identifier: GPL-3.0-or-later
// Progress on stderr, only when stderr is a terminal: one line, rewritten in place at
// most ten times a second, cleared when the work ends. Files calibrated at once (--jobs)
// share the line; print() writes result lines without tearing it. Thread-safe.
#pragma once

#include <chrono>
#include <cstdio>
#include <map>
#include <mutex>
#include <string>
#include <string_view>

#include "accelcal/progress.h"

namespace accelcal::cli {

class ProgressLine {
public:
    explicit ProgressLine(bool enabled);
    ~ProgressLine();
    /// A Progress for one task (slot: which worker), shown as "label: step 40%".
    Progress task(int slot, std::string label, const std::atomic<bool>* cancel = nullptr);
    void taskDone(int slot);
    /// Shown first as "[done/total]" when total > 1.
    void setCounts(std::size_t done, std::size_t total);
    /// One line to out (stdout or stderr), above the progress line.
    void print(std::FILE* out, const std::string& line);
    void clear();

private:
    struct Task {
        std::string label;
        std::string step;
        double fraction = 0;
    };
    void update(int slot, double fraction, std::string_view step);
    void eraseLine();  // callers hold mutex_
    void draw();       // callers hold mutex_
    const bool enabled_;
    std::mutex mutex_;
    std::map<int, Task> tasks_;
    std::size_t done_ = 0, total_ = 0;
    bool shown_ = false;
    std::chrono::steady_clock::time_point last_{};
};

}  // namespace accelcal::cli
