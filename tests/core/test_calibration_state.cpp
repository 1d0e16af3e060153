// SPDX-License-Identifier: GPL-3.0-or-later
// CalibrationState: the one place that decides what is applied to a recording. A fit
// the user rejects, given coefficients, a change of the still windows: each must reach
// effective(), and through it the JSON's applied coefficients and the GGIR row; the
// command line's pipeline must give what a state built by hand gives (the desktop's
// Session is such a state).
#include <QtTest>

#include <nlohmann/json.hpp>

#include "accelcal/calibration_state.h"
#include "accelcal/coefficient_files.h"
#include "accelcal/findings.h"
#include "accelcal/pipeline.h"
#include "accelcal/result_json.h"
#include "accelcal/simulate.h"

using namespace accelcal;

namespace {

SimulationOptions twoDays() {
    SimulationOptions o;
    o.days = 2;
    o.rateHz = 10;
    o.seed = 7;
    return o;
}

// A state of a simulated recording with its fit, accepted.
CalibrationState fittedState() {
    SimulatedRecording recording(twoDays());
    auto features = std::make_shared<const FeatureSet>(extractFeatures(recording, {}));
    CalibrationState state;
    state.setRecording(recording.info(), features);
    state.setFit(state.fitJob()({}));
    return state;
}

bool isIdentity(const nlohmann::json& applied) {
    for (int a = 0; a < 3; ++a)
        if (applied["offset_g"][a].get<double>() != 0 || applied["scale"][a].get<double>() != 1 ||
            applied["temperature_coefficient_g_per_c"][a].get<double>() != 0)
            return false;
    return true;
}

}  // namespace

class CalibrationStateTest : public QObject {
    Q_OBJECT
private slots:
    void aRejectedFitAppliesIdentityEverywhere() {
        CalibrationState state = fittedState();
        QVERIFY(state.lastFit()->accepted);
        QVERIFY(!state.effective().applied().isIdentity());
        QVERIFY(!isIdentity(nlohmann::json::parse(resultToJson(state.snapshot()))["applied"]));

        state.setRejected(true);
        const CalibrationResult& r = state.effective();
        QVERIFY(!r.accepted);
        QVERIFY(r.applied().isIdentity());
        QCOMPARE(r.findings.front().code, std::string(finding::kRejectedByUser));
        QCOMPARE(r.findings.front().kind, FindingKind::Verdict);
        // One verdict: the fit's own is a note now, saying it had passed.
        QCOMPARE(r.findings[1].kind, FindingKind::Note);
        QVERIFY(r.findings[1].sentence.rfind("The fit had passed the checks: ", 0) == 0);
        for (std::size_t i = 1; i < r.findings.size(); ++i)
            QVERIFY(r.findings[i].kind != FindingKind::Verdict);
        // The coefficients stay visible for judging; the outputs apply identity.
        QCOMPARE(state.shown()->offsetG, state.lastFit()->coefficients.offsetG);
        const nlohmann::json json = nlohmann::json::parse(resultToJson(state.snapshot()));
        QVERIFY(!json["accepted"].get<bool>());
        QVERIFY(isIdentity(json["applied"]));
        QCOMPARE(json["findings"][0]["code"].get<std::string>(),
                 std::string(finding::kRejectedByUser));
        const std::string row = ggirCsvRow(recordOf(r, "day.csv", 48));
        QVERIFY2(row.rfind("\"day.csv\",1,1,1,0,0,0,0,0,0,", 0) == 0, row.c_str());

        state.setRejected(false);
        QVERIFY(state.effective().accepted);
        QCOMPARE(state.effective().applied().offsetG, state.lastFit()->coefficients.offsetG);
    }

    void aChangeOfTheStillWindowsMakesTheFitStale() {
        CalibrationState state = fittedState();
        QVERIFY(!state.fitStale());
        const std::size_t before = state.still().windows.size();
        StillnessOptions stricter = state.options().stillness;
        stricter.sdThresholdG /= 2;
        state.setStillness(stricter);
        QVERIFY(state.fitStale());
        QVERIFY(state.still().windows.size() < before);
        state.setFit(state.fitJob()({}));
        QVERIFY(!state.fitStale());
        CalibrationOptions other = state.options().calibration;
        other.method = FitMethod::Ggir;
        state.setCalibrationOptions(other);
        QVERIFY(state.fitStale());
        // Another recording: no fit, not yet calibrated, nothing applied.
        SimulatedRecording next(twoDays());
        state.setRecording(next.info(),
                           std::make_shared<const FeatureSet>(extractFeatures(next, {})));
        QVERIFY(!state.lastFit());
        QCOMPARE(state.effective().findings.front().code, std::string(finding::kNotFittedYet));
        QVERIFY(state.effective().applied().isIdentity());
        QVERIFY(!state.shown());
    }

    void givenCoefficientsComeFirstAndAreJudgedAgain() {
        CalibrationState state = fittedState();
        GivenCoefficients given;
        given.coefficients = state.lastFit()->coefficients;
        given.source = "an earlier result";
        state.setGiven(given);
        QCOMPARE(state.source(), CalibrationState::Source::Given);
        QVERIFY(state.effective().accepted);
        QCOMPARE(state.effective().coefficientsFrom, std::string("an earlier result"));
        // Judged again on the still windows selected now.
        const std::size_t before = state.effective().stillWindows;
        StillnessOptions stricter = state.options().stillness;
        stricter.sdThresholdG /= 2;
        state.setStillness(stricter);
        QVERIFY(state.effective().stillWindows < before);
        QCOMPARE(state.effective().stillWindows, state.still().windows.size());
        // Coefficients that make this recording worse are refused: identity is applied.
        GivenCoefficients worse = given;
        worse.coefficients.offsetG[0] += 0.2;
        state.setGiven(worse);
        QVERIFY(!state.effective().accepted);
        QVERIFY(std::any_of(state.effective().findings.begin(), state.effective().findings.end(),
                            [](const Finding& f) { return f.code == finding::kGivenWorse; }));
        QVERIFY(state.effective().applied().isIdentity());
        QCOMPARE(state.shown()->offsetG, worse.coefficients.offsetG);  // shown, to be judged
        // Cleared: the fit is what stands again (stale, since the windows changed).
        state.clearGiven();
        QCOMPARE(state.source(), CalibrationState::Source::Fit);
        QVERIFY(state.fitStale());
        QVERIFY(state.effective().accepted);
    }

    void thePipelineDecidesAsAStateDoes() {
        const CalibrationState state = fittedState();
        SimulatedRecording recording(twoDays());
        const FileCalibration pipeline = calibrateReader(recording, {});
        QCOMPARE(resultToJson(pipeline), resultToJson(state.snapshot()));
    }
};

QTEST_GUILESS_MAIN(CalibrationStateTest)
#include "test_calibration_state.moc"
