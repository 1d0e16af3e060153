// SPDX-License-Identifier: GPL-3.0-or-later
#include "session.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "accelcal/coefficient_choice.h"
#include "accelcal/option_table.h"

#include <QFileInfo>

#include <algorithm>

namespace accelcal::ui {

Session::Session(QObject* parent) : QObject(parent) {
    connect(&task_, &BackgroundTask::progressed, this, &Session::progressed);
    connect(&task_, &BackgroundTask::progressed, this, &Session::reportPreview);
    connect(&task_, &BackgroundTask::finished, this, &Session::finishTask);
}

namespace {
// A value set by a drag or a saved setting, kept within the option's range (option_table.h).
double inRange(std::string_view option, double value) {
    const NumberOption& o = numberOption(option);
    return std::isfinite(value) ? std::clamp(value, o.min, o.max) : o.defaultValue();
}
}  // namespace

Session::~Session() {
    task_.stop();
}

void Session::open(const QString& path, const ReadOptions& read) {
    startLoad(path, read, std::nullopt);
}

void Session::openAsCalibrated(const QString& path, const PipelineOptions& made) {
    startLoad(path, made.read, made);
}

// A study row's options hold until a recording is opened otherwise: then the person's
// own come back (beforeStudy_), the window length at once (the load uses it).
void Session::startLoad(const QString& path, const ReadOptions& read,
                        std::optional<PipelineOptions> made) {
    if (busy()) {
        emit loadFailed(path, tr("another file is still being read"));
        return;
    }
    featureOptionsBeforeLoad_ = featureOptions_;
    if (made) {
        if (!beforeStudy_) {
            beforeStudy_ = state_.options();
            beforeStudy_->features = featureOptions_;
        }
        featureOptions_ = made->features;
        featureOptions_.windowS = inRange("window", made->features.windowS);
    } else if (beforeStudy_) {
        featureOptions_ = beforeStudy_->features;
    }
    pendingMade_ = std::move(made);
    job_ = Job::Load;
    pendingPath_ = path;
    pendingReadOptions_ = read;
    const std::string file = path.toStdString();
    const FeatureOptions options = featureOptions_;
    const std::uint64_t budget = memoryBudgetBytes_;
    preview_ = std::make_shared<LoadPreview>();
    sincePreviewed_.invalidate();
    task_.start([file, read, options, budget, preview = preview_](const Progress& progress) {
        return std::any(loadRecording(file, read, options, progress, budget, preview.get()));
    });
    emit busyChanged(true, tr("Reading %1").arg(path));
}

// Redrawing a preview takes the window's thread a few milliseconds: four times a second
// shows the trace grow without taking much from the reading.
constexpr qint64 kPreviewIntervalMs = 250;

void Session::reportPreview(double fraction) {
    if (job_ != Job::Load || !preview_) return;
    if (sincePreviewed_.isValid() && sincePreviewed_.elapsed() < kPreviewIntervalMs && fraction < 1)
        return;
    if (preview_->empty()) return;
    sincePreviewed_.start();
    emit previewed();
}

void Session::setMethod(FitMethod method) {
    if (method == calibrationOptions().method) return;
    CalibrationOptions options = calibrationOptions();
    options.method = method;
    const bool wasStale = resultStale();
    state_.setCalibrationOptions(options);
    markStale(wasStale);
}

// The state has marked a fit stale and judges file coefficients again: the views follow
// (once when a fit turns stale, not at every step of a threshold drag).
void Session::markStale(bool wasStale) {
    if ((result() && !wasStale) || source() == Source::Given) emit calibrationChanged();
}

void Session::calibrate() {
    if (!recording_ || busy()) return;
    job_ = Job::Fit;
    task_.start([fit = state_.fitJob()](const Progress& progress) -> std::any {
        progress.update(0, "fitting");
        return fit(progress);
    });
    QString what = tr("Fitting (%1) on %2 still windows")
                       .arg(methodName(calibrationOptions().method))
                       .arg(still().windows.size());
    if (!poolTables().empty())
        what += tr(" and those of %1 other recordings of this device").arg(poolTables().size());
    emit busyChanged(true, what);
}

void Session::compareMethods() {
    if (!recording_ || busy()) return;
    job_ = Job::Compare;
    std::vector<std::pair<FitMethod, std::function<CalibrationResult(const Progress&)>>> fits;
    for (FitMethod m : {FitMethod::Ggir, FitMethod::Converged, FitMethod::Robust})
        fits.emplace_back(m, state_.fitJob(m));
    task_.start([fits](const Progress& progress) -> std::any {
        std::vector<CalibrationResult> results;
        int done = 0;
        for (const auto& [method, fit] : fits) {
            progress.update(done++ / 3.0, methodName(method));
            results.push_back(fit(progress));
        }
        return results;
    });
    emit busyChanged(true, tr("Comparing the three methods"));
}

void Session::exportCorrected(const QString& path, const Coefficients& coefficients) {
    if (!recording_ || busy()) return;
    job_ = Job::Export;
    pendingPath_ = path;
    auto recording = recording_;
    const std::string file = path.toStdString();
    task_.start([recording, coefficients, file](const Progress& progress) -> std::any {
        const std::unique_ptr<SampleReader> samples = recording->store.reader(recording->info);
        return writeCorrected(*samples, coefficients, file, progress);
    });
    emit busyChanged(true, tr("Writing %1").arg(path));
}

FileCalibration Session::snapshot() const {
    return recording_ ? state_.snapshot() : FileCalibration{};
}

void Session::rejectCalibration(bool rejected) {
    if (state_.rejected() == rejected) return;
    state_.setRejected(rejected);
    emit calibrationChanged();
}

bool Session::loadCoefficients(const QString& path) {
    try {
        state_.setGiven(givenCoefficientsFor(path.toStdString(), coefficientTarget(),
                                             state_.options().anyDevice));
    } catch (const std::exception& e) {
        emit loadFailed(path, QString::fromUtf8(e.what()));
        return false;
    }
    state_.setCoefficientsFile(path.toStdString());
    emit calibrationChanged();
    return true;
}

void Session::clearFileCoefficients() {
    if (source() != Source::Given) return;
    state_.clearGiven();
    state_.setCoefficientsFile({});
    emit calibrationChanged();
}

// The coefficient file (or folder) loaded, read again for another recording as the
// command line reads it: its own row of a GGIR CSV, a folder's nearest result of its
// serial; refused when they are of another device serial.
void Session::judgeFile() {
    const std::string path = state_.options().coefficientsFile;
    try {
        state_.setGiven(
            givenCoefficientsFor(path, coefficientTarget(), state_.options().anyDevice));
    } catch (const std::exception& e) {
        state_.clearGiven();
        state_.setCoefficientsFile({});
        emit loadFailed(QString::fromStdString(path), QString::fromUtf8(e.what()));
    }
}

QString Session::givenSource() const {
    return state_.given() ? QString::fromStdString(state_.given()->source) : QString();
}

CoefficientTarget Session::coefficientTarget() const {
    if (!recording_) return {};
    return {recording_->info.path, recording_->info.serial, features().timeline.firstS,
            features().timeline.lastS};
}

QString Session::shownLabel() const {
    const CalibrationResult& r = effective();
    if (source() == Source::Given)
        return r.accepted ? tr("corrected") : tr("loaded coefficients, not applied");
    if (result() && rejected()) return tr("the fit you rejected, not applied");
    if (result() && result()->fitted && !r.accepted) return tr("the refused fit, not applied");
    return tr("corrected");
}

int Session::windowAt(double t) const {
    const auto& w = features().windows;
    auto it = std::upper_bound(w.begin(), w.end(), t,
                               [](double v, const Window& x) { return v < x.startS; });
    if (it == w.begin()) return -1;
    --it;
    return t < it->startS + features().windowS ? static_cast<int>(it - w.begin()) : -1;
}

void Session::selectWindow(int index) {
    if (index >= static_cast<int>(features().windows.size())) index = -1;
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
    task_.start([recording, options](const Progress& progress) -> std::any {
        return std::make_shared<const FeatureSet>(recomputeFeatures(*recording, options, progress));
    });
    emit busyChanged(true, tr("Computing %1 s windows").arg(seconds));
}

void Session::cancel() {
    task_.cancel();
}

void Session::finishTask(bool ok, bool cancelled, const QString& error) {
    const Job job = job_;
    job_ = Job::None;
    std::any made = task_.takeResult();  // what the work returned, when ok
    emit busyChanged(false, QString());
    if (cancelled) emit taskCancelled();
    if (job == Job::Fit || job == Job::Compare) {
        if (ok && job == Job::Fit) {
            state_.setFit(std::any_cast<CalibrationResult>(std::move(made)));
        } else if (ok) {
            comparison_ = std::any_cast<std::vector<CalibrationResult>>(std::move(made));
        } else if (!cancelled) {
            emit loadFailed(path_, error);
        }
        emit calibrationChanged();
    } else if (job == Job::Load) {
        preview_.reset();
        if (ok) {
            recording_ = std::any_cast<std::shared_ptr<LoadedRecording>>(std::move(made));
            path_ = pendingPath_;
            const std::optional<PipelineOptions> made = std::exchange(pendingMade_, std::nullopt);
            if (made) {
                // As the result was made: its options, its pooled tables, its coefficient
                // file (loaded below) and nothing loaded before.
                state_.setStillness(made->stillness);
                state_.setCalibrationOptions(made->calibration);
                state_.setPoolTables(made->poolTables, made->anyDevice);
                state_.clearGiven();
                state_.setCoefficientsFile({});
            } else {
                StillnessOptions stillness =
                    beforeStudy_ ? beforeStudy_->stillness : this->stillness();
                stillness.exclusions.clear();  // they belonged to the recording before
                state_.setStillness(std::move(stillness));
                if (beforeStudy_) {
                    state_.setCalibrationOptions(beforeStudy_->calibration);
                    state_.setPoolTables({}, beforeStudy_->anyDevice);
                    beforeStudy_.reset();
                } else {
                    state_.setPoolTables({}, state_.options().anyDevice);
                }
            }
            state_.setReadOptions(pendingReadOptions_);
            state_.setRecording(recording_->info, std::shared_ptr<const FeatureSet>(
                                                      recording_, &recording_->features));
            comparison_.clear();
            selectedWindow_ = -1;
            select();
            if (source() == Source::Given) judgeFile();  // against this recording's serial
            emit recordingChanged();
            emit exclusionsChanged();
            emit selectionChanged();
            emit calibrationChanged();
            if (made && !made->coefficientsFile.empty())
                loadCoefficients(QString::fromStdString(made->coefficientsFile));
        } else {
            pendingMade_.reset();
            // The recording shown stays as it was, its window length too.
            featureOptions_ = featureOptionsBeforeLoad_;
            emit previewed();  // none now: the previous recording stays
            if (!cancelled) emit loadFailed(pendingPath_, error);
        }
    } else if (job == Job::Export) {
        if (ok) {
            const auto written = std::any_cast<CorrectedExport>(made);
            emit exported(pendingPath_, tr("%1 samples, %2 MB of text")
                                            .arg(written.samples)
                                            .arg(written.bytes / 1e6, 0, 'f', 1));
        } else if (!cancelled)
            emit loadFailed(pendingPath_, error);
    } else if (job == Job::Features) {
        if (ok) {
            const bool wasStale = resultStale();
            state_.setFeatures(std::any_cast<std::shared_ptr<const FeatureSet>>(std::move(made)));
            selectedWindow_ = -1;
            select();
            emit featuresChanged();
            emit selectionChanged();
            markStale(wasStale);
        }
    }
    // The window length may have changed while another task ran.
    if (recording_ && features().windowS != featureOptions_.windowS && !busy()) {
        const double wanted = featureOptions_.windowS;
        featureOptions_.windowS = features().windowS;
        setWindowS(wanted);
    }
}

void Session::setStillness(StillnessOptions stillness, bool exclusionsChanged) {
    const bool wasStale = resultStale();
    state_.setStillness(std::move(stillness));
    select();
    if (exclusionsChanged) emit this->exclusionsChanged();
    emit selectionChanged();
    markStale(wasStale);
}

void Session::setThresholdMg(double mg) {
    const double g = inRange("threshold", mg) / 1000.0;
    if (g == stillness().sdThresholdG || !(g > 0)) return;
    StillnessOptions options = stillness();
    options.sdThresholdG = g;
    setStillness(std::move(options));
}

void Session::setGuardG(double g) {
    g = inRange("guard", g);
    if (g == stillness().meanGuardG || !(g > 0)) return;
    StillnessOptions options = stillness();
    options.meanGuardG = g;
    setStillness(std::move(options));
}

void Session::setExclusions(std::vector<Exclusion> exclusions) {
    std::sort(exclusions.begin(), exclusions.end(),
              [](const Exclusion& a, const Exclusion& b) { return a.startS < b.startS; });
    if (exclusions == stillness().exclusions) return;
    StillnessOptions options = stillness();
    options.exclusions = std::move(exclusions);
    setStillness(std::move(options), true);
}

void Session::addExclusion(double startS, double endS, const std::string& reason) {
    if (!(endS > startS)) return;
    std::vector<Exclusion> merged;
    Exclusion added{startS, endS, reason};
    for (const Exclusion& e : stillness().exclusions) {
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
    for (const Exclusion& e : stillness().exclusions)
        if (!(t >= e.startS && t < e.endS)) kept.push_back(e);
    setExclusions(std::move(kept));
}

// The views' per-window mask and the live coverage of the still windows selected now.
void Session::select() {
    stillMask_.assign(features().windows.size(), false);
    for (std::uint32_t i : still().windows)
        stillMask_[i] = true;
    coverage_ = state_.coverage();
}

}  // namespace accelcal::ui
