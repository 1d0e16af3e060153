// SPDX-License-Identifier: GPL-3.0-or-later
// One results folder for a whole study, as a multi-site study uses it: recordings with
// one file name from two sites, split and concurrent runs, re-runs after a recording was
// replaced, output names that would hit an input, a subset re-run and signals that must
// not lose rows of the GGIR CSV, partial files of killed runs, the umask, participant
// data in headers, and the command line's option rules.
#include <QtTest>

#include <fstream>

#include <signal.h>
#include <sys/stat.h>
#include <utime.h>

#include "accelcal/simulate.h"
#include "cli_runner.h"
#include "device_writers.h"
#include "test_support.h"

using accelcal::test::cli;
using accelcal::test::CliRun;
using accelcal::test::outputOf;
using accelcal::test::readJson;
using accelcal::test::sha256;

namespace {

QStringList filesIn(const QString& dir) {
    return QDir(dir).entryList(QDir::Files | QDir::Hidden, QDir::Name);
}

QStringList partialsIn(const QString& dir) {
    return QDir(dir).entryList({"*.partial-*"}, QDir::Files | QDir::Hidden);
}

// Rows of a CSV without quoted commas (the GGIR CSV's file names, our summaries' paths).
QStringList dataLines(const QString& path) {
    QFile f(path);
    if (!f.open(QIODevice::ReadOnly)) return {};
    QStringList lines = QString::fromUtf8(f.readAll()).trimmed().split('\n');
    lines.removeFirst();
    return lines;
}

std::array<double, 3> offsets(const nlohmann::json& result) {
    return {result["offset_g"][0].get<double>(), result["offset_g"][1].get<double>(),
            result["offset_g"][2].get<double>()};
}

QString canonical(const QString& path) {
    return QFileInfo(path).canonicalFilePath();
}

// Sets a file's modification time (as cp -p keeps one).
void setModified(const QString& path, const QDateTime& when) {
    const utimbuf times{when.toSecsSinceEpoch(), when.toSecsSinceEpoch()};
    QVERIFY(::utime(path.toLocal8Bit().constData(), &times) == 0);
}

// Starts a run and waits until one of its outputs is being written (a partial file).
bool startAndWaitForWriting(QProcess& p, const QStringList& args, const QString& out) {
    p.start(ACCELCAL_CLI, args);
    if (!p.waitForStarted()) return false;
    for (int i = 0; i < 6000 && p.state() == QProcess::Running; ++i) {
        if (!partialsIn(out).isEmpty()) return true;
        QTest::qWait(5);
    }
    return false;
}

}  // namespace

class StudyFolderTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString siteA_, siteB_;  // siteA/P01.csv and siteB/P01.csv: two recordings, one name
    std::array<double, 3> offsetsA_{}, offsetsB_{};  // each fitted alone, in its own folder
    QString study_;                                  // p1..p3.csv
    QString big_;  // two days at 50 Hz: its corrected export takes a while

    QString path(const QString& name) { return dir_.filePath(name); }

    // Each P01.csv's result in the folder is its own: the stored path is its path and the
    // coefficients are those it gets alone.
    void checkOwnResults(const QString& out) {
        const QStringList results =
            QDir(out).entryList({"P01.csv.*.calibration.json"}, QDir::Files);
        QCOMPARE(results.size(), 2);
        int matched = 0;
        for (const QString& name : results) {
            const auto j = readJson(QDir(out).filePath(name));
            const QString input = QString::fromStdString(j["input"]["path"].get<std::string>());
            const auto fitted = offsets(j);
            const auto& expected = input == canonical(siteA_) ? offsetsA_ : offsetsB_;
            QVERIFY2(input == canonical(siteA_) || input == canonical(siteB_), qPrintable(input));
            for (int a = 0; a < 3; ++a)
                QCOMPARE(fitted[a], expected[a]);
            ++matched;
        }
        QCOMPARE(matched, 2);
    }

private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        QDir().mkpath(path("siteA"));
        QDir().mkpath(path("siteB"));
        siteA_ = path("siteA/P01.csv");
        siteB_ = path("siteB/P01.csv");
        // Different seeds: different miscalibrations, so a swapped result shows.
        QCOMPARE(
            cli({"simulate", "--days", "1", "--rate", "10", "--seed", "1", "-q", siteA_}).exitCode,
            0);
        QCOMPARE(cli({"simulate", "--days", "1", "--rate", "10", "--seed", "2", "--offset",
                      "0.03,-0.02,0.01", "-q", siteB_})
                     .exitCode,
                 0);
        QCOMPARE(cli({"calibrate", siteA_, "-o", path("alone-A"), "-q"}).exitCode, 0);
        QCOMPARE(cli({"calibrate", siteB_, "-o", path("alone-B"), "-q"}).exitCode, 0);
        offsetsA_ = offsets(readJson(outputOf(path("alone-A"), "P01.csv", ".calibration.json")));
        offsetsB_ = offsets(readJson(outputOf(path("alone-B"), "P01.csv", ".calibration.json")));
        QVERIFY(std::abs(offsetsA_[0] - offsetsB_[0]) > 1e-3);
        study_ = path("study");
        QDir().mkpath(study_);
        for (int seed = 1; seed <= 3; ++seed)
            QCOMPARE(cli({"simulate", "--days", "1", "--rate", "10", "--seed",
                          QString::number(seed + 10), "-q", study_ + QString("/p%1.csv").arg(seed)})
                         .exitCode,
                     0);
        big_ = path("big/week.csv");
        QDir().mkpath(path("big"));
        QCOMPARE(cli({"simulate", "--days", "2", "--rate", "50", "-q", big_}).exitCode, 0);
    }

    void sameFileNameFromTwoSitesInTwoRuns() {
        const QString out = path("same-name");
        QCOMPARE(cli({"calibrate", siteA_, "-o", out, "-q"}).exitCode, 0);
        const CliRun second = cli({"calibrate", siteB_, "-o", out});
        QCOMPARE(second.exitCode, 0);
        QVERIFY2(!second.out.contains("up to date"),
                 qPrintable(second.out));  // was: skipped, given A's result
        checkOwnResults(out);
        // GGIR picks a row by file name alone: neither gets one, and the run says why.
        QVERIFY2(second.err.contains("no row for P01.csv"), qPrintable(second.err));
        QVERIFY(dataLines(out + "/accelcal-ggir-coefficients.csv").isEmpty());
        QCOMPARE(dataLines(out + "/accelcal-summary.csv").size(), 2);
        // Re-runs find each its own result.
        const CliRun again = cli({"calibrate", siteA_, "-o", out});
        QVERIFY2(again.out.contains("up to date"), qPrintable(again.out));
    }

    void sameFileNameFromTwoSitesAtOnce() {
        const QString out = path("same-name-concurrent");
        QProcess a, b;
        a.start(ACCELCAL_CLI, {"calibrate", siteA_, "-o", out, "-q"});
        b.start(ACCELCAL_CLI, {"calibrate", siteB_, "-o", out, "-q"});
        QVERIFY(a.waitForFinished(120000) && b.waitForFinished(120000));
        QCOMPARE(a.exitCode(), 0);
        QCOMPARE(b.exitCode(), 0);
        checkOwnResults(out);
        QCOMPARE(dataLines(out + "/accelcal-summary.csv").size(), 2);  // the later rebuild saw both
        QVERIFY(partialsIn(out).isEmpty());
    }

    // A different recording copied over the input, keeping the old modification time
    // (cp -p): the old result must not be taken as this one's.
    void aReplacedRecordingIsNotUpToDate() {
        const QString site = path("replaced");
        QDir().mkpath(site);
        const QString input = site + "/P01.csv";
        QVERIFY(QFile::copy(siteA_, input));
        const QString out = path("replaced-out");
        QCOMPARE(cli({"calibrate", input, "-o", out, "-q"}).exitCode, 0);
        const QDateTime when = QFileInfo(input).lastModified();
        QVERIFY(QFile::remove(input));
        QVERIFY(QFile::copy(siteB_, input));
        setModified(input, when);
        const CliRun r = cli({"calibrate", input, "-o", out});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(!r.out.contains("up to date"), qPrintable(r.out));
        const auto fitted = offsets(readJson(outputOf(out, "P01.csv", ".calibration.json")));
        for (int a = 0; a < 3; ++a)
            QCOMPARE(fitted[a], offsetsB_[a]);
        // Same size and time, another last block: still not the same recording.
        {
            QFile f(input);
            QVERIFY(f.open(QIODevice::ReadWrite));
            QVERIFY(f.seek(f.size() - 40));
            QByteArray tail = f.read(40);
            std::reverse(tail.begin(), tail.end() - 1);  // the digits of the last lines, shuffled
            QVERIFY(f.seek(f.size() - 40));
            QCOMPARE(f.write(tail), qint64(40));
        }
        setModified(input, when);
        const CliRun shuffled = cli({"calibrate", input, "-o", out});
        QVERIFY2(!shuffled.out.contains("up to date"), qPrintable(shuffled.out + shuffled.err));
    }

    void noOutputIsWrittenOverAnInput() {
        const QByteArray before = sha256(siteA_);
        CliRun r = cli({"calibrate", siteA_, "-o", path("siteA"), "--summary", "P01.csv"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("would be written over the input"), qPrintable(r.err));
        r = cli({"calibrate", siteA_, "-o", path("siteA"), "--ggir-csv", "P01.csv"});
        QCOMPARE(r.exitCode, 2);
        QCOMPARE(sha256(siteA_), before);
        // An input named like the summary, in the output folder.
        const QString named = path("siteA/accelcal-summary.csv");
        QVERIFY(QFile::copy(siteA_, named));
        const QByteArray namedBefore = sha256(named);
        r = cli({"calibrate", named, "-o", path("siteA")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("the summary (--summary) would be written over the input"),
                 qPrintable(r.err));
        QCOMPARE(sha256(named), namedBefore);
        QVERIFY(QFile::remove(named));
        // The GGIR CSV a run applies is not the one it rebuilds.
        r = cli({"calibrate", siteA_, "-o", path("alone-A"), "--coefficients",
                 path("alone-A/accelcal-ggir-coefficients.csv")});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("coefficient file"), qPrintable(r.err));
        QVERIFY(filesIn(path("siteA"))
                    .filter("calibration.json")
                    .isEmpty());  // refused before anything ran
    }

    // A result a person reviewed (the study view's Save to study writes "review") is kept
    // by a re-run even with other options; --force redoes it and keeps the reviewed one
    // in the study's history, as does a changed recording.
    void aReviewedResultIsKeptByAReRun() {
        const QString out = path("reviewed");
        const QString recording = study_ + "/p1.csv";
        QCOMPARE(cli({"calibrate", recording, "-o", out, "-q", "--corrected"}).exitCode, 0);
        const QString result = outputOf(out, "p1.csv", ".calibration.json");
        const QString corrected = outputOf(out, "p1.csv", ".corrected.csv");
        QVERIFY(!corrected.isEmpty());
        nlohmann::ordered_json j = nlohmann::ordered_json::parse(readJson(result).dump());
        j["review"] = {{"reason", "kept by a person"}, {"at", "2026-12-22 10:00:00.000Z"}};
        { std::ofstream(result.toStdString()) << j.dump(2) << "\n"; }
        const QByteArray reviewed = sha256(result);
        // Saving the review moved the corrected file away (the study view does): a re-run
        // asking for it writes it with the reviewed result's coefficients.
        const QByteArray earlierCorrected = sha256(corrected);
        QVERIFY(QFile::remove(corrected));
        const CliRun rerun =
            cli({"calibrate", recording, "-o", out, "--threshold", "20", "--corrected"});
        QCOMPARE(rerun.exitCode, 0);
        QVERIFY2(rerun.out.contains("reviewed by a person, kept"), qPrintable(rerun.out));
        QCOMPARE(sha256(result), reviewed);
        QCOMPARE(sha256(corrected), earlierCorrected);  // the same coefficients, the same text
        QVERIFY(!QDir(out + "/.accelcal-history").exists());
        QCOMPARE(cli({"calibrate", recording, "-o", out, "-q", "--force", "--corrected"}).exitCode,
                 0);
        QVERIFY(!readJson(result).contains("review"));
        const QStringList kept = QDir(out + "/.accelcal-history").entryList(QDir::Files);
        QCOMPARE(kept.size(), 2);  // the reviewed result and the corrected file made with it
        QCOMPARE(sha256(out + "/.accelcal-history/" + kept.filter(".json").front()), reviewed);
    }

    // The GGIR CSV is every result in the folder: a subset run, a Ctrl-C or a SIGTERM in a
    // re-run leave every row there.
    void theGgirCsvKeepsEveryRow() {
        const QString out = path("rows");
        QCOMPARE(cli({"calibrate", study_, "-o", out, "-q"}).exitCode, 0);
        const QStringList all = dataLines(out + "/accelcal-ggir-coefficients.csv");
        QCOMPARE(all.size(), 3);
        QCOMPARE(cli({"calibrate", study_ + "/p2.csv", "-o", out, "-q", "--force"}).exitCode, 0);
        QCOMPARE(dataLines(out + "/accelcal-ggir-coefficients.csv"),
                 all);  // the same rows, in the same order
        // A re-run with a slow export, stopped while it writes.
        QVERIFY(QFile::copy(big_, study_ + "/p4.csv"));
        for (const int signal : {SIGINT, SIGTERM}) {
            QProcess p;
            QVERIFY2(startAndWaitForWriting(
                         p, {"calibrate", study_, "-o", out, "--force", "--corrected"}, out),
                     "the run never wrote");
            ::kill(static_cast<pid_t>(p.processId()), signal);
            QVERIFY(p.waitForFinished(60000));
            QCOMPARE(p.exitCode(), 130);
            QVERIFY(partialsIn(out).isEmpty());
            const QStringList rows = dataLines(out + "/accelcal-ggir-coefficients.csv");
            for (const QString& row : all)
                QVERIFY2(rows.contains(row), qPrintable(QString::number(signal) + ": " + row));
            const QString summary = QString::fromUtf8([&] {
                QFile f(out + "/accelcal-summary.csv");
                return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
            }());
            QVERIFY2(summary.contains(",cancelled,") || summary.contains("interrupted"),
                     qPrintable(summary));
        }
        QVERIFY(QFile::remove(study_ + "/p4.csv"));
    }

    // GGIR reads the CSV with fread and matches a row by its exact file name: a name with
    // a quote is written bare (fread keeps a quoted field's doubled quotes), a name GGIR
    // cuts ('meta_') gets no row and a warning, and --ggir-csv-accepted-only leaves the
    // refused files' identity rows out so that GGIR fits them itself.
    void ggirRowsAreOnesGgirMatches() {
        const QString in = path("ggir-names"), out = path("ggir-names-out");
        QDir().mkpath(in);
        for (const QString& name :
             {QString("meta_p.csv"), QString("q\"uote.csv"), QString("strict.csv")})
            QVERIFY(QFile::copy(study_ + "/p1.csv", in + "/" + name));
        CliRun r = cli({"calibrate", in + "/meta_p.csv", in + "/q\"uote.csv", "-o", out, "-q"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.err.contains("no row for meta_p.csv") && r.err.contains("meta_"),
                 qPrintable(r.err));
        r = cli(
            {"calibrate", in + "/strict.csv", "-o", out, "-q", "--accept-mg", "0.1"});  // refused
        QCOMPARE(r.exitCode, 0);
        QStringList rows = dataLines(out + "/accelcal-ggir-coefficients.csv");
        QCOMPARE(rows.size(), 2);
        QVERIFY2(rows[0].startsWith("q\"uote.csv,"),
                 qPrintable(rows[0]));  // bare, as fread reads it back
        QVERIFY2(rows[1].startsWith("\"strict.csv\",1,1,1,0,0,0,"),
                 qPrintable(rows[1]));  // identity
        r = cli({"summarize", out, "--ggir-csv-accepted-only"});
        QCOMPARE(r.exitCode, 0);
        rows = dataLines(out + "/accelcal-ggir-coefficients.csv");
        QCOMPARE(rows.size(), 1);
        QVERIFY(rows[0].startsWith("q\"uote.csv,"));
        QCOMPARE(cli({"calibrate", in + "/strict.csv", "-o", out, "-q", "--accept-mg", "0.1",
                      "--ggir-csv-accepted-only"})
                     .exitCode,
                 0);
        QCOMPARE(dataLines(out + "/accelcal-ggir-coefficients.csv"), rows);
        // biobank's files.csv: the accepted ones by path, whatever their names.
        const QStringList biobank = dataLines(out + "/accelcal-biobank-files.csv");
        QCOMPARE(biobank.size(), 2);
        QVERIFY2(biobank[0].startsWith(canonical(in + "/meta_p.csv") + ","),
                 qPrintable(biobank[0]));
    }

    // --coefficients DIR chooses by device serial; the rules around it are checked first.
    void coefficientsFromAFolderOfResults() {
        const QString out = path("by-serial");
        QCOMPARE(cli({"calibrate", study_ + "/p1.csv", "-o", out, "-q"}).exitCode, 0);
        CliRun r = cli({"calibrate", study_ + "/p2.csv", "-o", out, "--coefficients", out});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("is the --out folder"), qPrintable(r.err));
        r = cli({"calibrate", study_ + "/p2.csv", "-o", path("by-serial-2"), "--any-device"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("--any-device goes with --coefficients"), qPrintable(r.err));
        // A CSV does not say its device serial: nothing in the folder can be chosen for it.
        r = cli(
            {"calibrate", study_ + "/p2.csv", "-o", path("by-serial-2"), "--coefficients", out});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains("does not say its device serial"), qPrintable(r.err));
        // --still-points writes each recording's table; --pool fits another's with it.
        const QString tables = path("tables");
        QCOMPARE(
            cli({"calibrate", study_ + "/p1.csv", "-o", tables, "-q", "--still-points"}).exitCode,
            0);
        const QString table = outputOf(tables, "p1.csv", ".still-points.csv");
        QVERIFY(!table.isEmpty());
        QVERIFY(dataLines(table).size() > 100);
        r = cli({"calibrate", study_ + "/p2.csv", "-o", tables, "-q", "--pool", table});
        QCOMPARE(r.exitCode, 0);
        const auto pooled = readJson(outputOf(tables, "p2.csv", ".calibration.json"));
        QCOMPARE(pooled["options"]["pool"][0].get<std::string>(), table.toStdString());
        bool saysPooled = false;
        for (const auto& f : pooled["findings"])
            saysPooled = saysPooled || f["code"] == "pooled";
        QVERIFY(saysPooled);
        r = cli({"calibrate", study_ + "/p2.csv", "-o", tables, "--pool", table, "--coefficients",
                 table});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("exclude each other"), qPrintable(r.err));
        r = cli({"calibrate", study_ + "/p1.csv", "-o", tables, "--still-points", "--pool", table});
        QCOMPARE(r.exitCode, 2);  // its own table would be written over the one it pools
        QVERIFY2(r.err.contains("would be written over the still-point table"), qPrintable(r.err));
    }

    // One signal stops cleanly (130); a second one at once (128 + it), removing the
    // temporary files itself. Two different signals sent together both arrive (one of a
    // kind may merge with its twin, which then reads as one), so the pair proves the
    // at-once path: its exit code is never the clean stop's 130.
    void signalsLeaveNoPartialFile() {
        struct Case {
            const char* name;
            std::vector<int> sent;
            std::vector<int> exitCodes;
        };
        const Case cases[] = {
            {"SIGTERM", {SIGTERM}, {130}},
            {"SIGHUP", {SIGHUP}, {130}},
            {"SIGTERM and SIGHUP", {SIGTERM, SIGHUP}, {128 + SIGTERM, 128 + SIGHUP}},
            {"double SIGINT", {SIGINT, SIGINT}, {130}}};
        for (const Case& c : cases) {
            const QString out = path(QString("signal-%1").arg(c.name).replace(' ', '-'));
            QProcess p;
            QVERIFY2(startAndWaitForWriting(p, {"calibrate", big_, "-o", out, "--gzip"}, out),
                     c.name);
            for (const int s : c.sent)
                ::kill(static_cast<pid_t>(p.processId()), s);
            QVERIFY(p.waitForFinished(60000));
            QVERIFY2(p.exitStatus() == QProcess::NormalExit, c.name);
            QVERIFY2(std::find(c.exitCodes.begin(), c.exitCodes.end(), p.exitCode()) !=
                         c.exitCodes.end(),
                     qPrintable(QString("%1: exit %2").arg(c.name).arg(p.exitCode())));
            QVERIFY2(partialsIn(out).isEmpty(),
                     qPrintable(QString(c.name) + ": " + partialsIn(out).join(", ")));
            QVERIFY(filesIn(out).filter(".corrected.csv").isEmpty());
        }
    }

    void aKilledRunsPartialFileIsRemovedByTheNext() {
        const QString out = path("killed");
        QProcess p;
        QVERIFY(startAndWaitForWriting(p, {"calibrate", big_, "-o", out, "--gzip"}, out));
        p.kill();  // SIGKILL: nothing can clean up
        QVERIFY(p.waitForFinished(10000));
        QCOMPARE(partialsIn(out).size(), 1);
        // Not of our pattern: kept.
        accelcal::test::writeText((out + "/notes.partial-1").toStdString(), "mine\n");
        QTest::qWait(20);  // the partial is older than the next run's lock
        const CliRun r = cli({"calibrate", siteA_, "-o", out});
        QCOMPARE(r.exitCode, 0);
        QVERIFY2(r.err.contains("removed 1 unfinished file"), qPrintable(r.err));
        QVERIFY(partialsIn(out) == QStringList{"notes.partial-1"});
    }

    void filesFollowTheUmask() {
        const QString out = path("private");
        const CliRun r =
            cli({"calibrate", siteA_, "-o", out, "-q", "--corrected"}, {}, [] { ::umask(077); });
        QCOMPARE(r.exitCode, 0);
        const QStringList files = filesIn(out);
        QVERIFY(files.size() >= 4);  // result, corrected, summary, GGIR CSV (and the locks)
        for (const QString& name : files) {
            struct stat st {};
            QVERIFY(::stat(QDir(out).filePath(name).toLocal8Bit().constData(), &st) == 0);
            QVERIFY2((st.st_mode & 0777) == 0600,
                     qPrintable(name + QString(" %1").arg(st.st_mode & 0777, 0, 8)));
        }
        const mode_t mask = ::umask(022);
        ::umask(mask);
        const QString open = path("shared");
        QCOMPARE(cli({"calibrate", siteA_, "-o", open, "-q"}).exitCode, 0);
        struct stat st {};
        QVERIFY(::stat(outputOf(open, "P01.csv", ".calibration.json").toLocal8Bit().constData(),
                       &st) == 0);
        QCOMPARE(st.st_mode & 0777, 0666 & ~mask);
    }

    void noParticipantDataUnlessAsked() {
        accelcal::SimulationOptions o;
        o.days = 1;
        o.rateHz = 30;
        const QString input = path("subject/P07.gt3x");
        QDir().mkpath(path("subject"));
        {
            accelcal::SimulatedRecording source(o);
            accelcal::test::writeGt3x(
                source, input.toStdString(),
                {.headerText = "Jane Doe\r\nSex: Female\r\nHeight: 171\r\nMass: 64\r\nAge: 37"});
        }
        const QString out = path("subject-out");
        QCOMPARE(cli({"calibrate", input, "-o", out, "-q", "--corrected", "--report"}).exitCode, 0);
        for (const QString& name : filesIn(out)) {
            QFile f(QDir(out).filePath(name));
            QVERIFY(f.open(QIODevice::ReadOnly));
            QVERIFY2(!f.readAll().contains("Jane Doe"), qPrintable(name));
        }
        const auto j = readJson(outputOf(out, "P07.gt3x", ".calibration.json"));
        for (const char* key : {"Subject Name", "Sex", "Height", "Mass", "Age"})
            QVERIFY2(!j["metadata"].contains(key), key);
        QVERIFY(j["metadata"].contains("Device Type"));  // the rest of the header stays
        QCOMPARE(j["personal_metadata"].get<std::string>(), std::string("left out"));
        // Up to date in every other way: asking for the personal fields redoes it.
        QCOMPARE(cli({"calibrate", input, "-o", out, "-q", "--keep-personal-metadata"}).exitCode,
                 0);
        QCOMPARE(
            readJson(outputOf(out, "P07.gt3x", ".calibration.json"))["metadata"]["Subject Name"]
                .get<std::string>(),
            std::string("Jane Doe"));
    }

    void optionRules() {
        const QString out = path("options");
        // Repeated --list accumulate.
        accelcal::test::writeText(path("a.txt").toStdString(),
                                  (study_ + "/p1.csv\n").toStdString());
        accelcal::test::writeText(path("b.txt").toStdString(),
                                  (study_ + "/p2.csv\n").toStdString());
        CliRun r =
            cli({"calibrate", "--list", path("a.txt"), "--list", path("b.txt"), "-o", out, "-q"});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(dataLines(out + "/accelcal-summary.csv").size(), 2);
        // Other options given twice are refused, not "the last wins".
        for (const QStringList& twice : {QStringList{"--out", "x", "--out", "y"},
                                         QStringList{"--method", "robust", "--method", "ggir"}}) {
            r = cli(QStringList{"calibrate", siteA_} + twice);
            QCOMPARE(r.exitCode, 2);
            QVERIFY2(r.err.contains("given twice"), qPrintable(r.err));
        }
        // Out of range: exit 2, naming the range.
        const std::pair<QStringList, const char*> ranges[] = {
            {{"--sphere", "-1"}, "from 0.05 to 1 g"},
            {{"--guard", "1e9"}, "from 0.5 to 16 g"},
            {{"--min-sd", "-5"}, "from 0 to 100 mg"},
            {{"--threshold", "0"}, "from 0.5 to 200 mg"},
            {{"--min-still", "2.5"}, "whole number"}};
        for (const auto& [args, says] : ranges) {
            r = cli(QStringList{"calibrate", siteA_, "-o", out} + args);
            QCOMPARE(r.exitCode, 2);
            QVERIFY2(r.err.contains(says), qPrintable(r.err));
        }
        r = cli({"calibrate", siteA_, "-o", out, "--min-sd", "20"});  // above the 13 mg threshold
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("below the threshold"), qPrintable(r.err));
        // "--" ends the options: a file named like one.
        const QString dashed = path("dash/-x.csv");
        QDir().mkpath(path("dash"));
        QVERIFY(QFile::copy(siteA_, dashed));
        QDir::setCurrent(path("dash"));
        r = cli({"calibrate", "-o", out, "-q", "--", "-x.csv"});
        QCOMPARE(r.exitCode, 0);
        QVERIFY(!outputOf(out, "-x.csv", ".calibration.json").isEmpty());
        r = cli({"calibrate", "-o", out, "-q", "-x.csv"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("unknown option -x"), qPrintable(r.err));
        QDir::setCurrent(dir_.path());
    }

    // A participant sheet beside the recordings is listed as skipped, not failed.
    void aFolderTakesOnlyRecordings() {
        const QString folder = path("with-sheet");
        QDir().mkpath(folder);
        QVERIFY(QFile::copy(siteA_, folder + "/P01.csv"));
        accelcal::test::writeText((folder + "/participants.csv").toStdString(),
                                  "id,sex,age\nP01,F,37\nP02,M,41\n");
        accelcal::test::writeText((folder + "/broken.csv").toStdString(), "time,x,y,z\n1,2\n");
        const QString out = path("with-sheet-out");
        CliRun r = cli({"calibrate", folder, "-o", out});
        QCOMPARE(r.exitCode, 1);  // broken.csv is a recording that fails
        QVERIFY2(r.out.contains("participants.csv: skipped"), qPrintable(r.out));
        QVERIFY2(!r.err.contains("participants.csv"), qPrintable(r.err));
        QVERIFY2(r.err.contains("broken.csv"), qPrintable(r.err));
        const QString summary = dataLines(out + "/accelcal-summary.csv").join('\n');
        QVERIFY2(summary.contains("participants.csv,skipped"), qPrintable(summary));
        // --extensions: only these from the folder.
        r = cli({"calibrate", folder, "-o", path("with-sheet-cwa"), "--extensions", "cwa,gt3x"});
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(r.err.contains("no recordings found"), qPrintable(r.err));
    }

    // The result cannot be written (a folder stands at its name): the corrected file
    // written before it is removed too, and the message says so.
    void noOutputStandsWithoutItsResult() {
        const QString out = path("no-result");
        QCOMPARE(cli({"calibrate", siteA_, "-o", out, "-q", "--corrected"}).exitCode, 0);
        const QString result = outputOf(out, "P01.csv", ".calibration.json");
        const QString corrected = outputOf(out, "P01.csv", ".corrected.csv");
        QVERIFY(QFile::remove(result) && QFile::remove(corrected));
        QVERIFY(QDir().mkpath(result));
        const CliRun r = cli({"calibrate", siteA_, "-o", out, "-q", "--corrected"});
        QCOMPARE(r.exitCode, 1);
        QVERIFY2(r.err.contains(result) && r.err.contains("was removed with it"),
                 qPrintable(r.err));
        QVERIFY(!QFileInfo::exists(corrected));
        QVERIFY(partialsIn(out).isEmpty());
    }
};

QTEST_GUILESS_MAIN(StudyFolderTest)
#include "test_study_folder.moc"
