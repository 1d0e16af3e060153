// SPDX-License-Identifier: GPL-3.0-or-later
// A simulated recording with a known truth, written in each device format, read back
// by accelcal's readers and calibrated: the samples survive to the format's resolution
// and every format recovers the truth. (The readers are checked against real files in
// test_device_readers; this shows the whole path with a truth to compare with.)
#include <QtTest>

#include <algorithm>
#include <cmath>

#include "accelcal/formats.h"
#include "accelcal/pipeline.h"
#include "accelcal/simulate.h"
#include "device_writers.h"
#include "test_support.h"

using namespace accelcal;

class DeviceRoundTripTest : public QObject {
    Q_OBJECT
    QTemporaryDir dir_;

    static SimulationOptions day(double rateHz, bool temperatureDrift) {
        SimulationOptions o;
        o.days = 2;
        o.rateHz = rateHz;
        o.seed = 21;
        if (!temperatureDrift) o.truth.temperatureCoefficientGPerC = {0, 0, 0};
        return o;
    }

    void roundTrip(const char* format, const SimulationOptions& o, double valueTolerance,
                   double timeTolerance, double truthMg, bool packed = true) {
        const std::string path = dir_.filePath(QString("sim.") + format).toStdString();
        {
            SimulatedRecording source(o);
            if (std::string(format) == "cwa")
                test::writeCwa(source, path, packed);
            else if (std::string(format) == "bin")
                test::writeGeneactivBin(source, path);
            else
                test::writeGt3x(source, path);
        }
        QCOMPARE(detectFormat(path).name, std::string(format));
        const test::Recording back = test::readAllSamples(path);
        SimulatedRecording again(o);
        SampleChunk c;
        std::size_t i = 0;
        double worstValue = 0, worstTime = 0;
        while (again.read(c)) {
            for (std::size_t k = 0; k < c.size(); ++k, ++i) {
                QVERIFY(i < back.samples.size());
                worstTime = std::max(worstTime, std::fabs(back.samples.timeS[i] - c.timeS[k]));
                worstValue = std::max({worstValue, double(std::fabs(back.samples.x[i] - c.x[k])),
                                       double(std::fabs(back.samples.y[i] - c.y[k])),
                                       double(std::fabs(back.samples.z[i] - c.z[k]))});
            }
        }
        QCOMPARE(back.samples.size(), i);
        qInfo("%s: %zu samples, values within %.2g g, times within %.2g s", format, i, worstValue,
              worstTime);
        QVERIFY(worstValue <= valueTolerance);
        QVERIFY(worstTime <= timeTolerance);

        const FileCalibration f = calibrateFile(path, PipelineOptions{});
        QVERIFY2(f.result.accepted, f.result.briefReport().c_str());
        const double distanceMg =
            test::calibrationFunctionDistanceG(f.result.coefficients, o.truth) * 1000;
        qInfo("%s: error %.2f -> %.2f mg; calibration function within %.3f mg of the truth", format,
              f.result.errorBeforeMg, f.result.errorAfterMg, distanceMg);
        QVERIFY2(distanceMg < truthMg, qPrintable(QString::number(distanceMg)));
    }

private slots:
    // 1/256 g with a shared exponent; block times to 1/32768 s; temperature to 0.29 °C.
    void cwa() { roundTrip("cwa", day(25, true), 0.5 / 256 + 1e-6, 4e-5, 0.5); }
    void cwaUnpacked() { roundTrip("cwa", day(50, true), 0.5 / 256 + 1e-6, 4e-5, 0.5, false); }
    // 12 bits at 1/256 g; page times to the millisecond; temperature to 0.1 °C a page.
    void geneactiv() { roundTrip("bin", day(20, true), 0.5 / 256 + 1e-6, 1e-6, 0.5); }
    // int16 at 1/256 g, then ActiLife's 3 decimals; no temperature on ActiGraph devices.
    void gt3x() { roundTrip("gt3x", day(30, false), 0.5 / 256 + 0.0005 + 1e-6, 1e-6, 0.5); }

private:
    // A short .gt3x (0.01 day at 30 Hz) with these faults, read back without filling idle
    // sleep; o is what it simulated.
    test::Recording shortGt3x(const char* name, const test::DeviceFileFaults& faults,
                              SimulationOptions& o) {
        o = day(30, false);
        o.days = 0.01;
        const std::string path = dir_.filePath(name).toStdString();
        {
            SimulatedRecording source(o);
            test::writeGt3x(source, path, faults);
        }
        ReadOptions noFill;
        noFill.fillIdleSleep = false;
        return test::readAllSamples(path, noFill);
    }

    static bool noted(const test::Recording& r, const std::string& part) {
        for (const std::string& n : r.info.notes)
            if (n.find(part) != std::string::npos) return true;
        return false;
    }

private slots:
    // A log.bin record with a bad checksum is skipped and reported, never decoded.
    void gt3xRecordChecksum() {
        SimulationOptions o;
        const test::Recording r = shortGt3x("bad.gt3x", {.badChecksumRecord = 100}, o);
        QCOMPARE(r.samples.size(), std::size_t(o.days * 86400 * 30 - 30));
        QVERIFY(noted(r, "1 log.bin records failed their checksum"));
    }

    // A PARAMETERS record changing the scale after samples (256 to 341 LSB/g, a NEO's):
    // the samples after it read at the new scale, and the change is noted.
    void gt3xScaleChangedLate() {
        SimulationOptions o;
        const long firstRescaled = 400;  // record, of one second each
        const test::Recording back =
            shortGt3x("rescaled.gt3x", {.scaleChangeRecord = firstRescaled}, o);
        SimulatedRecording again(o);
        SampleChunk c;
        std::size_t i = 0;
        double worstBeforeG = 0, worstAfterG = 0;
        while (again.read(c))
            for (std::size_t k = 0; k < c.size() && i < back.samples.size(); ++k, ++i) {
                double& worst = i < std::size_t(firstRescaled) * 30 ? worstBeforeG : worstAfterG;
                worst = std::max({worst, double(std::fabs(back.samples.x[i] - c.x[k])),
                                  double(std::fabs(back.samples.y[i] - c.y[k])),
                                  double(std::fabs(back.samples.z[i] - c.z[k]))});
            }
        QCOMPARE(back.samples.size(), std::size_t(o.days * 86400 * 30));
        QVERIFY2(worstBeforeG <= 0.5 / 256 + 0.0005 + 1e-6,
                 qPrintable(QString::number(worstBeforeG)));
        QVERIFY2(worstAfterG <= 0.5 / 341 + 0.0005 + 1e-6,
                 qPrintable(QString::number(worstAfterG)));
        QVERIFY(noted(back, "The acceleration scale changed after the first samples."));
    }
};

QTEST_APPLESS_MAIN(DeviceRoundTripTest)
#include "test_device_roundtrip.moc"
