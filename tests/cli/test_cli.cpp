// SPDX-License-Identifier: GPL-3.0-or-later
// accelcal-cli end to end, as a user runs it: simulate a recording, calibrate it
// (with a bad file among the good), read the JSON, check exit codes and messages.
#include <QtTest>

#include <cmath>

#include "cli_runner.h"
#include "test_support.h"

using accelcal::test::cli;
using accelcal::test::outputOf;
using accelcal::test::readJson;
using Run = accelcal::test::CliRun;

class CliTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString recording_;

private slots:
    void initTestCase() {
        recording_ = dir_.filePath("day.csv");
        const Run r =
            cli({"simulate", "--days", "1", "--rate", "20", "--seed", "5", "--quiet", recording_});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(QFileInfo::exists(recording_));
        QVERIFY(QFileInfo::exists(dir_.filePath("day.truth.json")));
    }

    void calibratesAndWritesTheJsonResult() {
        const QString out = dir_.filePath("results");
        const Run r = cli({"calibrate", recording_, "--out", out});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.contains("accepted"), qPrintable(r.out));
        const auto j = readJson(outputOf(out, "day.csv", ".calibration.json"));
        for (const char* key : {"file",
                                "format",
                                "samples",
                                "sample_rate_hz",
                                "duration_h",
                                "window_s",
                                "threshold_mg",
                                "windows",
                                "still_windows",
                                "sphere",
                                "method",
                                "offset_g",
                                "scale",
                                "temperature_coefficient_g_per_c",
                                "reference_temperature_c",
                                "standard_error",
                                "error_before_mg",
                                "error_after_mg",
                                "iterations",
                                "accepted",
                                "qc",
                                "findings",
                                "norm_mean_before_g",
                                "norm_mean_after_g",
                                "norm_sd_before_mg",
                                "norm_sd_after_mg",
                                "calibration_uncertainty_mg",
                                "distinct_orientations"})
            QVERIFY2(j.contains(key), key);
        // The verdict first, as a code with its sentence; qc keeps the sentences.
        QCOMPARE(j["findings"][0]["code"].get<std::string>(), std::string("calibrated"));
        QCOMPARE(j["findings"][0]["kind"].get<std::string>(), std::string("verdict"));
        QCOMPARE(j["findings"][0]["sentence"], j["qc"][0]);
        QVERIFY(j["calibration_uncertainty_mg"].get<double>() < 1);
        QVERIFY(j["distinct_orientations"].get<int>() >= 20);
        // The seed write-up's figures: ||v|| off 1 g before, on it after, and less spread.
        QVERIFY(std::fabs(j["norm_mean_after_g"].get<double>() - 1) < 0.001);
        QVERIFY(j["norm_sd_after_mg"].get<double>() < j["norm_sd_before_mg"].get<double>());
        QCOMPARE(j["format"].get<std::string>(), std::string("csv"));
        QCOMPARE(j["samples"].get<long>(), 86400L * 20);
        QVERIFY(std::fabs(j["sample_rate_hz"].get<double>() - 20) < 1e-3);
        QVERIFY(std::fabs(j["duration_h"].get<double>() - 24) < 0.01);
        QCOMPARE(j["method"].get<std::string>(), std::string("robust"));
        QVERIFY(j["accepted"].get<bool>());
        QVERIFY(j["sphere"]["populated"].get<bool>());
        QVERIFY(j["standard_error"]["offset_g"][2].get<double>() > 0);
        QVERIFY(j["error_after_mg"].get<double>() < 1.0);
        QVERIFY(j["qc"].is_array() && !j["qc"].empty());
        // The coefficients are those of the truth file, in GGIR's form.
        const auto truth = readJson(dir_.filePath("day.truth.json"));
        const double tm = j["reference_temperature_c"].get<double>();
        for (int a = 0; a < 3; ++a) {
            const double s = truth["scale"][a].get<double>();
            const double k = truth["temperature_coefficient_g_per_c"][a].get<double>();
            const double o = truth["offset_g"][a].get<double>() +
                             (tm - truth["reference_temperature_c"].get<double>()) * k / s;
            QVERIFY(std::fabs(j["scale"][a].get<double>() - s) < 2e-4);
            QVERIFY(std::fabs(j["offset_g"][a].get<double>() - o) < 2e-4);
        }
    }

    void otherMethodsAndOptions() {
        const QString out = dir_.filePath("converged");
        const Run r = cli({"calibrate", "--method", "converged", "--threshold", "12", "--window",
                           "5", recording_, "--out", out});
        QCOMPARE(r.exitCode, 0);
        const auto j = readJson(outputOf(out, "day.csv", ".calibration.json"));
        QCOMPARE(j["method"].get<std::string>(), std::string("converged"));
        QCOMPARE(j["threshold_mg"].get<double>(), 12.0);
        QCOMPARE(j["window_s"].get<double>(), 5.0);
        QVERIFY(j["standard_error"]["scale"][0].get<double>() >
                0);  // every method: from the jackknife
        QVERIFY(j["accepted"].get<bool>());
    }

    void oneBadFileDoesNotStopTheOthers() {
        const QString bad = dir_.filePath("broken.csv");
        {
            QFile f(bad);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("time,x,y,z\n1,2,3\n");
        }
        const QString missing = dir_.filePath("missing.csv");
        const QString out = dir_.filePath("mixed");
        const Run r = cli({"calibrate", "--quiet", bad, recording_, missing, "--out", out});
        QCOMPARE(r.exitCode, 1);
        const QStringList lines = r.err.trimmed().split('\n');
        QCOMPARE(lines.size(), 2);  // one line per failed file, each naming it
        QVERIFY2(lines[0].contains("broken.csv"), qPrintable(r.err));
        QVERIFY2(lines[1].contains("missing.csv") && lines[1].contains("no such file"),
                 qPrintable(r.err));
        QVERIFY(QFileInfo::exists(outputOf(out, "day.csv", ".calibration.json")));
        QVERIFY(!QFileInfo::exists(outputOf(out, "broken.csv", ".calibration.json")));
        // The result, the run's summary, its GGIR CSV and biobank files.csv: no partial files.
        QCOMPARE(
            QDir(out).entryList(QDir::Files),
            QStringList({"accelcal-biobank-files.csv", "accelcal-ggir-coefficients.csv",
                         "accelcal-summary.csv",
                         QFileInfo(outputOf(out, "day.csv", ".calibration.json")).fileName()}));
    }

    // A list of stretches excluded by hand (as the desktop application saves it): their
    // windows are neither still nor data; a list that cannot be read is a usage error.
    void excludedStretches() {
        const QString list = dir_.filePath("exclusions.csv");
        accelcal::test::writeText(list.toStdString(),
                                  "start,end,reason\n# the first morning, off the wrist\n"
                                  "2026-01-05 06:00:00,2026-01-05 10:00:00,not worn\n");
        const QString out = dir_.filePath("excluded");
        QCOMPARE(
            cli({"calibrate", recording_, "--out", out, "--exclude", list, "--quiet"}).exitCode, 0);
        const auto j = readJson(outputOf(out, "day.csv", ".calibration.json"));
        QCOMPARE(j["excluded_windows"].get<int>(), 4 * 360);
        QCOMPARE(j["options"]["exclusions"][0]["reason"].get<std::string>(),
                 std::string("not worn"));
        const auto all =
            readJson(outputOf(dir_.filePath("results"), "day.csv", ".calibration.json"));
        QVERIFY(j["complete_windows"].get<int>() <= all["complete_windows"].get<int>() - 4 * 360);
        accelcal::test::writeText(list.toStdString(), "2026-01-05 10:00:00,2026-01-05 06:00:00\n");
        const Run bad = cli({"calibrate", recording_, "--out", out, "--exclude", list});
        QCOMPARE(bad.exitCode, 2);
        QVERIFY2(bad.err.contains("ends before it starts") && bad.err.contains("line 1"),
                 qPrintable(bad.err));
    }

    void refusedCalibrationIsAResult() {
        // A 20 minute recording: too short, refused, but processed.
        const QString shortFile = dir_.filePath("short.csv");
        QCOMPARE(
            cli({"simulate", "--days", "0.014", "--rate", "10", "--quiet", shortFile}).exitCode, 0);
        const QString out = dir_.filePath("short-results");
        const Run r = cli({"calibrate", shortFile, "--out", out});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.contains("not calibrated"), qPrintable(r.out));
        const auto j = readJson(outputOf(out, "short.csv", ".calibration.json"));
        QVERIFY(!j["accepted"].get<bool>());
        QVERIFY(j["error_after_mg"].is_null());
        QCOMPARE(j["applied"]["scale"][0].get<double>(), 1.0);
        QVERIFY(j["qc"].dump().find("too short") != std::string::npos);
        QCOMPARE(j["findings"][0]["code"].get<std::string>(), std::string("not_calibrated"));
        QCOMPARE(j["findings"][1]["code"].get<std::string>(), std::string("too_short"));
        QVERIFY(
            j["calibration_uncertainty_mg"].is_null());  // no fit, nothing to be uncertain about
    }

    // `simulate OUT.cwa` writes an Axivity file: its bytes as docs/formats.md has them
    // (checked here, not by our reader), and the truth is found from it. A name of
    // another format, or a rate a .cwa cannot hold, is refused with nothing written.
    void simulatesADeviceFileOnlyUnderItsOwnName() {
        const QString cwa = dir_.filePath("device.cwa");
        Run r = cli({"simulate", "--days", "1", "--seed", "3", "--quiet", cwa});
        QCOMPARE(r.exitCode, 0);
        QFile f(cwa);
        QVERIFY(f.open(QIODevice::ReadOnly));
        const QByteArray bytes = f.readAll();
        const qint64 blocks = (86400LL * 100 + 119) / 120;  // 120 packed samples a block
        QCOMPARE(bytes.size(), 1024 + 512 * blocks);
        QCOMPARE(bytes.left(2), QByteArray("MD"));
        QCOMPARE(static_cast<unsigned char>(bytes[36]), 0x40u | 10u);  // ±8 g, 100 Hz
        QCOMPARE(bytes.mid(1024, 2), QByteArray("AX"));
        QCOMPARE(static_cast<unsigned char>(bytes[1024 + 25]), 0x30u);  // 3 axes, packed
        QCOMPARE(static_cast<unsigned char>(bytes[1024 + 28]), 120u);   // samples in block 0
        const QString out = dir_.filePath("device-results");
        QCOMPARE(cli({"calibrate", "--quiet", cwa, "--out", out}).exitCode, 0);
        const auto j = readJson(outputOf(out, "device.cwa", ".calibration.json"));
        const auto truth = readJson(dir_.filePath("device.truth.json"));
        QCOMPARE(j["format"].get<std::string>(), std::string("cwa"));
        QVERIFY(std::fabs(j["sample_rate_hz"].get<double>() - 100) < 1e-6);
        QVERIFY(j["accepted"].get<bool>());
        for (int a = 0; a < 3; ++a)
            QVERIFY2(std::fabs(j["intercept_form"]["intercept_g"][a].get<double>() -
                               truth["intercept_form"]["intercept_g"][a].get<double>()) < 1e-3,
                     qPrintable(QString::fromStdString(j["intercept_form"].dump())));

        r = cli({"simulate", "--days", "1", dir_.filePath("device.bin")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("OUT.csv, OUT.csv.gz or OUT.cwa"), qPrintable(r.err));
        r = cli({"simulate", "--days", "1", "--rate", "30", dir_.filePath("slow.cwa")});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("slow.cwa") && r.err.contains("6.25, 12.5"), qPrintable(r.err));
        for (const QString& name : QDir(dir_.path()).entryList(QDir::Files))
            QVERIFY2(!name.startsWith("device.bin") && !name.startsWith("slow"), qPrintable(name));
    }

    void usageErrors() {
        QCOMPARE(cli({"calibrate", recording_}).exitCode,
                 2);  // no --out: never next to the input unasked
        QCOMPARE(cli({"calibrate", "--method", "magic", recording_, "--out", dir_.path()}).exitCode,
                 2);
        QCOMPARE(
            cli({"calibrate", "--threshold", "abc", recording_, "--out", dir_.path()}).exitCode, 2);
        QCOMPARE(cli({"calibrate", "--max-uncertainty-mg", "-1", recording_, "--out", dir_.path()})
                     .exitCode,
                 2);
        QCOMPARE(cli({"calibrate", "--min-orientations", "0", recording_, "--out", dir_.path()})
                     .exitCode,
                 2);
        QCOMPARE(cli({"frobnicate"}).exitCode, 2);
        const Run r = cli({"calibrate", "--bogus", recording_, "--out", dir_.path()});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("unknown option --bogus"));
    }

    void helpAndVersion() {
        Run r = cli({"--version"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.startsWith("accelcal-cli "));
        r = cli({"--help"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.contains("calibrate") && r.out.contains("simulate"));
        r = cli({"calibrate", "--help"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.contains("--threshold MG"));
        r = cli({"simulate", "--help"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(r.out.contains("--seed"));
    }
};

QTEST_GUILESS_MAIN(CliTest)
#include "test_cli.moc"
