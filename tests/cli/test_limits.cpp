// SPDX-License-Identifier: GPL-3.0-or-later
// Limits: a month at 100 Hz (259 million samples per axis, 3.1 GB as float32 values,
// a 1.1 GB .cwa) calibrates from the command line inside a 1 GB address-space limit,
// far less than the recording takes in memory: the command line streams. The figures
// (time, peak memory) are printed, not asserted.
#include <QtTest>

#include <sys/resource.h>
#include <sys/wait.h>

#include "accelcal/loaded_recording.h"
#include "accelcal/simulate.h"
#include "cli_runner.h"
#include "device_writers.h"

using namespace accelcal;

#if defined(__SANITIZE_ADDRESS__)
#define ACCELCAL_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define ACCELCAL_ASAN 1
#endif
#endif

class LimitsTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

private slots:
    void aMonthAt100HzCalibratesInFlatMemory() {
#ifdef ACCELCAL_ASAN
        QSKIP(
            "AddressSanitizer reserves terabytes of address space: no address-space limit can be "
            "set");
#endif
        SimulationOptions o;
        o.days = 30;
        o.rateHz = 100;
        o.seed = 30;
        SimulatedRecording month(o);
        const QString path = dir_.filePath("month.cwa");
        QElapsedTimer t;
        t.start();
        test::writeCwa(month, path.toStdString());
        const double writtenS = t.elapsed() / 1000.0;
        const std::uint64_t samples = 30ull * 86400 * 100;
        qInfo("wrote %s (%.2f GB, %llu samples per axis) in %.1f s", qPrintable(path),
              QFileInfo(path).size() / 1e9, static_cast<unsigned long long>(samples), writtenS);

        constexpr rlim_t kAddressSpace = 1ull << 30;
        QVERIFY2(bytesToHold(samples, true) > 3 * kAddressSpace,
                 "the recording is larger than the memory allowed");
        t.restart();
        const auto run =
            test::cli({"calibrate", path, "--out", dir_.filePath("out"), "--quiet"}, {}, [] {
                const rlimit limit{kAddressSpace, kAddressSpace};
                setrlimit(RLIMIT_AS, &limit);
            });
        const double calibratedS = t.elapsed() / 1000.0;
        QVERIFY2(run.exitCode == 0, qPrintable(run.err));
        rusage usage{};
        getrusage(RUSAGE_CHILDREN, &usage);  // the largest child's peak: accelcal-cli's
        qInfo(
            "calibrated in %.1f s (%.0f M samples/s) within a 1 GB address-space limit; peak "
            "resident %.0f MB",
            calibratedS, samples / calibratedS / 1e6, usage.ru_maxrss / 1024.0);
        const auto result =
            test::readJson(test::outputOf(dir_.filePath("out"), "month.cwa", ".calibration.json"));
        QVERIFY2(result["accepted"].get<bool>(), qPrintable(QString::fromStdString(result.dump())));
        QFile::remove(path);
    }
};

QTEST_GUILESS_MAIN(LimitsTest)
#include "test_limits.moc"
