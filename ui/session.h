// The session: the recording the user works on, its window features, the stillness
// options and the still windows they select. Views observe it through signals and never
// call each other. Loading and recomputing features run in a background task; the
// threshold and the guard change the selection at once (it works on windows only).
#pragma once

#include <QObject>
#include <QString>

#include <array>
#include <memory>

#include "accelcal/features.h"
#include "accelcal/gates.h"
#include "accelcal/loaded_recording.h"
#include "accelcal/stillness.h"
#include "background_task.h"

namespace accelcal::ui {

class Session : public QObject {
    Q_OBJECT
public:
    explicit Session(QObject* parent = nullptr);

    // What is loaded (null before the first file).
    std::shared_ptr<const LoadedRecording> recording() const { return recording_; }
    const QString& path() const { return path_; }
    const FeatureSet& features() const { return *features_; }
    bool hasRecording() const { return recording_ != nullptr; }

    // Options.
    const StillnessOptions& stillness() const { return stillness_; }
    const FeatureOptions& featureOptions() const { return featureOptions_; }
    double sphereCriterionG() const { return sphereCriterionG_; }

    // The still windows under the current options, and what they cover.
    const StillSelection& still() const { return still_; }
    const std::vector<bool>& stillMask() const { return stillMask_; }  // per window
    const std::array<AxisCoverage, 3>& coverage() const { return coverage_; }
    StillPoints stillPoints() const;

    bool busy() const { return task_.running(); }

public slots:
    void open(const QString& path);
    void cancel();
    void setThresholdMg(double mg);
    void setGuardG(double g);
    void setWindowS(double seconds);

signals:
    void busyChanged(bool busy, const QString& what);
    void progressed(double fraction, const QString& step);
    void loadFailed(const QString& path, const QString& message);
    void recordingChanged();  // a new recording (and its features)
    void featuresChanged();   // new window features for the same recording
    void selectionChanged();  // the still windows changed (threshold, guard, features)

private:
    void select();
    void finishTask(bool ok, bool cancelled, const QString& error);

    BackgroundTask task_;
    enum class Job { None, Load, Features } job_ = Job::None;
    QString pendingPath_;
    std::shared_ptr<LoadedRecording> loaded_;             // the task's result
    std::shared_ptr<FeatureSet> recomputed_;              // the task's result

    std::shared_ptr<const LoadedRecording> recording_;
    std::shared_ptr<const FeatureSet> features_;
    QString path_;
    FeatureOptions featureOptions_;
    StillnessOptions stillness_;
    double sphereCriterionG_ = 0.3;
    StillSelection still_;
    std::vector<bool> stillMask_;
    std::array<AxisCoverage, 3> coverage_{};
};

}  // namespace accelcal::ui
