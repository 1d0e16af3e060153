// SPDX-License-Identifier: GPL-3.0-or-later
// A study folder read back: the options a result was made with come back as they were
// given (every key), a wrong one is refused naming its key, and readStudy lists each
// result with its figures (as its JSON says them), the same on one thread or several,
// names what it cannot read and stops on cancel.
#include <QtTest>

#include <nlohmann/json.hpp>

#include <atomic>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "accelcal/error.h"
#include "accelcal/input_identity.h"
#include "accelcal/output_file.h"
#include "accelcal/pipeline.h"
#include "accelcal/result_json.h"
#include "accelcal/simulate.h"
#include "accelcal/study.h"
#include "accelcal/study_folder.h"

using namespace accelcal;

namespace {

// Every option away from its default.
PipelineOptions unusualOptions() {
    PipelineOptions o;
    o.read.units = Units::Milligravity;
    o.read.columns = {0, 2, 3, 4, 5, false, true};
    o.read.delimiter = ';';
    o.read.rateHz = 50;
    o.read.fillIdleSleep = false;
    o.features.windowS = 20;
    o.stillness.sdThresholdG = 0.0175;
    o.stillness.meanGuardG = 1.5;
    o.stillness.minSdG = 0.001;
    o.stillness.dropRepeated = false;
    o.stillness.ggirWindows = true;
    o.stillness.exclusions = {{1767600000.25, 1767603600.5, "on the charger"},
                              {1767700000, 1767700600, ""}};
    o.calibration.method = FitMethod::Ggir;
    o.calibration.acceptErrorMg = 12;
    o.calibration.useTemperature = false;
    o.calibration.identifiability.orientationRadiusDeg = 20;
    o.coefficientsFile = "/data/lab/device-1001.calibration.json";
    o.poolTables = {"/data/a.still-points.csv", "/data/b.still-points.csv"};
    o.anyDevice = true;
    return o;
}

nlohmann::json optionsJsonOf(const PipelineOptions& o) {
    return nlohmann::json::parse(optionsToJson(o));
}

}  // namespace

class StudyTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    std::string folder_;

private slots:
    void theOptionsComeBackAsGiven() {
        const PipelineOptions given = unusualOptions();
        const PipelineOptions back = optionsFromJson(optionsJsonOf(given));
        QCOMPARE(optionsToJson(back), optionsToJson(given));
        // The fields themselves, not only their text.
        QCOMPARE(back.stillness.sdThresholdG, 0.0175);
        QCOMPARE(back.features.windowS, 20.0);
        QCOMPARE(back.read.delimiter, ';');
        QCOMPARE(back.stillness.exclusions.size(), std::size_t(2));
        QCOMPARE(back.stillness.exclusions[0].startS, 1767600000.25);
        QCOMPARE(back.stillness.exclusions[0].reason, std::string("on the charger"));
        QVERIFY(back.calibration.method == FitMethod::Ggir);
        QVERIFY(back.anyDevice && !back.calibration.useTemperature);
        // The defaults, and an older result's missing keys, are the defaults.
        QCOMPARE(optionsToJson(optionsFromJson(optionsJsonOf({}))), optionsToJson({}));
        QCOMPARE(optionsToJson(optionsFromJson(nlohmann::json::object())), optionsToJson({}));
    }

    void aWrongOptionIsRefusedByName() {
        const auto refusal = [](const char* key, nlohmann::json value) -> std::string {
            nlohmann::json j = optionsJsonOf({});
            j[key] = value;
            try {
                optionsFromJson(j);
            } catch (const Error& e) {
                return e.what();
            }
            return "";
        };
        QVERIFY(refusal("threshold_mg", 500).find("threshold_mg") != std::string::npos);
        QVERIFY(refusal("threshold_mg", "13").find("threshold_mg") != std::string::npos);
        QVERIFY(refusal("method", "banana").find("method") != std::string::npos);
        QVERIFY(refusal("units", "furlongs").find("units") != std::string::npos);
        QVERIFY(refusal("columns", nlohmann::json::array({1, 2})).find("columns") !=
                std::string::npos);
        QVERIFY(refusal("exclusions", nlohmann::json::array({{{"start", "never"}, {"end", "x"}}}))
                    .find("exclusions") != std::string::npos);
        QVERIFY(refusal("threshold_mg", 20).empty());
    }

    void initTestCase() {
        QVERIFY(dir_.isValid());
        folder_ = dir_.filePath("results").toStdString();
        std::filesystem::create_directories(folder_);
        // Two calibrated recordings and one too short, as the command line writes them.
        for (auto [name, days, seed] : {std::tuple{"a.csv", 2.0, 1}, std::tuple{"b.csv", 2.0, 2},
                                        std::tuple{"short.csv", 0.01, 3}}) {
            SimulationOptions o;
            o.days = days;
            o.rateHz = 10;
            o.seed = static_cast<std::uint64_t>(seed);
            const std::string recording = dir_.filePath(name).toStdString();
            writeSimulatedCsv(o, recording);
            PipelineOptions options;
            options.stillness.sdThresholdG = 0.015;
            ResultWriteOptions write;
            write.input = identifyInput(recording);
            writeFileAtomically(folder_ + "/" + name + kResultSuffix,
                                resultToJson(calibrateFile(recording, options), write));
        }
        std::ofstream(folder_ + "/broken" + kResultSuffix) << "{\"applied\": ";
    }

    void aFolderListsEachResult() {
        const Study study = readStudy(folder_);
        QCOMPARE(study.entries.size(), std::size_t(3));
        QCOMPARE(study.unreadable.size(), std::size_t(1));
        QVERIFY(study.unreadable[0].find("broken.calibration.json") != std::string::npos);
        QVERIFY(study.unreadable[0].find("not valid JSON") != std::string::npos);
        for (const StudyEntry& e : study.entries) {
            std::ifstream in(e.resultPath);
            const nlohmann::json j = nlohmann::json::parse(in);
            QCOMPARE(e.verdict(), j["findings"][0]["code"].get<std::string>());
            QCOMPARE(e.record.accepted, j["accepted"].get<bool>());
            QCOMPARE(e.record.errorBeforeMg, j["error_before_mg"].get<double>());
            QCOMPARE(e.stillHours, j["still_hours"].get<double>());
            QCOMPARE(e.device, j["device"].get<std::string>());
            QCOMPARE(e.startText, j["start_time"].get<std::string>());
            QCOMPARE(e.recordingPath(), j["input"]["path"].get<std::string>());
            QCOMPARE(e.options.stillness.sdThresholdG, 0.015);
            const char* axes[3] = {"x", "y", "z"};
            for (int a = 0; a < 3; ++a)
                for (auto [key, value] :
                     {std::pair{"min_g", e.sphere[a].minG}, std::pair{"max_g", e.sphere[a].maxG}}) {
                    const nlohmann::json& v = j["sphere"][axes[a]][key];
                    QVERIFY(v.is_null() ? std::isnan(value) : value == v.get<double>());
                }
            if (e.record.accepted)
                QVERIFY(e.refusal.empty());
            else
                QCOMPARE(e.refusal, std::string("too_short"));
        }
        QVERIFY(study.entries[2].recordingPath().ends_with("short.csv"));
    }

    void oneThreadOrSeveralReadTheSame() {
        const Study one = readStudy(folder_, {}, 1), three = readStudy(folder_, {}, 3);
        QCOMPARE(one.entries.size(), three.entries.size());
        for (std::size_t i = 0; i < one.entries.size(); ++i)
            QCOMPARE(one.entries[i].resultPath, three.entries[i].resultPath);
        QCOMPARE(one.unreadable, three.unreadable);
    }

    void aCancelStopsIt() {
        std::atomic<bool> cancel{true};
        Progress progress;
        progress.cancel = &cancel;
        QVERIFY_THROWS_EXCEPTION(Cancelled, readStudy(folder_, progress));
    }

    // A person's change: the earlier result kept byte for byte in the history, the new one
    // carrying the reason and the earlier reviews; refused (nothing changed) without a
    // reason or for another recording's result.
    void aReviewReplacesTheResultAndKeepsTheEarlier() {
        const std::string a = folder_ + "/a.csv" + kResultSuffix;
        const std::string b = folder_ + "/b.csv" + kResultSuffix;
        const auto text = [](const std::string& path) {
            std::ifstream in(path, std::ios::binary);
            std::stringstream s;
            s << in.rdbuf();
            return s.str();
        };
        const std::string original = text(a);
        nlohmann::ordered_json changed = nlohmann::ordered_json::parse(original);
        changed["threshold_mg"] = 17.0;
        const std::string history = studyHistoryFolder(folder_);
        QVERIFY_THROWS_EXCEPTION(Error, replaceStudyResult(a, changed.dump(), " \t"));
        QVERIFY_THROWS_EXCEPTION(Error, replaceStudyResult(a, text(b), "b's result"));
        QVERIFY_THROWS_EXCEPTION(Error, replaceStudyResult(a, "{}", "not a result"));
        QCOMPARE(text(a), original);
        QVERIFY(!std::filesystem::exists(history));
        QVERIFY(!reviewedByAPerson(a));

        replaceStudyResult(a, changed.dump(), "first look");
        nlohmann::json once = nlohmann::json::parse(text(a));
        QCOMPARE(once["threshold_mg"].get<double>(), 17.0);
        QCOMPARE(once["review"]["reason"].get<std::string>(), std::string("first look"));
        QVERIFY(once["review"]["history"].empty());
        const std::string firstCopy = once["review"]["earlier_result"];
        QVERIFY(firstCopy.starts_with(history + "/a.csv."));
        QCOMPARE(text(firstCopy), original);
        QVERIFY(reviewedByAPerson(a));

        changed["threshold_mg"] = 18.0;
        replaceStudyResult(a, changed.dump(), "second look");
        const nlohmann::json twice = nlohmann::json::parse(text(a));
        QCOMPARE(twice["review"]["history"].size(), std::size_t(1));
        QCOMPARE(twice["review"]["history"][0]["reason"].get<std::string>(),
                 std::string("first look"));
        QCOMPARE(nlohmann::json::parse(text(twice["review"]["earlier_result"])), once);
        // The history is never read as results; the entry says it was reviewed.
        const Study study = readStudy(folder_);
        QCOMPARE(study.entries.size(), std::size_t(3));
        QCOMPARE(study.entries[0].reviewReason, std::string("second look"));
        QVERIFY(!study.entries[0].reviewedAt.empty());
        QVERIFY(study.entries[1].reviewReason.empty());
        // The study as the other tests found it.
        std::filesystem::remove_all(history);
        writeFileAtomically(a, original);
    }

    // The tables are behind while missing or older than a result; rebuilt, they are not.
    void theTablesAreBehindAResultWrittenAfterThem() {
        QVERIFY(tablesBehindResults(folder_, {}));  // none written yet
        const StudyTables tables = writeStudyTables(folder_, {}, {});
        QCOMPARE(tables.rows, std::size_t(3));
        QVERIFY(!tablesBehindResults(folder_, {}));
        // A result written again after them (its text unchanged: the time is what counts).
        const std::string a = folder_ + "/a.csv" + kResultSuffix;
        std::ifstream in(a, std::ios::binary);
        std::stringstream text;
        text << in.rdbuf();
        QTest::qWait(20);  // past the file system's clock step
        writeFileAtomically(a, text.str());
        QVERIFY(tablesBehindResults(folder_, {}));
        writeStudyTables(folder_, {}, {});
        QVERIFY(!tablesBehindResults(folder_, {}));
        for (const char* table : {"accelcal-summary.csv", "accelcal-ggir-coefficients.csv",
                                  "accelcal-biobank-files.csv"})
            std::filesystem::remove(folder_ + "/" + table);
    }

    // The corrected recording and the report made with a result go into the history with
    // it: they say what it said.
    void theOutputsMadeWithAResultGoWithIt() {
        const std::string b = folder_ + "/b.csv" + kResultSuffix;
        const std::string input = readStudyEntry(b).recordingPath();
        const std::string corrected =
            folder_ + "/" + correctedName(input, CorrectedFormat::CsvGzip);
        const std::string report = folder_ + "/" + reportName(input);
        const std::string points = folder_ + "/" + stillPointsName(input);
        for (const std::string& made : {corrected, report, points})
            std::ofstream(made) << "made with the earlier result\n";
        const std::string copy = keepInHistory(b);
        QVERIFY(!std::filesystem::exists(corrected) && !std::filesystem::exists(report));
        QVERIFY(std::filesystem::exists(points));  // data, not coefficients: it stays
        const std::string stamp = copy.substr(0, copy.size() - std::strlen(".json"));
        QVERIFY(std::filesystem::exists(stamp + ".corrected.csv.gz"));
        QVERIFY(std::filesystem::exists(stamp + ".report.png"));
        // A second copy within the same microsecond would get a name of its own.
        QVERIFY(keepInHistory(b) != copy);
        std::filesystem::remove_all(studyHistoryFolder(folder_));
        std::filesystem::remove(points);
    }

    // Options this version cannot read back: the result is still listed, with why.
    void aResultWithUnreadableOptionsIsListed() {
        const std::string b = folder_ + "/b.csv" + kResultSuffix;
        std::ifstream in(b);
        nlohmann::ordered_json j = nlohmann::ordered_json::parse(in);
        j["options"]["threshold_mg"] = 5000;
        const std::string odd = folder_ + "/odd.csv" + kResultSuffix;
        writeFileAtomically(odd, j.dump(2));
        const StudyEntry e = readStudyEntry(odd);
        QVERIFY(e.optionsProblem.find("threshold_mg") != std::string::npos);
        j["fitted"] = "yes";  // a key of the wrong kind: unreadable, named, not a crash
        writeFileAtomically(odd, j.dump(2));
        const Study study = readStudy(folder_);
        QCOMPARE(study.entries.size(), std::size_t(3));
        QCOMPARE(study.unreadable.size(), std::size_t(2));
        std::filesystem::remove(odd);
    }

    // A GGIR CSV written for accepted calibrations only is told by the refused result it
    // has no row for.
    void aGgirCsvOfAcceptedOnesIsRecognised() {
        TableOptions acceptedOnly;
        acceptedOnly.ggirAcceptedOnly = true;
        writeStudyTables(folder_, {}, acceptedOnly);
        QVERIFY(ggirCsvAcceptedOnly(folder_, {}));
        writeStudyTables(folder_, {}, {});
        QVERIFY(!ggirCsvAcceptedOnly(folder_, {}));
        for (const char* table : {"accelcal-summary.csv", "accelcal-ggir-coefficients.csv",
                                  "accelcal-biobank-files.csv"})
            std::filesystem::remove(folder_ + "/" + table);
        QVERIFY(!ggirCsvAcceptedOnly(folder_, {}));
    }

    void aFileThatIsNotThereIsNamed() {
        try {
            readStudy(dir_.filePath("nowhere").toStdString());
            QFAIL("no error");
        } catch (const Error& e) {
            QVERIFY(std::string(e.what()).find("nowhere") != std::string::npos);
        }
    }
};

QTEST_GUILESS_MAIN(StudyTest)
#include "test_study.moc"
