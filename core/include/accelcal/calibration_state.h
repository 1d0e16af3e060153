// SPDX-License-Identifier: GPL-3.0-or-later
// One recording's calibration as it stands, and the one place that decides what is
// applied to it: a fit (unless the user rejected it), given coefficients that pass the
// QC on this recording's still windows, or identity. The command line (pipeline.h) and
// the desktop's Session both keep their state here, so the JSON, the corrected data,
// the GGIR row, the report and the views all show what effective() says.
//
// It holds the window features, the options, the still windows they select, the last
// fit and given coefficients; it reads no file and runs no thread: the caller resolves
// given coefficients (coefficient_choice.h) and may run fitJob() on a worker (a pooled
// fit's job reads the other recordings' tables there), handing the result back with
// setFit(). One thread uses a state (effective() is cached).
#pragma once

#include <array>
#include <functional>
#include <memory>
#include <optional>

#include "accelcal/calibration.h"
#include "accelcal/file_calibration.h"
#include "accelcal/gates.h"

namespace accelcal {

class CalibrationState {
public:
    /// Where the coefficients effective() judges come from.
    enum class Source { None, Fit, Given };

    explicit CalibrationState(PipelineOptions options = {});

    // --- Inputs. Each change of what selects the still windows makes a fit stale and
    // judges given coefficients again.
    /// Another recording: its fit and the rejection go; the options (exclusions
    /// included) and given coefficients stay, judged on it.
    void setRecording(RecordingInfo info, std::shared_ptr<const FeatureSet> features);
    /// New windows of the same recording (another window length).
    void setFeatures(std::shared_ptr<const FeatureSet> features);
    void setStillness(StillnessOptions stillness);
    void setCalibrationOptions(CalibrationOptions calibration);
    void setReadOptions(ReadOptions read) { options_.read = std::move(read); }
    /// Other recordings' still-point tables (still_point_tables.h) that the fit takes
    /// with this recording's still windows; none: a fit of its own. anyDevice: tables of
    /// another serial too (refused otherwise, when the fit job runs).
    void setPoolTables(std::vector<std::string> tables, bool anyDevice);
    /// Coefficients to judge and apply instead of a fit, while they are set.
    void setGiven(GivenCoefficients given);
    void clearGiven();
    /// Records where the given coefficients were read from (options().coefficientsFile,
    /// the result's "coefficients_file"; "" for none).
    void setCoefficientsFile(std::string fileOrFolder) {
        options_.coefficientsFile = std::move(fileOrFolder);
    }
    /// A fit's result (fit(), or one on pooled windows): fresh, and not rejected.
    void setFit(CalibrationResult fit);
    /// The user's Reject of an accepted fit: identity is applied instead.
    void setRejected(bool rejected);

    // --- What it holds.
    const PipelineOptions& options() const { return options_; }
    const RecordingInfo& info() const { return info_; }
    const FeatureSet& features() const { return *features_; }
    const StillSelection& still() const { return still_; }
    StillPoints points() const { return gatherStillPoints(*features_, still_); }
    /// What the still means cover, per axis, against the sphere criterion.
    std::array<AxisCoverage, 3> coverage() const;
    const std::optional<CalibrationResult>& lastFit() const { return fit_; }
    /// The still windows or the options changed since lastFit().
    bool fitStale() const { return fitStale_; }
    bool rejected() const { return rejected_; }
    const std::optional<GivenCoefficients>& given() const { return given_; }
    Source source() const;

    /// The fit of the still windows selected now (with the pooled tables' when set), as
    /// a job holding copies of what it needs, so that it can run on a worker while the
    /// state changes; its result goes to setFit(). method: another than the options'
    /// (the desktop's comparison). The job throws Error for a table it cannot use.
    std::function<CalibrationResult(const Progress&)> fitJob(
        std::optional<FitMethod> method = {}) const;

    // --- The decision.
    /// The result as it stands, what every output shows and applies (its applied()):
    ///  * given coefficients: judged on points() (refused ones apply identity);
    ///  * else the last fit; when rejected, its verdict is rejected_by_user, it is not
    ///    accepted, and the fit's own verdict follows as a note;
    ///  * else not_fitted_yet, with the still windows' error and the gates' verdict.
    const CalibrationResult& effective() const;
    /// The coefficients the corrected points are drawn with, applied or not (a refused
    /// or rejected fit's, so it can be judged; given ones); none before a fit.
    std::optional<Coefficients> shown() const;
    /// The recording, its windows, the options and effective(): for saving and reports.
    FileCalibration snapshot() const;
    /// snapshot() with its features left empty, for a caller that holds the windows and
    /// moves them in (a copy of a month's windows is 28 MB).
    FileCalibration snapshotWithoutFeatures() const;

private:
    void select();
    void changed();  // the still windows or the options changed

    PipelineOptions options_;
    RecordingInfo info_;
    std::shared_ptr<const FeatureSet> features_;
    StillSelection still_;
    std::optional<CalibrationResult> fit_;
    bool fitStale_ = false;
    bool rejected_ = false;
    std::optional<GivenCoefficients> given_;
    mutable std::optional<CalibrationResult> effective_;  // effective(), until an input changes
};

}  // namespace accelcal
