// SPDX-License-Identifier: GPL-3.0-or-later
#include "background_task.h"

#include <QElapsedTimer>
#include <QThread>

#include <utility>

#include "accelcal/error.h"

namespace accelcal::ui {

BackgroundTask::BackgroundTask(QObject* parent) : QObject(parent) {}

BackgroundTask::~BackgroundTask() {
    stop();
}

void BackgroundTask::stop() {
    cancel();
    if (thread_) {
        thread_->wait();
        delete thread_;
        thread_ = nullptr;
    }
}

bool BackgroundTask::running() const {
    return state_ && !state_->done;
}

std::any BackgroundTask::takeResult() {
    if (!state_ || !state_->done) return {};
    return std::exchange(state_->result, {});
}

void BackgroundTask::cancel() {
    if (state_) state_->cancel = true;
}

bool BackgroundTask::start(Work work) {
    if (running()) return false;
    if (thread_) {
        thread_->wait();
        delete thread_;
    }
    state_ = std::make_shared<State>();
    auto state = state_;
    thread_ = QThread::create([this, work = std::move(work), state] {
        Progress progress;
        progress.cancel = &state->cancel;
        QElapsedTimer sinceReport;
        sinceReport.start();
        progress.report = [this, &sinceReport](double fraction, std::string_view step) {
            if (sinceReport.elapsed() < 50 && fraction < 1) return;
            sinceReport.restart();
            emit progressed(fraction,
                            QString::fromUtf8(step.data(), static_cast<int>(step.size())));
        };
        bool ok = false, cancelled = false;
        QString error;
        try {
            state->result = work(progress);
            ok = true;
        } catch (const Cancelled&) {
            cancelled = true;
        } catch (const std::exception& e) {
            error = QString::fromUtf8(e.what());
        }
        state->done = true;
        emit finished(ok, cancelled, error);
    });
    thread_->start();
    return true;
}

}  // namespace accelcal::ui
