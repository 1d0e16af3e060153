// SPDX-License-Identifier: GPL-3.0-or-later
// Faults while writing: the disk fills (a small tmpfs, when the test may mount one) or
// the system refuses a write (a file-size limit, set on accelcal-cli alone) in the
// middle of the corrected export and of the report. Each run must say which file could
// not be written and why, leave no partial file behind, and leave its input byte for
// byte as it was.
#include <QtTest>

#include <sys/mount.h>
#include <sys/resource.h>

#include <csignal>

#include "cli_runner.h"
#include "test_support.h"

using accelcal::test::cli;
using accelcal::test::outputOf;
using accelcal::test::sha256;

namespace {

/// In the child: writes past bytes fail with EFBIG instead of killing it (SIGXFSZ).
std::function<void()> fileSizeLimit(rlim_t bytes) {
    return [bytes] {
        std::signal(SIGXFSZ, SIG_IGN);
        const rlimit limit{bytes, bytes};
        setrlimit(RLIMIT_FSIZE, &limit);
    };
}

/// The files in dir; a partial file shows as *.partial-*.
QStringList filesIn(const QString& dir) {
    return QDir(dir).entryList(QDir::Files | QDir::Hidden);
}

}  // namespace

class OutputFaultsTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;
    QString input_, inputSum_;

    QString out(const QString& name) { return dir_.filePath(name); }

    // A run that fails while writing the input's output with this suffix: its error names
    // the file and the reason; nothing half-written, and no output without its result, is
    // left in the folder; the input is unchanged.
    void expectCleanFailure(const accelcal::test::CliRun& run, const QString& folder,
                            const QString& suffix, const QString& reason) {
        QCOMPARE(run.exitCode, 1);
        QVERIFY2(run.err.contains(folder + "/input.csv.") && run.err.contains(suffix + ":") &&
                     run.err.contains(reason),
                 qPrintable(run.err));
        for (const QString& name : filesIn(folder)) {
            QVERIFY2(!name.contains(".partial-"), qPrintable(name));
            QVERIFY2(!name.endsWith(suffix), qPrintable("the file that failed exists: " + name));
            QVERIFY2(!name.endsWith(".calibration.json"),
                     qPrintable("a result of a failed run: " + name));
        }
        QCOMPARE(sha256(input_), inputSum_);
    }

private slots:
    void initTestCase() {
        QVERIFY(dir_.isValid());
        // Two days at 30 Hz: a 5 MB CSV whose corrected copy is as large.
        input_ = out("input.csv");
        const auto made = cli({"simulate", "--days", "2", "--rate", "30", "--quiet", input_});
        QVERIFY2(made.exitCode == 0, qPrintable(made.err));
        inputSum_ = sha256(input_);
        QVERIFY(!inputSum_.isEmpty());
    }

    void correctedExportHitsAFileSizeLimit() {
        const QString folder = out("limit-corrected");
        // 1 MB: the JSON result fits, the corrected recording does not.
        const auto run = cli({"calibrate", input_, "--out", folder, "--corrected", "--quiet"}, {},
                             fileSizeLimit(1 << 20));
        expectCleanFailure(run, folder, ".corrected.csv", "File too large");
        // The same run with room to write succeeds: the limit was the only problem.
        const auto again =
            cli({"calibrate", input_, "--out", folder, "--corrected", "--quiet", "--force"});
        QVERIFY2(again.exitCode == 0, qPrintable(again.err));
        QVERIFY(QFileInfo(outputOf(folder, "input.csv", ".corrected.csv")).size() > (1 << 20));
    }

    void gzipExportHitsAFileSizeLimit() {
        const QString folder = out("limit-gzip");
        const auto run =
            cli({"calibrate", input_, "--out", folder, "--corrected", "--gzip", "--quiet"}, {},
                fileSizeLimit(256 << 10));
        expectCleanFailure(run, folder, ".corrected.csv.gz", "File too large");
    }

    void reportHitsAFileSizeLimit() {
        const QString folder = out("limit-report");
        // In the sanitizer build, LeakSanitizer's own tracer thread crashes (SIGSEGV,
        // "Tracer caught signal 11") at the exit of this run, depending on the size of the
        // environment (HOME=/root or /abcd: it crashes; /tmp/h3, the same files: it does
        // not): not a leak, and not in accelcal. Leaks on the report's failure path are
        // looked for on a full disk instead (correctedExportAndReportFillTheDisk).
        const QByteArray asanOptions = qgetenv("ASAN_OPTIONS");
        if (!asanOptions.isEmpty()) qputenv("ASAN_OPTIONS", asanOptions + ":detect_leaks=0");
        // 64 KB: the JSON result and the summaries fit, the PNG report (~250 KB) does not.
        const auto run = cli({"calibrate", input_, "--out", folder, "--report", "--quiet"}, {},
                             fileSizeLimit(64 << 10));
        if (!asanOptions.isEmpty()) qputenv("ASAN_OPTIONS", asanOptions);
        expectCleanFailure(run, folder, ".report.png", "File too large");
    }

    // A real full disk: a 2 MB tmpfs (needs the right to mount, as root in CI has).
    void correctedExportAndReportFillTheDisk() {
        const QString folder = out("full-disk");
        QVERIFY(QDir().mkpath(folder));
        if (::mount("tmpfs", folder.toLocal8Bit().constData(), "tmpfs", 0, "size=2m") != 0)
            QSKIP(
                "cannot mount a tmpfs here (needs root); the file-size limit tests cover the same "
                "paths");
        const auto run = cli({"calibrate", input_, "--out", folder, "--corrected", "--quiet"});
        expectCleanFailure(run, folder, ".corrected.csv", "No space left on device");
        // Fill what is left, then the report cannot be written either.
        {
            QFile filler(folder + "/filler");
            QVERIFY(filler.open(QIODevice::WriteOnly));
            const QByteArray block(64 << 10, 'x');
            while (filler.write(block) == block.size()) {
            }
        }
        const auto report =
            cli({"calibrate", input_, "--out", folder, "--report", "--quiet", "--force"});
        QCOMPARE(report.exitCode, 1);
        QVERIFY2(report.err.contains("No space left on device"), qPrintable(report.err));
        for (const QString& name : filesIn(folder))
            QVERIFY2(!name.contains(".partial-"), qPrintable(name));
        QVERIFY(!QFileInfo::exists(outputOf(folder, "input.csv", ".report.png")));
        QCOMPARE(sha256(input_), inputSum_);
        QVERIFY(::umount(folder.toLocal8Bit().constData()) == 0);
    }
};

QTEST_GUILESS_MAIN(OutputFaultsTest)
#include "test_output_faults.moc"
