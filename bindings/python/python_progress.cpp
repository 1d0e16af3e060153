// SPDX-License-Identifier: GPL-3.0-or-later
#include "python_progress.h"

#include <cmath>

namespace py = pybind11;

namespace accelcal::python {

ProgressBridge::ProgressBridge(py::object callback) : callback_(std::move(callback)) {
    progress_.report = [this](double fraction, std::string_view step) { report(fraction, step); };
    progress_.cancel = &cancel_;
}

ProgressBridge::~ProgressBridge() {
    // The stored error holds Python references: released with the GIL (the bridge is
    // destroyed in the binding, where the GIL is held).
    error_.reset();
}

void ProgressBridge::report(double fraction, std::string_view step) {
    if (cancel_.load()) return;
    const bool newStep = step != lastStep_;
    if (!newStep && std::abs(fraction - lastFraction_) < 0.01 && fraction < 1) return;
    lastFraction_ = fraction;
    lastStep_ = std::string(step);
    py::gil_scoped_acquire gil;
    try {
        if (PyErr_CheckSignals() != 0) throw py::error_already_set();  // Ctrl-C
        if (!callback_.is_none()) callback_(fraction, py::str(lastStep_));
    } catch (py::error_already_set& e) {
        error_ = std::make_unique<py::error_already_set>(std::move(e));
        cancel_.store(true);
    }
}

void ProgressBridge::rethrow() {
    if (!error_) return;
    std::unique_ptr<py::error_already_set> e = std::move(error_);
    throw *e;
}

}  // namespace accelcal::python
