// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/calibration_state.h"

#include "accelcal/findings.h"
#include "accelcal/still_point_tables.h"

namespace accelcal {

CalibrationState::CalibrationState(PipelineOptions options)
    : options_(std::move(options)), features_(std::make_shared<FeatureSet>()) {
    select();
}

void CalibrationState::setRecording(RecordingInfo info,
                                    std::shared_ptr<const FeatureSet> features) {
    info_ = std::move(info);
    features_ = std::move(features);
    options_.features.windowS = features_->windowS;
    fit_.reset();
    fitStale_ = rejected_ = false;
    select();
    effective_.reset();
}

void CalibrationState::setFeatures(std::shared_ptr<const FeatureSet> features) {
    features_ = std::move(features);
    options_.features.windowS = features_->windowS;
    select();
    changed();
}

void CalibrationState::setStillness(StillnessOptions stillness) {
    options_.stillness = std::move(stillness);
    select();
    changed();
}

void CalibrationState::setCalibrationOptions(CalibrationOptions calibration) {
    options_.calibration = std::move(calibration);
    changed();
}

void CalibrationState::setGiven(GivenCoefficients given) {
    given_ = std::move(given);
    effective_.reset();
}

void CalibrationState::clearGiven() {
    given_.reset();
    effective_.reset();
}

void CalibrationState::setFit(CalibrationResult fit) {
    fit_ = std::move(fit);
    fitStale_ = rejected_ = false;
    effective_.reset();
}

void CalibrationState::setRejected(bool rejected) {
    rejected_ = rejected;
    effective_.reset();
}

void CalibrationState::changed() {
    if (fit_) fitStale_ = true;
    effective_.reset();
}

void CalibrationState::select() {
    still_ = selectStill(*features_, options_.stillness);
}

std::array<AxisCoverage, 3> CalibrationState::coverage() const {
    std::vector<Vec3> means;
    means.reserve(still_.windows.size());
    for (std::uint32_t i : still_.windows)
        means.push_back(features_->windows[i].meanG);
    return sphereCoverage(means, options_.calibration.gates.sphereCriterionG);
}

CalibrationState::Source CalibrationState::source() const {
    if (given_) return Source::Given;
    return fit_ ? Source::Fit : Source::None;
}

std::function<CalibrationResult(const Progress&)> CalibrationState::fitJob(
    std::optional<FitMethod> method) const {
    CalibrationOptions options = options_.calibration;
    if (method) options.method = *method;
    if (options_.poolTables.empty())
        return [points = points(), options](const Progress& progress) {
            return calibrate(points, options, progress);
        };
    return [points = points(), options, serial = info_.serial, tables = options_.poolTables,
            anyDevice = options_.anyDevice](const Progress& progress) {
        std::vector<StillPointTable> read;
        for (const std::string& path : tables)
            read.push_back(readStillPointTable(path));
        std::vector<Finding> notes;
        const StillPoints pooled = poolStillPoints(points, serial, read, anyDevice, notes);
        CalibrationResult fit = calibrate(pooled, options, progress);
        fit.findings.insert(fit.findings.end(), notes.begin(), notes.end());
        return fit;
    };
}

void CalibrationState::setPoolTables(std::vector<std::string> tables, bool anyDevice) {
    options_.poolTables = std::move(tables);
    options_.anyDevice = anyDevice;
    changed();
}

const CalibrationResult& CalibrationState::effective() const {
    if (effective_) return *effective_;
    CalibrationResult r;
    if (given_) {
        r = evaluateGivenCoefficients(points(), *given_, info_.hasTemperature,
                                      options_.calibration);
    } else if (fit_) {
        r = *fit_;
        if (rejected_ && r.accepted) {
            // One statement of what is applied: the fit's own verdict becomes a note.
            r.accepted = false;
            if (!r.findings.empty() && r.findings.front().kind == FindingKind::Verdict) {
                Finding& own = r.findings.front();
                own.kind = FindingKind::Note;
                const std::string accepted = "Accepted: ";
                own.sentence =
                    "The fit had passed the checks: " + (own.sentence.rfind(accepted, 0) == 0
                                                             ? own.sentence.substr(accepted.size())
                                                             : own.sentence);
            }
            r.findings.insert(r.findings.begin(),
                              makeFinding(finding::kRejectedByUser, FindingKind::Verdict,
                                          "Rejected by the user: identity is applied."));
        }
    } else {
        // Not calibrated yet: the still windows as they are, and the gates' verdict.
        const StillPoints p = points();
        r.stillWindows = p.size();
        r.errorBeforeMg = calibrationErrorG(p, Coefficients{}) * 1000;
        r.gates = checkGates(p, options_.calibration.gates);
        r.findings.push_back(
            makeFinding(finding::kNotFittedYet, FindingKind::Verdict, "Not calibrated yet."));
    }
    effective_ = std::move(r);
    return *effective_;
}

std::optional<Coefficients> CalibrationState::shown() const {
    if (given_)
        return effective().coefficients;  // as judged here (terms dropped without temperature)
    if (fit_ && fit_->fitted) return fit_->coefficients;
    return std::nullopt;
}

FileCalibration CalibrationState::snapshot() const {
    FileCalibration f = snapshotWithoutFeatures();
    f.features = *features_;
    return f;
}

FileCalibration CalibrationState::snapshotWithoutFeatures() const {
    FileCalibration f;
    f.info = info_;
    f.still = still_;
    f.options = options_;
    f.result = effective();
    return f;
}

}  // namespace accelcal
