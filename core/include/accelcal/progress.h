// SPDX-License-Identifier: GPL-3.0-or-later
// Long work (reading, features, exports) reports progress and can be cancelled: the
// caller passes a Progress; the UI runs the work in a worker thread.
#pragma once

#include <atomic>
#include <functional>
#include <string_view>

namespace accelcal {

struct Progress {
    /// Called with a fraction 0..1 and a short label of the current step ("reading").
    std::function<void(double fraction, std::string_view step)> report;
    /// When set and true, the work stops by throwing Cancelled.
    const std::atomic<bool>* cancel = nullptr;

    void update(double fraction, std::string_view step) const {
        if (report) report(fraction, step);
    }
    /// Throws Cancelled when cancellation was asked for.
    void checkCancel() const;
};

}  // namespace accelcal
