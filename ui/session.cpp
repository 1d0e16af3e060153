// SPDX-License-Identifier: GPL-3.0-or-later
#include "session.h"

#include <algorithm>
#include <cmath>

#include "accelcal/coefficient_choice.h"
#include "accelcal/option_table.h"

#include <QFileInfo>

#include <algorithm>

namespace accelcal::ui {

Session::Session(QObject* parent) : QObject(parent), features_(std::make_shared<FeatureSet>()) {
    connect(&task_, &BackgroundTask::progressed, this, &Session::progressed);
    connect(&task_, &BackgroundTask::finished, this, &Session::finishTask);
}

namespace {
// A value set by a drag or a saved setting, kept within the option's range (option_table.h).
double inRange(std::string_view option, double value) {
    const NumberOption& o = numberOption(option);
    return std::isfinite(value) ? std::clamp(value, o.min, o.max) : o.defaultValue();
}
}  // namespace

Session::~Session() { task_.stop(); }

void Session::open(const QString& path, const ReadOptions& read) {
    if (busy()) {
        emit loadFailed(path, tr("another file is still being read"));
        return;
    }
    job_ = Job::Load;
    pendingPath_ = path;
    pendingReadOptions_ = read;
    const std::string file = path.toStdString();
    const FeatureOptions options = featureOptions_;
    const std::uint64_t budget = memoryBudgetBytes_;
    task_.start([this, file, read, options, budget](const Progress& progress) {
        loaded_ = loadRecording(file, read, options, progress, budget);
    });
    emit busyChanged(true, tr("Reading %1").arg(path));
}

void Session::setMethod(FitMethod method) {
    if (method == calibration_.method) return;
    calibration_.method = method;
    markStale();
}

void Session::markStale() {
    if (result_ && !stale_) {
        stale_ = true;
        emit calibrationChanged();
    }
    if (source_ == Source::File) {
        evaluateFile();
        emit calibrationChanged();
    }
}

void Session::calibrate() {
    if (!recording_ || busy()) return;
    job_ = Job::Fit;
    const StillPoints points = stillPoints();
    const CalibrationOptions options = calibration_;
    task_.start([this, points, options](const Progress& progress) {
        progress.update(0, "fitting");
        pendingResult_ = accelcal::calibrate(points, options, progress);
    });
    emit busyChanged(true, tr("Fitting (%1) on %2 still windows").arg(methodName(calibration_.method)).arg(points.size()));
}

void Session::compareMethods() {
    if (!recording_ || busy()) return;
    job_ = Job::Compare;
    const StillPoints points = stillPoints();
    const CalibrationOptions options = calibration_;
    task_.start([this, points, options](const Progress& progress) {
        std::vector<CalibrationResult> results;
        int done = 0;
        for (FitMethod m : {FitMethod::Ggir, FitMethod::Converged, FitMethod::Robust}) {
            progress.update(done++ / 3.0, methodName(m));
            CalibrationOptions o = options;
            o.method = m;
            results.push_back(accelcal::calibrate(points, o, progress));
        }
        pendingComparison_ = std::move(results);
    });
    emit busyChanged(true, tr("Comparing the three methods"));
}

void Session::exportCorrected(const QString& path, const Coefficients& coefficients) {
    if (!recording_ || busy()) return;
    job_ = Job::Export;
    pendingPath_ = path;
    auto recording = recording_;
    const std::string file = path.toStdString();
    task_.start([this, recording, coefficients, file](const Progress& progress) {
        const std::unique_ptr<SampleReader> samples = recording->store.reader(recording->info);
        pendingExport_ = writeCorrectedCsv(*samples, coefficients, file, progress);
    });
    emit busyChanged(true, tr("Writing %1").arg(path));
}

FileCalibration Session::snapshot() const {
    FileCalibration f;
    if (!recording_) return f;
    f.info = recording_->info;
    f.features = *features_;
    f.still = still_;
    f.options.read = readOptions_;
    f.options.features = featureOptions_;
    f.options.stillness = stillness_;
    f.options.calibration = calibration_;
    f.options.calibration.gates.sphereCriterionG = sphereCriterionG_;
    if (source_ == Source::File) {
        f.result = fileEvaluation_;
    } else if (result_) {
        f.result = *result_;
        if (rejected_) {
            f.result.accepted = false;
            f.result.findings.insert(f.result.findings.begin(),
                                     makeFinding(finding::kRejectedByUser, FindingKind::Verdict,
                                                 "Rejected by the user: identity is applied."));
        }
    } else {
        // Not calibrated yet: the still windows as they are, and the gates' verdict.
        const StillPoints points = stillPoints();
        f.result.stillWindows = points.size();
        f.result.errorBeforeMg = calibrationErrorG(points, Coefficients{}) * 1000;
        f.result.gates = checkGates(points, calibration_.gates);
        f.result.findings.push_back(makeFinding(finding::kNotFittedYet, FindingKind::Verdict, "Not calibrated yet."));
    }
    return f;
}

void Session::rejectCalibration(bool rejected) {
    if (rejected_ == rejected) return;
    rejected_ = rejected;
    emit calibrationChanged();
}

bool Session::loadCoefficients(const QString& path) {
    try {
        file_ = readCoefficients(path.toStdString(), recording_ ? QFileInfo(path_).fileName().toStdString() : std::string());
    } catch (const std::exception& e) {
        emit loadFailed(path, QString::fromUtf8(e.what()));
        return false;
    }
    source_ = Source::File;
    evaluateFile();
    emit calibrationChanged();
    return true;
}

void Session::clearFileCoefficients() {
    if (source_ != Source::File) return;
    source_ = result_ ? Source::Fit : Source::None;
    emit calibrationChanged();
}

// How coefficients from another recording do on this one's still windows, and
// whether they pass the QC here.
void Session::evaluateFile() {
    // As the command line judges them: of another device serial they are refused.
    CoefficientTarget target;
    if (recording_)
        target = {recording_->info.path, recording_->info.serial, recording_->features.timeline.firstS,
                  recording_->features.timeline.lastS};
    fileEvaluation_ = evaluateGivenCoefficients(stillPoints(), givenFromRecord(file_, target, false),
                                                recording_ && recording_->info.hasTemperature, calibration_);
}

Coefficients Session::applied() const {
    if (source_ == Source::File) return fileEvaluation_.applied();
    if (source_ == Source::Fit && result_ && !rejected_) return result_->applied();
    return Coefficients{};
}

std::optional<Coefficients> Session::shown() const {
    if (source_ == Source::File) return fileEvaluation_.coefficients;
    if (result_ && result_->fitted) return result_->coefficients;
    return std::nullopt;
}

QString Session::shownLabel() const {
    if (source_ == Source::File) return fileEvaluation_.accepted ? tr("corrected") : tr("loaded coefficients, not applied");
    if (result_ && rejected_) return tr("the fit you rejected, not applied");
    if (result_ && result_->fitted && !result_->accepted) return tr("the refused fit, not applied");
    return tr("corrected");
}

int Session::windowAt(double t) const {
    const auto& w = features_->windows;
    auto it = std::upper_bound(w.begin(), w.end(), t, [](double v, const Window& x) { return v < x.startS; });
    if (it == w.begin()) return -1;
    --it;
    return t < it->startS + features_->windowS ? static_cast<int>(it - w.begin()) : -1;
}

void Session::selectWindow(int index) {
    if (index >= static_cast<int>(features_->windows.size())) index = -1;
    if (index == selectedWindow_) return;
    selectedWindow_ = index;
    emit selectedWindowChanged(index);
}

void Session::setWindowS(double seconds) {
    seconds = inRange("window", seconds);
    if (seconds == featureOptions_.windowS) return;
    featureOptions_.windowS = seconds;
    if (!recording_) return;
    if (busy()) return;  // recomputed when the current task ends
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
    if (cancelled) emit taskCancelled();
    if (job == Job::Fit || job == Job::Compare) {
        if (ok && job == Job::Fit) {
            result_ = std::move(pendingResult_);
            stale_ = false;
            rejected_ = false;
            if (source_ != Source::File) source_ = Source::Fit;
        } else if (ok) {
            comparison_ = std::move(pendingComparison_);
        } else if (!cancelled) {
            emit loadFailed(path_, error);
        }
        pendingResult_.reset();
        pendingComparison_.clear();
        emit calibrationChanged();
    } else if (job == Job::Load) {
        if (ok) {
            recording_ = std::move(loaded_);
            features_ = std::shared_ptr<const FeatureSet>(recording_, &recording_->features);
            path_ = pendingPath_;
            readOptions_ = pendingReadOptions_;
            result_.reset();
            comparison_.clear();
            stale_ = rejected_ = false;
            source_ = source_ == Source::File ? Source::File : Source::None;
            selectedWindow_ = -1;
            stillness_.exclusions.clear();  // they belonged to the recording before
            select();
            if (source_ == Source::File) evaluateFile();
            emit recordingChanged();
            emit exclusionsChanged();
            emit selectionChanged();
            emit calibrationChanged();
        } else if (!cancelled) {
            emit loadFailed(pendingPath_, error);  // the previous recording stays
        }
        loaded_.reset();
    } else if (job == Job::Export) {
        if (ok)
            emit exported(pendingPath_, tr("%1 samples, %2 MB of text")
                                            .arg(pendingExport_.samples)
                                            .arg(pendingExport_.textBytes / 1e6, 0, 'f', 1));
        else if (!cancelled)
            emit loadFailed(pendingPath_, error);
    } else if (job == Job::Features) {
        if (ok) {
            features_ = std::move(recomputed_);
            selectedWindow_ = -1;
            select();
            emit featuresChanged();
            emit selectionChanged();
            markStale();
        }
        recomputed_.reset();
    }
    // The window length may have changed while another task ran.
    if (recording_ && features_->windowS != featureOptions_.windowS && !busy()) {
        const double wanted = featureOptions_.windowS;
        featureOptions_.windowS = features_->windowS;
        setWindowS(wanted);
    }
}

void Session::setThresholdMg(double mg) {
    const double g = inRange("threshold", mg) / 1000.0;
    if (g == stillness_.sdThresholdG || !(g > 0)) return;
    stillness_.sdThresholdG = g;
    select();
    emit selectionChanged();
    markStale();
}

void Session::setGuardG(double g) {
    g = inRange("guard", g);
    if (g == stillness_.meanGuardG || !(g > 0)) return;
    stillness_.meanGuardG = g;
    select();
    emit selectionChanged();
    markStale();
}

void Session::setExclusions(std::vector<Exclusion> exclusions) {
    std::sort(exclusions.begin(), exclusions.end(), [](const Exclusion& a, const Exclusion& b) { return a.startS < b.startS; });
    if (exclusions == stillness_.exclusions) return;
    stillness_.exclusions = std::move(exclusions);
    select();
    emit exclusionsChanged();
    emit selectionChanged();
    markStale();
}

void Session::addExclusion(double startS, double endS, const std::string& reason) {
    if (!(endS > startS)) return;
    std::vector<Exclusion> merged;
    Exclusion added{startS, endS, reason};
    for (const Exclusion& e : stillness_.exclusions) {
        if (e.endS < added.startS || e.startS > added.endS) {
            merged.push_back(e);
            continue;
        }
        added.startS = std::min(added.startS, e.startS);
        added.endS = std::max(added.endS, e.endS);
        if (added.reason.empty()) added.reason = e.reason;
    }
    merged.push_back(added);
    setExclusions(std::move(merged));
}

void Session::removeExclusionAt(double t) {
    std::vector<Exclusion> kept;
    for (const Exclusion& e : stillness_.exclusions)
        if (!(t >= e.startS && t < e.endS)) kept.push_back(e);
    setExclusions(std::move(kept));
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
