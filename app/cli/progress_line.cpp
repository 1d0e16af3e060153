#include "progress_line.h"

#include <unistd.h>

#include <cstdio>

namespace accelcal::cli {

ProgressLine::ProgressLine(bool enabled) : enabled_(enabled && ::isatty(STDERR_FILENO)) {}

ProgressLine::~ProgressLine() { clear(); }

Progress ProgressLine::progressFor(std::string label) {
    label_ = std::move(label);
    Progress p;
    if (enabled_) p.report = [this](double f, std::string_view step) { show(f, step); };
    return p;
}

void ProgressLine::show(double fraction, std::string_view step) {
    const auto now = std::chrono::steady_clock::now();
    if (shown_ && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    std::fprintf(stderr, "\r\033[K%s: %.*s %3.0f%%", label_.c_str(), static_cast<int>(step.size()),
                 step.data(), fraction * 100);
    std::fflush(stderr);
    shown_ = true;
}

void ProgressLine::clear() {
    if (!shown_) return;
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
    shown_ = false;
}

}  // namespace accelcal::cli
