// SPDX-License-Identifier: GPL-3.0-or-later
// The session: the recording the user works on, its window features, the stillness
// options and the still windows they select. Views observe it through signals and never
// call each other. Loading and recomputing features run in a background task; the
// threshold and the guard change the selection at once (it works on windows only).
#pragma once

#include <QElapsedTimer>
#include <QObject>
#include <QString>

#include <array>
#include <memory>
#include <optional>
#include <vector>

#include "accelcal/calibration.h"
#include "accelcal/calibration_state.h"
#include "accelcal/coefficient_choice.h"
#include "accelcal/coefficient_files.h"
#include "accelcal/corrected_export.h"
#include "accelcal/features.h"
#include "accelcal/gates.h"
#include "accelcal/loaded_recording.h"
#include "accelcal/pipeline.h"
#include "accelcal/stillness.h"
#include "background_task.h"

namespace accelcal::ui {

class Session : public QObject {
    Q_OBJECT
public:
    explicit Session(QObject* parent = nullptr);
    /// Cancels the background work and waits for it: it reports through this Session's
    /// task, which must outlive it.
    ~Session() override;

    // What is loaded (null before the first file).
    std::shared_ptr<const LoadedRecording> recording() const { return recording_; }
    const QString& path() const { return path_; }
    const FeatureSet& features() const { return state_.features(); }
    bool hasRecording() const { return recording_ != nullptr; }
    /// The recording being read, as far as it has been read (null when none is).
    std::shared_ptr<const LoadPreview> loadPreview() const { return preview_; }

    // Options.
    const StillnessOptions& stillness() const { return state_.options().stillness; }
    const ReadOptions& readOptions() const { return state_.options().read; }
    /// Stretches excluded by hand: never still, never data; cleared when another
    /// recording opens.
    const std::vector<Exclusion>& exclusions() const { return stillness().exclusions; }
    /// Other recordings' still-point tables the fit pools with this one's (a study's
    /// pooled fit); empty for a fit of its own.
    const std::vector<std::string>& poolTables() const { return state_.options().poolTables; }
    /// The window length asked for (the features may still be computed for another).
    const FeatureOptions& featureOptions() const { return featureOptions_; }
    double sphereCriterionG() const { return state_.options().calibration.gates.sphereCriterionG; }

    // The still windows under the current options, and what they cover.
    const StillSelection& still() const { return state_.still(); }
    const std::vector<bool>& stillMask() const { return stillMask_; }  // per window
    const std::array<AxisCoverage, 3>& coverage() const { return coverage_; }
    StillPoints stillPoints() const { return state_.points(); }

    /// A background job is running, or has ended and not yet been taken in.
    bool busy() const { return job_ != Job::None; }

    // Calibration: what is applied is decided in one place, CalibrationState::effective().
    const CalibrationOptions& calibrationOptions() const { return state_.options().calibration; }
    /// The last fit (of the chosen method), if any.
    const std::optional<CalibrationResult>& result() const { return state_.lastFit(); }
    /// All three methods on the same still windows (after compareMethods).
    const std::vector<CalibrationResult>& comparison() const { return comparison_; }
    /// The options or the data changed since the last fit.
    bool resultStale() const { return state_.fitStale(); }
    /// Where the coefficients to apply come from (Given: loaded from a file).
    using Source = CalibrationState::Source;
    Source source() const { return state_.source(); }
    /// Where the coefficients loaded came from (the file, its row; "" when none are).
    QString givenSource() const;
    /// The user rejected an accepted fit (identity is applied then).
    bool rejected() const { return state_.rejected(); }
    /// The result as it stands (a fit, file coefficients judged here, a fit the user
    /// rejected, or not fitted yet): what every view and output shows and applies.
    const CalibrationResult& effective() const { return state_.effective(); }
    /// What the coefficients shown() are, for a legend: "corrected" when they are
    /// applied, else "the refused fit, not applied" and the like.
    QString shownLabel() const;
    /// The coefficients to apply now: effective()'s (identity unless accepted).
    Coefficients applied() const { return state_.effective().applied(); }
    /// The coefficients the sphere view shows corrected points with (a fit's, even
    /// refused, so that it can be judged; or a file's).
    std::optional<Coefficients> shown() const { return state_.shown(); }

    /// The calibration as it stands, for saving and reports: the recording, its
    /// windows, the options and effective().
    FileCalibration snapshot() const;

    /// The window the user picked (index into features().windows), -1 for none.
    int selectedWindow() const { return selectedWindow_; }
    /// The window holding time t, or -1.
    int windowAt(double timeS) const;

public slots:
    /// Reads a recording in the background; options: how to read a plain CSV.
    void open(const QString& path, const ReadOptions& options = {});
    /// Reads a recording to look at it again as a result was made: its read options,
    /// window length, stillness (threshold, guard, exclusions...) and calibration options,
    /// its coefficient file or folder, and the still-point tables it pools, if it had
    /// them. The options shown before come back if the reading fails.
    void openAsCalibrated(const QString& path, const PipelineOptions& made);
    /// The most memory a recording may take (bytes; 0: what the system has free).
    void setMemoryBudget(std::uint64_t bytes) { memoryBudgetBytes_ = bytes; }
    void cancel();
    void setThresholdMg(double mg);
    void setGuardG(double g);
    void setExclusions(std::vector<Exclusion> exclusions);
    /// Adds [startS, endS), merged with any stretch it overlaps.
    void addExclusion(double startS, double endS, const std::string& reason = {});
    /// Takes back the excluded stretch at this time, if any.
    void removeExclusionAt(double timeS);
    void setWindowS(double seconds);
    void setMethod(FitMethod method);
    void calibrate();
    void compareMethods();
    void rejectCalibration(bool rejected);
    /// Reads coefficients (accelcal JSON or GGIR CSV), or from a folder of results the
    /// accepted one of this recording's serial nearest in time; false and loadFailed on
    /// error.
    bool loadCoefficients(const QString& path);
    void clearFileCoefficients();
    void selectWindow(int index);
    /// Writes the recording with these coefficients applied as CSV (gzip for ".gz") in
    /// the background; exported() when done. Nothing is left at path if it fails or is
    /// cancelled.
    void exportCorrected(const QString& path, const Coefficients& coefficients);

signals:
    void busyChanged(bool busy, const QString& what);
    void progressed(double fraction, const QString& step);
    void loadFailed(const QString& path, const QString& message);
    void recordingChanged();  // a new recording (and its features)
    /// More of the recording being read can be drawn (loadPreview()), a few times a
    /// second. Once more, with no preview, when the reading fails or is cancelled: the
    /// views go back to the recording open before.
    void previewed();
    void featuresChanged();   // new window features for the same recording
    void selectionChanged();  // the still windows changed (threshold, guard, features)
    void calibrationChanged();
    void exclusionsChanged();  // a fit, a comparison, file coefficients, accept/reject, staleness
    void selectedWindowChanged(int index);
    void exported(const QString& path, const QString& summary);
    void taskCancelled();  // the background work stopped on cancel(), its result dropped

private:
    void select();
    void finishTask(bool ok, bool cancelled, const QString& error);
    void reportPreview(double fraction);
    void setStillness(StillnessOptions stillness, bool exclusionsChanged = false);
    void markStale(bool wasStale);
    void startLoad(const QString& path, const ReadOptions& read,
                   std::optional<PipelineOptions> made);
    void judgeFile();
    CoefficientTarget coefficientTarget() const;  // this recording, for given coefficients

    BackgroundTask task_;

    // The job running, and what it was started with (its result comes back through
    // task_.takeResult(): the work writes none of these members).
    enum class Job { None, Load, Features, Fit, Compare, Export } job_ = Job::None;
    QString pendingPath_;
    ReadOptions pendingReadOptions_;
    std::optional<PipelineOptions> pendingMade_;  // openAsCalibrated's, while it reads
    FeatureOptions featureOptionsBeforeLoad_;     // restored when a reading fails
    std::optional<PipelineOptions> beforeStudy_;  // the person's own, while a study row is open
    std::uint64_t memoryBudgetBytes_ = 0;
    std::shared_ptr<LoadPreview> preview_;  // while a load runs
    QElapsedTimer sincePreviewed_;

    std::shared_ptr<const LoadedRecording> recording_;
    QString path_;
    FeatureOptions featureOptions_;
    CalibrationState state_;
    std::vector<bool> stillMask_;
    std::array<AxisCoverage, 3> coverage_{};
    std::vector<CalibrationResult> comparison_;
    int selectedWindow_ = -1;
};

}  // namespace accelcal::ui
