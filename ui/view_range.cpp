// SPDX-License-Identifier: GPL-3.0-or-later
#include "view_range.h"

#include <algorithm>

namespace accelcal::ui {

namespace {
constexpr double kShortestSpanS = 0.2;
}

void ViewRange::setFull(double startS, double endS) {
    fullStart_ = startS;
    fullEnd_ = std::max(endS, startS + kShortestSpanS);
    start_ = fullStart_;
    end_ = fullEnd_;
    emit changed();
}

void ViewRange::show(double startS, double endS) {
    double span = std::clamp(endS - startS, kShortestSpanS, fullEnd_ - fullStart_);
    double start = std::clamp(startS, fullStart_, fullEnd_ - span);
    if (start == start_ && start + span == end_) return;
    start_ = start;
    end_ = start + span;
    emit changed();
}

void ViewRange::zoomAround(double timeS, double factor) {
    const double t = std::clamp(timeS, start_, end_);
    show(t - (t - start_) * factor, t + (end_ - t) * factor);
}

void ViewRange::pan(double deltaS) {
    show(start_ + deltaS, end_ + deltaS);
}

}  // namespace accelcal::ui
