// SPDX-License-Identifier: GPL-3.0-or-later
// Long work from Python runs without the GIL; this bridge hands its progress to a Python
// callback (with the GIL, at most every 1 % or at a new step) and turns Ctrl-C, or an
// exception the callback raises, into the core's cancellation. After the work, rethrow()
// raises that Python error in place of the core's Cancelled.
#pragma once

#include <pybind11/pybind11.h>

#include <atomic>
#include <memory>
#include <string>

#include "accelcal/progress.h"

namespace accelcal::python {

class ProgressBridge {
public:
    explicit ProgressBridge(pybind11::object callback);
    ~ProgressBridge();
    /// For the core; valid while the bridge lives.
    const Progress& progress() const { return progress_; }
    /// With the GIL held: raises the Python error that stopped the work, if one did.
    void rethrow();

private:
    void report(double fraction, std::string_view step);

    pybind11::object callback_;
    std::atomic<bool> cancel_{false};
    Progress progress_;
    double lastFraction_ = -1;
    std::string lastStep_;
    std::unique_ptr<pybind11::error_already_set> error_;
};

}  // namespace accelcal::python
