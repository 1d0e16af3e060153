#include "session.h"

namespace accelcal::ui {

Session::Session(QObject* parent) : QObject(parent), features_(std::make_shared<FeatureSet>()) {
    connect(&task_, &BackgroundTask::progressed, this, &Session::progressed);
    connect(&task_, &BackgroundTask::finished, this, &Session::finishTask);
}

void Session::open(const QString& path) {
    if (task_.running()) {
        emit loadFailed(path, tr("another file is still being read"));
        return;
    }
    job_ = Job::Load;
    pendingPath_ = path;
    const std::string file = path.toStdString();
    const FeatureOptions options = featureOptions_;
    task_.start([this, file, options](const Progress& progress) {
        loaded_ = loadRecording(file, ReadOptions{}, options, progress);
    });
    emit busyChanged(true, tr("Reading %1").arg(path));
}

void Session::setWindowS(double seconds) {
    if (seconds == featureOptions_.windowS) return;
    featureOptions_.windowS = seconds;
    if (!recording_) return;
    if (task_.running()) return;  // recomputed when the current task ends
    job_ = Job::Features;
    auto recording = recording_;
    const FeatureOptions options = featureOptions_;
    task_.start([this, recording, options](const Progress& progress) {
        recomputed_ = std::make_shared<FeatureSet>(recomputeFeatures(*recording, options, progress));
    });
    emit busyChanged(true, tr("Computing %1 s windows").arg(seconds));
}

void Session::cancel() { task_.cancel(); }

void Session::finishTask(bool ok, bool cancelled, const QString& error) {
    const Job job = job_;
    job_ = Job::None;
    emit busyChanged(false, QString());
    if (job == Job::Load) {
        if (ok) {
            recording_ = std::move(loaded_);
            features_ = std::shared_ptr<const FeatureSet>(recording_, &recording_->features);
            path_ = pendingPath_;
            select();
            emit recordingChanged();
            emit selectionChanged();
        } else if (!cancelled) {
            emit loadFailed(pendingPath_, error);  // the previous recording stays
        }
        loaded_.reset();
    } else if (job == Job::Features) {
        if (ok) {
            features_ = std::move(recomputed_);
            select();
            emit featuresChanged();
            emit selectionChanged();
        }
        recomputed_.reset();
    }
    // The window length may have changed while another task ran.
    if (recording_ && features_->windowS != featureOptions_.windowS && !task_.running()) {
        const double wanted = featureOptions_.windowS;
        featureOptions_.windowS = features_->windowS;
        setWindowS(wanted);
    }
}

void Session::setThresholdMg(double mg) {
    const double g = mg / 1000.0;
    if (g == stillness_.sdThresholdG || !(g > 0)) return;
    stillness_.sdThresholdG = g;
    select();
    emit selectionChanged();
}

void Session::setGuardG(double g) {
    if (g == stillness_.meanGuardG || !(g > 0)) return;
    stillness_.meanGuardG = g;
    select();
    emit selectionChanged();
}

void Session::select() {
    still_ = selectStill(*features_, stillness_);
    stillMask_.assign(features_->windows.size(), false);
    std::vector<Vec3> means;
    means.reserve(still_.windows.size());
    for (std::uint32_t i : still_.windows) {
        stillMask_[i] = true;
        means.push_back(features_->windows[i].meanG);
    }
    coverage_ = sphereCoverage(means, sphereCriterionG_);
}

StillPoints Session::stillPoints() const { return gatherStillPoints(*features_, still_); }

}  // namespace accelcal::ui
