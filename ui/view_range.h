// SPDX-License-Identifier: GPL-3.0-or-later
// The stretch of time the plots show, shared by the time-aligned plots: zoom, pan and
// reset act on it, and every plot follows it. Times in seconds on the recording's clock.
#pragma once

#include <QObject>

namespace accelcal::ui {

class ViewRange : public QObject {
    Q_OBJECT
public:
    explicit ViewRange(QObject* parent = nullptr) : QObject(parent) {}

    double fullStartS() const { return fullStart_; }
    double fullEndS() const { return fullEnd_; }
    double startS() const { return start_; }
    double endS() const { return end_; }
    double spanS() const { return end_ - start_; }

    /// A new recording: the full range, shown whole.
    void setFull(double startS, double endS);
    /// Shows [startS, endS), kept inside the full range and no shorter than 0.2 s.
    void show(double startS, double endS);
    /// Zooms by factor (< 1 zooms in) keeping the time under the cursor in place.
    void zoomAround(double timeS, double factor);
    void pan(double deltaS);
    void reset() { show(fullStart_, fullEnd_); }

signals:
    void changed();

private:
    double fullStart_ = 0, fullEnd_ = 1, start_ = 0, end_ = 1;
};

}  // namespace accelcal::ui
