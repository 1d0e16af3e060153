// SPDX-License-Identifier: GPL-3.0-or-later
// Long work off the GUI thread: a task runs a function on a thread of its own, reports
// its progress (at most 20 times a second) and can be cancelled; the GUI thread gets
// the end through a signal and then takes the function's result. The function works on
// copies and returns what it made: it writes nothing of its owner's and touches no widget.
#pragma once

#include <QObject>
#include <QString>

#include <any>
#include <atomic>
#include <functional>
#include <memory>

#include "accelcal/progress.h"

class QThread;

namespace accelcal::ui {

class BackgroundTask : public QObject {
    Q_OBJECT
public:
    /// Returns its result (empty for none), taken with takeResult() after finished(ok).
    using Work = std::function<std::any(const Progress& progress)>;

    explicit BackgroundTask(QObject* parent = nullptr);
    ~BackgroundTask() override;  // stop()

    /// Starts work; false (and nothing started) when a task is still running.
    bool start(Work work);
    void cancel();
    /// Cancels and waits until the work has returned (its owner's destructor calls it
    /// before the members the work writes are destroyed).
    void stop();
    bool running() const;
    /// The last work's result, on the GUI thread once finished() has arrived (empty when
    /// it failed or was cancelled). Moves it out.
    std::any takeResult();

signals:
    void progressed(double fraction, const QString& step);
    /// ok: the work returned; cancelled: it stopped on cancel(); otherwise error says why.
    void finished(bool ok, bool cancelled, const QString& error);

private:
    struct State {
        std::atomic<bool> cancel{false};
        std::atomic<bool> done{false};  // the work has returned (the thread is ending)
        std::any result;                // written by the work's thread before done
    };
    QThread* thread_ = nullptr;
    std::shared_ptr<State> state_;
};

}  // namespace accelcal::ui
