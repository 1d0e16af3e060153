// SPDX-License-Identifier: GPL-3.0-or-later
// accelcal-cli over many files: a folder with a corrupt file among good ones, both cores,
// the summary and GGIR CSVs, skipping what is up to date, coefficients from a file,
// corrected exports (refused files write none unless forced), list files, summarize,
// and Ctrl-C in the middle of an export.
#include <QtTest>

#include <QImage>

#include <signal.h>

#include "cli_runner.h"
#include "test_support.h"

using accelcal::test::cli;
using accelcal::test::CliRun;
using accelcal::test::outputOf;
using accelcal::test::readJson;

namespace {

// The summary CSV as rows of fields (no field of ours holds a newline).
QList<QStringList> readSummary(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return {};
    QList<QStringList> rows;
    for (const QString& line : QString::fromUtf8(f.readAll()).trimmed().split('\n')) {
        QStringList fields;
        QString field;
        bool quoted = false;
        for (int i = 0; i < line.size(); ++i) {
            const QChar c = line[i];
            if (quoted && c == '"' && i + 1 < line.size() && line[i + 1] == '"')
                field += c, ++i;
            else if (c == '"')
                quoted = !quoted;
            else if (c == ',' && !quoted)
                fields << field, field.clear();
            else
                field += c;
        }
        rows << (fields << field);
    }
    return rows;
}

QDateTime modified(const QString& path) {
    return QFileInfo(path).lastModified();
}

}  // namespace

class BatchTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString study_;  // three good recordings and a corrupt one

private slots:
    void initTestCase() {
        study_ = dir_.filePath("study");
        QDir().mkpath(study_);
        for (int seed = 1; seed <= 3; ++seed)
            QCOMPARE(cli({"simulate", "--days", "1", "--rate", "10", "--seed",
                          QString::number(seed), "--quiet", study_ + QString("/p%1.csv").arg(seed)})
                         .exitCode,
                     0);
        accelcal::test::writeText((study_ + "/p0-corrupt.csv").toStdString(),
                                  "time,x,y,z\n1,2,3\nnot,a,recording,at all\n");
    }

    void aFolderWithACorruptFileOnBothCores() {
        const QString out = dir_.filePath("out");
        const CliRun r = cli({"calibrate", study_, "--out", out, "--jobs", "2", "--corrected"});
        QCOMPARE(r.exitCode, 1);  // one file failed; the others are done
        QVERIFY2(r.err.contains("p0-corrupt.csv"), qPrintable(r.err));
        QCOMPARE(r.err.trimmed().count('\n'), 0);  // one line for it
        const auto rows = readSummary(out + "/accelcal-summary.csv");
        QCOMPARE(rows.size(), 5);
        QCOMPARE(rows[0].mid(0, 3), (QStringList{"file", "status", "accepted"}));
        QVERIFY(rows[1][0].endsWith("p0-corrupt.csv"));  // the order given (sorted in a folder)
        QCOMPARE(rows[1][1], QString("failed"));
        for (int i = 2; i <= 4; ++i) {
            QCOMPARE(rows[i][1], QString("calibrated"));
            QCOMPARE(rows[i][2], QString("yes"));
            QVERIFY(rows[i][5].toDouble() < 1.0);  // error after, mg
            QVERIFY(
                QFileInfo::exists(rows[i][rows[0].indexOf("corrected")]));  // the corrected file
            // The identifiability figures: a day of simulated wear is well determined.
            QVERIFY(rows[i][rows[0].indexOf("calibration_uncertainty_mg")].toDouble() < 1.0);
            QVERIFY(rows[i][rows[0].indexOf("distinct_orientations")].toInt() >= 20);
            QCOMPARE(rows[i][rows[0].indexOf("findings")], QString("calibrated"));
        }
        // GGIR's CSV: the three files with coefficients, none for the failure.
        QFile ggir(out + "/accelcal-ggir-coefficients.csv");
        QVERIFY(ggir.open(QIODevice::ReadOnly));
        const QStringList lines = QString::fromUtf8(ggir.readAll()).trimmed().split('\n');
        QCOMPARE(lines.size(), 4);
        QVERIFY(lines[0].startsWith("filename,scale.x,scale.y,scale.z,offset.x"));
        QVERIFY(lines[1].startsWith("\"p1.csv\",1.02"));
        // One core gives the same numbers.
        const QString single = dir_.filePath("out-single");
        QCOMPARE(cli({"calibrate", study_, "--out", single, "--quiet"}).exitCode, 1);
        const auto again = readSummary(single + "/accelcal-summary.csv");
        for (int i = 2; i <= 4; ++i)
            QCOMPARE(again[i].mid(0, 8), rows[i].mid(0, 8));
    }

    void theSummaryNamesARecordingOneWay() {
        // A path typed with "..": this run's row and summarize's rebuild both name the
        // recording by its absolute path, as its result stores it.
        const QString out = dir_.filePath("one-way");
        const QString typed = study_ + "/../study/p2.csv";
        QCOMPARE(cli({"calibrate", typed, "--out", out, "--quiet"}).exitCode, 0);
        const QString absolute = QFileInfo(study_ + "/p2.csv").canonicalFilePath();
        QCOMPARE(readSummary(out + "/accelcal-summary.csv")[1][0], absolute);
        QCOMPARE(cli({"summarize", out}).exitCode, 0);
        QCOMPARE(readSummary(out + "/accelcal-summary.csv")[1][0], absolute);
    }

    void upToDateResultsAreSkipped() {
        const QString out = dir_.filePath("out");
        const QString result = outputOf(out, "p1.csv", ".calibration.json");
        const QDateTime before = modified(result);
        CliRun r =
            cli({"calibrate", study_ + "/p1.csv", study_ + "/p2.csv", "--out", out, "--corrected"});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(r.out.count("up to date, skipped"), 2);
        QCOMPARE(modified(result), before);
        QCOMPARE(readSummary(out + "/accelcal-summary.csv")[1][1], QString("skipped"));
        // Other options make the old result stale; so does --force, and a newer input.
        r = cli(
            {"calibrate", study_ + "/p1.csv", "--out", out, "--corrected", "--threshold", "12"});
        QVERIFY(!r.out.contains("up to date"));
        QCOMPARE(readJson(result)["threshold_mg"].get<double>(), 12.0);
        r = cli({"calibrate", study_ + "/p1.csv", "--out", out, "--corrected", "--threshold", "12",
                 "--force"});
        QVERIFY(!r.out.contains("up to date"));
        QFile input(study_ + "/p2.csv");
        QVERIFY(input.open(QIODevice::ReadWrite));
        QVERIFY(input.setFileTime(QDateTime::currentDateTime().addSecs(60),
                                  QFileDevice::FileModificationTime));
        input.close();
        r = cli({"calibrate", study_ + "/p2.csv", "--out", out, "--corrected"});
        QVERIFY2(!r.out.contains("up to date"), qPrintable(r.out));
    }

    void coefficientsFromAFileInsteadOfAFit() {
        // GGIR's CSV of a run over the study: each file gets its own row.
        const QString coefficients = dir_.filePath("out-single/accelcal-ggir-coefficients.csv");
        const QString out = dir_.filePath("given");
        const CliRun r = cli({"calibrate", study_ + "/p3.csv", "--out", out, "--coefficients",
                              coefficients, "--corrected"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.contains("coefficients from") && r.out.contains("applied"),
                 qPrintable(r.out));
        const auto j = readJson(outputOf(out, "p3.csv", ".calibration.json"));
        QCOMPARE(j["method"].get<std::string>(), std::string("given"));
        QVERIFY(j["coefficients_from"].get<std::string>().find(
                    "accelcal-ggir-coefficients.csv (row 3, p3.csv)") != std::string::npos);
        const auto fitted =
            readJson(outputOf(dir_.filePath("out-single"), "p3.csv", ".calibration.json"));
        for (int a = 0; a < 3; ++a)
            QVERIFY(std::fabs(j["applied"]["scale"][a].get<double>() -
                              fitted["applied"]["scale"][a].get<double>()) < 1e-12);
        QVERIFY(j["accepted"].get<bool>());
        QVERIFY(QFileInfo::exists(outputOf(out, "p3.csv", ".corrected.csv")));
        // Again: up to date, until the coefficient file is newer than the result.
        const QStringList again = {"calibrate",      study_ + "/p3.csv", "--out",      out,
                                   "--coefficients", coefficients,       "--corrected"};
        QVERIFY2(cli(again).out.contains("up to date"), "the same coefficients: skipped");
        QFile file(coefficients);
        QVERIFY(file.open(QIODevice::ReadWrite));
        QVERIFY(file.setFileTime(QDateTime::currentDateTime().addSecs(60),
                                 QFileDevice::FileModificationTime));
        file.close();
        const CliRun redone = cli(again);
        QVERIFY2(redone.exitCode == 0 && !redone.out.contains("up to date"),
                 qPrintable(redone.out));
        // A file the CSV has no row for fails, naming both.
        QFile::copy(study_ + "/p1.csv", dir_.filePath("stranger.csv"));
        const CliRun stranger = cli({"calibrate", dir_.filePath("stranger.csv"), "--out", out,
                                     "--coefficients", coefficients});
        QCOMPARE(stranger.exitCode, 1);
        QVERIFY2(stranger.err.contains("stranger.csv") && stranger.err.contains("no row"),
                 qPrintable(stranger.err));
    }

    void aRefusedCalibrationWritesNoCorrectedFileUnlessForced() {
        const QString shortFile = dir_.filePath("lab.csv");
        QCOMPARE(cli({"simulate", "--days", "0.02", "--rate", "10", "--quiet", shortFile}).exitCode,
                 0);
        const QString out = dir_.filePath("refused");
        CliRun r = cli({"calibrate", shortFile, "--out", out, "--corrected"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.contains("No corrected file"), qPrintable(r.out));
        QVERIFY(!QFileInfo::exists(outputOf(out, "lab.csv", ".corrected.csv")));
        r = cli({"calibrate", shortFile, "--out", out, "--gzip", "--force-identity"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(QFileInfo(outputOf(out, "lab.csv", ".corrected.csv.gz")).size() > 1000);
        // As NumPy: none for the refused file either, then the raw values when forced.
        r = cli({"calibrate", shortFile, "--out", out, "--corrected-format", "npy", "--force"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(!QFileInfo::exists(outputOf(out, "lab.csv", ".corrected.npy")));
        r = cli({"calibrate", shortFile, "--out", out, "--corrected-format", "npy", "--force",
                 "--force-identity"});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(QFileInfo(outputOf(out, "lab.csv", ".corrected.npy")).size(),
                 qint64(192 + 0.02 * 86400 * 10 * 24));  // the header, then 24 bytes a sample
        // A compressed .npy is none numpy.load reads: refused before any work.
        r = cli({"calibrate", shortFile, "--out", out, "--corrected-format", "npy", "--gzip"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("--gzip") && r.err.contains(".npy"), qPrintable(r.err));
        // As HDF5: the same rule, and --gzip refused the same way.
        r = cli({"calibrate", shortFile, "--out", out, "--corrected-format", "hdf5", "--force"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(!QFileInfo::exists(outputOf(out, "lab.csv", ".corrected.h5")));
        r = cli({"calibrate", shortFile, "--out", out, "--corrected-format", "hdf5", "--force",
                 "--force-identity"});
        QCOMPARE(r.exitCode, 0);
        QFile h5(outputOf(out, "lab.csv", ".corrected.h5"));
        QVERIFY(h5.open(QIODevice::ReadOnly));
        QCOMPARE(h5.read(8), QByteArray("\x89HDF\r\n\x1a\n"));  // HDF5's signature
        QVERIFY(h5.size() > 0.02 * 86400 * 10 * 24);            // every sample, uncompressed
        r = cli({"calibrate", shortFile, "--out", out, "--corrected-format", "hdf5", "--gzip"});
        QCOMPARE(r.exitCode, 2);
        r = cli({"calibrate", shortFile, "--out", out, "--corrected-format", "hdf"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("csv, npy or hdf5"), qPrintable(r.err));
    }

    void listFilesAndSummarize() {
        const QString list = dir_.filePath("part-a.txt");
        accelcal::test::writeText(list.toStdString(),
                                  "# part A of the study\n" + (study_ + "/p1.csv").toStdString() +
                                      "\n\n  " + (study_ + "/p2.csv").toStdString() + "  \n");
        const QString out = dir_.filePath("split");
        QCOMPARE(cli({"calibrate", "--list", list, "--out", out, "--summary", "summary-a.csv",
                      "--quiet"})
                     .exitCode,
                 0);
        QCOMPARE(cli({"calibrate", study_ + "/p3*", "--out", out, "--summary", "summary-b.csv",
                      "--quiet"})
                     .exitCode,
                 0);
        QCOMPARE(readSummary(out + "/summary-a.csv").size(), 3);
        // Each summary is of the whole folder: this run's file first (the quoted glob
        // matched p3.csv), then the results already there.
        const auto partB = readSummary(out + "/summary-b.csv");
        QCOMPARE(partB.size(), 4);
        QVERIFY(partB[1][0].endsWith("p3.csv"));
        const CliRun r = cli({"summarize", out});
        QCOMPARE(r.exitCode, 0);
        const auto all = readSummary(out + "/accelcal-summary.csv");
        QCOMPARE(all.size(), 4);
        QVERIFY(all[3][0].endsWith("/study/p3.csv"));  // the recording's own path, from its result
        QCOMPARE(all[3][1], QString("calibrated"));
    }

    void aReportWithoutAScreen() {
        const QString out = dir_.filePath("reports");
        const CliRun r = cli({"calibrate", study_ + "/p1.csv", "--out", out, "--report"},
                             {"DISPLAY", "WAYLAND_DISPLAY", "QT_QPA_PLATFORM", "XAUTHORITY"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.out.contains(outputOf(out, "p1.csv", ".report.png")), qPrintable(r.out + r.err));
        const QImage png(outputOf(out, "p1.csv", ".report.png"));
        QCOMPARE(png.size(), QSize(1600, 1200));
        const auto j = readJson(outputOf(out, "p1.csv", ".calibration.json"));
        QCOMPARE(png.text("verdict"), QString("accepted"));
        QCOMPARE(png.text("error_after_mg"),
                 QString::number(j["error_after_mg"].get<double>(), 'f', 2));
        QVERIFY(
            png.text("scale_z").startsWith(QString::number(j["scale"][2].get<double>(), 'f', 5)));
        // The sphere was drawn (not the "cannot be drawn here" placeholder): orange points before.
        int orange = 0;
        for (int y = 547; y < 945; ++y)
            for (int x = 33; x < 431; ++x) {
                const QColor c = png.pixelColor(x, y);
                orange += c.red() > 190 && c.green() > 80 && c.green() < 170 && c.blue() < 100;
            }
        QVERIFY2(orange > 100, qPrintable(QString::number(orange)));
    }

    void ctrlCInTheMiddleOfAnExportLeavesNoPartialFile() {
        const QString big = dir_.filePath("week.csv");
        QCOMPARE(cli({"simulate", "--days", "2", "--rate", "50", "--quiet", big}).exitCode, 0);
        const QString out = dir_.filePath("interrupted");
        QDir().mkpath(out);
        QProcess p;
        p.start(ACCELCAL_CLI, {"calibrate", big, "--out", out, "--gzip"});
        QVERIFY(p.waitForStarted());
        // Interrupt once the corrected file is being written (its temporary is there).
        bool writing = false;
        for (int i = 0; i < 3000 && !writing && p.state() == QProcess::Running; ++i) {
            writing = !QDir(out).entryList({"*.partial-*"}, QDir::Files).isEmpty();
            if (!writing) QTest::qWait(5);
        }
        QVERIFY2(writing, "the export never started");
        ::kill(static_cast<pid_t>(p.processId()), SIGINT);
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitCode(), 130);
        QStringList left = QDir(out).entryList(QDir::Files);
        left.removeAll("accelcal-summary.csv");
        left.removeAll("accelcal-ggir-coefficients.csv");
        left.removeAll("accelcal-biobank-files.csv");
        QVERIFY2(left.isEmpty(),
                 qPrintable(left.join(", ")));  // no result, no partial corrected file
        QCOMPARE(readSummary(out + "/accelcal-summary.csv")[1][1], QString("cancelled"));
    }
};

QTEST_GUILESS_MAIN(BatchTest)
#include "test_batch.moc"
