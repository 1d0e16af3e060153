// SPDX-License-Identifier: GPL-3.0-or-later
#include "progress_line.h"

#include <unistd.h>

namespace accelcal::cli {

ProgressLine::ProgressLine(bool enabled) : enabled_(enabled && ::isatty(STDERR_FILENO)) {}

ProgressLine::~ProgressLine() {
    clear();
}

Progress ProgressLine::task(int slot, std::string label, const std::atomic<bool>* cancel) {
    {
        std::lock_guard lock(mutex_);
        tasks_[slot] = Task{std::move(label), "", 0};
    }
    Progress p;
    p.cancel = cancel;
    if (enabled_)
        p.report = [this, slot](double f, std::string_view step) { update(slot, f, step); };
    return p;
}

void ProgressLine::taskDone(int slot) {
    std::lock_guard lock(mutex_);
    tasks_.erase(slot);
}

void ProgressLine::setCounts(std::size_t done, std::size_t total) {
    std::lock_guard lock(mutex_);
    done_ = done;
    total_ = total;
}

void ProgressLine::update(int slot, double fraction, std::string_view step) {
    std::lock_guard lock(mutex_);
    Task& t = tasks_[slot];
    t.fraction = fraction;
    t.step.assign(step);
    const auto now = std::chrono::steady_clock::now();
    if (shown_ && now - last_ < std::chrono::milliseconds(100)) return;
    last_ = now;
    draw();
}

void ProgressLine::draw() {
    std::string line =
        total_ > 1 ? "[" + std::to_string(done_) + "/" + std::to_string(total_) + "] " : "";
    bool first = true;
    for (const auto& [slot, t] : tasks_) {
        char percent[16];
        std::snprintf(percent, sizeof percent, " %3.0f%%", t.fraction * 100);
        line += (first ? "" : " | ") + t.label + ": " + t.step + percent;
        first = false;
    }
    std::fprintf(stderr, "\r\033[K%s", line.c_str());
    std::fflush(stderr);
    shown_ = true;
}

void ProgressLine::eraseLine() {
    if (!shown_) return;
    std::fprintf(stderr, "\r\033[K");
    std::fflush(stderr);
    shown_ = false;
}

void ProgressLine::print(std::FILE* out, const std::string& line) {
    std::lock_guard lock(mutex_);
    eraseLine();
    std::fputs(line.c_str(), out);
    std::fputc('\n', out);
    std::fflush(out);
}

void ProgressLine::clear() {
    std::lock_guard lock(mutex_);
    eraseLine();
}

}  // namespace accelcal::cli
