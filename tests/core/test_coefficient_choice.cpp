// SPDX-License-Identifier: GPL-3.0-or-later
// Given coefficients and the device they are of: a coefficient file of another serial
// is refused unless asked; from a folder of results, the same serial's accepted result
// nearest in time is taken (never another device's, never a refused one). Recordings
// with a known truth, written by the device formats' own writers (GENEActiv .bin
// serial 012345, ActiGraph .gt3x serial TAS1E99999999).
#include <QtTest>

#include <nlohmann/json.hpp>

#include <filesystem>
#include <functional>
#include <sstream>

#include "accelcal/coefficient_choice.h"
#include "accelcal/error.h"
#include "accelcal/input_identity.h"
#include "accelcal/output_file.h"
#include "accelcal/pipeline.h"
#include "accelcal/readers.h"
#include "accelcal/result_json.h"
#include "accelcal/simulate.h"
#include "accelcal/still_point_tables.h"
#include "device_writers.h"
#include "test_support.h"
#include "text/csv_fields.h"

using namespace accelcal;

namespace {

constexpr double kDayS = 86400;

SimulationOptions device(double startDay, double days, std::uint64_t seed) {
    SimulationOptions o;
    o.days = days;
    o.rateHz = 10;
    o.seed = seed;
    o.startS += startDay * kDayS;
    return o;
}

Coefficients otherTruth() {
    Coefficients c = defaultMiscalibration();
    c.offsetG = {-0.03, 0.025, -0.02};
    c.scale = {1.02, 0.985, 1.01};
    return c;
}

// The result of a recording, as the command line writes it (with its identity).
std::string calibrateInto(const std::string& recording, const std::string& folder,
                          const PipelineOptions& options = {}) {
    const FileCalibration f = calibrateFile(recording, options);
    ResultWriteOptions write;
    write.input = identifyInput(recording);
    const std::string path =
        folder + "/" + std::filesystem::path(recording).filename().string() + kResultSuffix;
    writeFileAtomically(path, resultToJson(f, write));
    return path;
}

// The rows of a still-point table whose mean x passes keep (the header kept).
std::string rowsWhere(const std::string& table, const std::function<bool(double)>& keep) {
    std::istringstream in(table);
    std::string line, out;
    std::getline(in, line);
    out = line + "\n";
    while (std::getline(in, line))
        if (keep(std::stod(splitCsvLine(line)[5]))) out += line + "\n";
    return out;
}

}  // namespace

class CoefficientChoiceTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    std::string results_, early_, late_, otherDevice_, shortLab_;

    std::string path(const std::string& name) const {
        return dir_.filePath(QString::fromStdString(name)).toStdString();
    }

private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        results_ = path("results");
        std::filesystem::create_directories(results_);
        // One GENEActiv (serial 012345) recorded on days 0-2 and 20-22, an ActiGraph of
        // another miscalibration on days 8.5-11.5, and a 2-hour lab recording of the
        // GENEActiv on day 12: too short to fit, nearest to the ActiGraph's in time and
        // to the GENEActiv's second recording among its own.
        auto write = [&](const SimulationOptions& o, const std::string& name, bool gt3x) {
            SimulatedRecording source(o);
            const std::string p = path(name);
            if (gt3x)
                test::writeGt3x(source, p);
            else
                test::writeGeneactivBin(source, p);
            return p;
        };
        early_ = write(device(0, 2, 1), "early.bin", false);
        late_ = write(device(20, 2, 2), "late.bin", false);
        SimulationOptions actigraph = device(8.5, 3, 3);
        actigraph.truth = otherTruth();
        otherDevice_ = write(actigraph, "other.gt3x", true);
        shortLab_ = write(device(12, 2.0 / 24, 4), "lab.bin", false);
        for (const std::string& r : {early_, late_, otherDevice_})
            QVERIFY2(readCoefficients(calibrateInto(r, results_)).accepted, r.c_str());
        // A refused result of the same serial, nearer in time than both: never chosen.
        PipelineOptions strict;
        strict.calibration.acceptErrorMg = 0.1;
        SimulatedRecording nearSource(device(11.5, 0.5, 5));
        const std::string near = path("near.bin");
        test::writeGeneactivBin(nearSource, near);
        const std::string refused = calibrateInto(near, results_, strict);
        QVERIFY(!readCoefficients(refused).accepted);
        QCOMPARE(readCoefficients(refused).serial, std::string("012345"));
    }

    void aFolderGivesTheSameDevicesNearestAcceptedResult() {
        PipelineOptions options;
        options.coefficientsFile = results_;
        const FileCalibration f = calibrateFile(shortLab_, options);
        QVERIFY2(f.result.coefficientsFrom.find("late.bin") != std::string::npos,
                 f.result.coefficientsFrom.c_str());
        QVERIFY(hasFinding(f.result.findings, finding::kFromSameDevice));
        QCOMPARE(f.result.coefficientsRecording, std::string("late.bin"));
        QCOMPARE(f.result.coefficientsSerial, std::string("012345"));
        const auto j = nlohmann::json::parse(resultToJson(f));
        QCOMPARE(j["coefficients_recording"].get<std::string>(), std::string("late.bin"));
        QVERIFY(!hasFinding(f.result.findings, finding::kDeviceNotChecked));
        const FileCalibration late = calibrateFile(late_, {});
        for (int a = 0; a < 3; ++a)
            QCOMPARE(f.result.coefficients.scale[a], late.result.coefficients.scale[a]);
        // Its own earlier result is never its own coefficients' source: early.bin gets late.bin's.
        const FileCalibration e = calibrateFile(early_, options);
        QVERIFY2(e.result.coefficientsFrom.find("late.bin") != std::string::npos,
                 e.result.coefficientsFrom.c_str());
    }

    void aFolderWithoutTheDeviceIsAnError() {
        // The ActiGraph has no other recording: no coefficients, and a plain reason.
        PipelineOptions options;
        options.coefficientsFile = results_;
        try {
            calibrateFile(otherDevice_, options);
            QFAIL("no error");
        } catch (const Error& e) {
            QVERIFY2(std::string(e.what()).find("TAS1E99999999") != std::string::npos, e.what());
        }
        // A recording that does not say its serial cannot be matched.
        CoefficientTarget noSerial{"x.csv", "", 0, 1};
        QVERIFY_THROWS_EXCEPTION(Error, nearestOfSameDevice(results_, noSerial));
    }

    void anotherDevicesFileIsRefusedUnlessAsked() {
        PipelineOptions options;
        options.coefficientsFile = results_ + "/other.gt3x" + kResultSuffix;
        const FileCalibration refused = calibrateFile(shortLab_, options);
        QVERIFY(!refused.result.accepted);
        QCOMPARE(refused.result.findings.front().code, std::string(finding::kGivenRefused));
        QVERIFY(hasFinding(refused.result.findings, finding::kOtherDevice));
        QVERIFY(refused.result.applied().isIdentity());
        options.anyDevice = true;
        const FileCalibration allowed = calibrateFile(shortLab_, options);
        QVERIFY(!hasFinding(allowed.result.findings, finding::kOtherDevice));
        QVERIFY(hasFinding(allowed.result.findings, finding::kOtherDeviceAllowed));
        // The same device's file is applied without a word about the device.
        options.anyDevice = false;
        options.coefficientsFile = results_ + "/late.bin" + kResultSuffix;
        const FileCalibration same = calibrateFile(shortLab_, options);
        QVERIFY(same.result.accepted);
        QVERIFY(!hasFinding(same.result.findings, finding::kOtherDevice));
        QVERIFY(!hasFinding(same.result.findings, finding::kDeviceNotChecked));
    }

    // Two recordings of one device, each without one side of the sphere (one never
    // pointed x down, the other never x up): alone neither can be calibrated; their
    // still windows pooled recover the device's truth.
    void pooledRecordingsRecoverTheTruth() {
        const SimulationOptions o = device(0, 2, 1);
        SimulatedRecording source(o);
        const FileCalibration whole = calibrateReader(source, {});
        const std::string table = stillPointTableCsv(whole);
        test::writeText(path("no-x-down.csv"), rowsWhere(table, [](double x) { return x > -0.3; }));
        test::writeText(path("no-x-up.csv"), rowsWhere(table, [](double x) { return x < 0.3; }));
        const StillPointTable a = readStillPointTable(path("no-x-down.csv"));
        const StillPointTable b = readStillPointTable(path("no-x-up.csv"));
        QVERIFY(a.points.hasTemperature() && a.points.size() > 100 && b.points.size() > 100);
        for (const StillPointTable* alone : {&a, &b}) {
            const CalibrationResult r = calibrate(alone->points, {});
            QVERIFY(!r.accepted);
            QVERIFY(hasFinding(r.findings, finding::kSphereNotCovered));
        }
        std::vector<Finding> notes;
        const StillPoints pooled = poolStillPoints(a.points, "", {b}, false, notes);
        QCOMPARE(pooled.size(), a.points.size() + b.points.size());
        QVERIFY(hasFinding(notes, finding::kPooled) &&
                hasFinding(notes, finding::kDeviceNotChecked));
        const CalibrationResult r = calibrate(pooled, {});
        QVERIFY2(r.accepted, r.briefReport().c_str());
        double worstMg = 0;
        for (double t : {18.0, 25.0, 32.0})
            for (double raw : {-1.0, 0.0, 1.0})
                for (int axis = 0; axis < 3; ++axis)
                    worstMg =
                        std::max(worstMg, 1000 * std::fabs(r.coefficients.apply(axis, raw, t) -
                                                           o.truth.apply(axis, raw, t)));
        qInfo(
            "pooled fit on %zu + %zu still windows: within %.2f mg of the truth (-1, 0, 1 g; 18-32 "
            "°C)",
            a.points.size(), b.points.size(), worstMg);
        QVERIFY(worstMg < 3);
    }

    // Through the pipeline: a 2-hour lab recording, too short alone, fitted with the
    // still windows of the same device's week; another device's table is refused.
    void aShortRecordingPoolsTheSameDevicesTable() {
        const FileCalibration late = calibrateFile(late_, {});
        test::writeText(path("late.still-points.csv"), stillPointTableCsv(late));
        QVERIFY(!calibrateFile(shortLab_, {}).result.accepted);
        PipelineOptions options;
        options.poolTables = {path("late.still-points.csv")};
        const FileCalibration pooled = calibrateFile(shortLab_, options);
        QVERIFY2(pooled.result.accepted, pooled.result.briefReport().c_str());
        QVERIFY(hasFinding(pooled.result.findings, finding::kPooled));
        QVERIFY(!hasFinding(pooled.result.findings, finding::kDeviceNotChecked));
        QVERIFY(pooled.result.stillWindows > late.result.stillWindows);
        const FileCalibration other = calibrateFile(otherDevice_, {});
        test::writeText(path("other.still-points.csv"), stillPointTableCsv(other));
        options.poolTables = {path("other.still-points.csv")};
        QVERIFY_THROWS_EXCEPTION(Error, calibrateFile(shortLab_, options));
        options.anyDevice = true;
        QVERIFY(hasFinding(calibrateFile(shortLab_, options).result.findings,
                           finding::kOtherDeviceAllowed));
        test::writeText(path("not-a-table.csv"), "time,x,y,z\n0,0,0,1\n");
        options.poolTables = {path("not-a-table.csv")};
        QVERIFY_THROWS_EXCEPTION(Error, calibrateFile(shortLab_, options));
    }

    // Real recordings: an AX3 (.cwa) given ActiGraph coefficients (a .gt3x's result) is
    // refused; given coefficients of its own serial, it is not refused for the device.
    void aRealAx3RefusesAnActigraphsCoefficients() {
        ACCELCAL_SHARED_FILE(ax3, "data/cwa/ax3_testfile.cwa");
        const std::string serial = openRecording(ax3, {})->info().serial;
        QVERIFY(!serial.empty());
        PipelineOptions options;
        options.coefficientsFile = results_ + "/other.gt3x" + kResultSuffix;
        const FileCalibration refused = calibrateFile(ax3, options);
        QVERIFY(hasFinding(refused.result.findings, finding::kOtherDevice));
        QVERIFY(refused.result.applied().isIdentity());
        auto own = nlohmann::json::parse(resultToJson(calibrateFile(late_, {})));
        own["serial"] = serial;
        test::writeText(path("own-serial.json"), own.dump());
        options.coefficientsFile = path("own-serial.json");
        const FileCalibration same = calibrateFile(ax3, options);
        QVERIFY(!hasFinding(same.result.findings, finding::kOtherDevice));
        QVERIFY(!hasFinding(same.result.findings, finding::kDeviceNotChecked));
    }

    void anUnknownSerialIsSaid() {
        CoefficientRecord record;
        record.source = "ggir.csv (row 1)";
        const CoefficientTarget target{shortLab_, "012345", 0, 1};
        const GivenCoefficients fromCsv = givenFromRecord(record, target, false);
        QVERIFY(hasFinding(fromCsv.findings, finding::kDeviceNotChecked));
        record.serial = "012345";
        QVERIFY(givenFromRecord(record, target, false).findings.empty());
        record.serial = "999";
        const GivenCoefficients other = givenFromRecord(record, target, false);
        QCOMPARE(other.findings.size(), std::size_t(1));
        QCOMPARE(other.findings[0].kind, FindingKind::Refusal);
    }
};

QTEST_GUILESS_MAIN(CoefficientChoiceTest)
#include "test_coefficient_choice.moc"
