// Progress on stderr, only when stderr is a terminal: one line, rewritten in place at
// most ten times a second, cleared when the work ends.
#pragma once

#include <chrono>
#include <string>
#include <string_view>

#include "accelcal/progress.h"

namespace accelcal::cli {

class ProgressLine {
public:
    explicit ProgressLine(bool enabled);
    ~ProgressLine();
    /// A Progress whose reports are shown prefixed by label.
    Progress progressFor(std::string label);
    void clear();

private:
    void show(double fraction, std::string_view step);
    bool enabled_;
    bool shown_ = false;
    std::string label_;
    std::chrono::steady_clock::time_point last_{};
};

}  // namespace accelcal::cli
