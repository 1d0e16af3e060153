// SPDX-License-Identifier: GPL-3.0-or-later
// Helpers shared by the tests: where ../shared is, scratch folders, the GGIR golden
// still-window tables, and the calibration function's distance from a truth.
#pragma once

#include <QByteArray>
#include <QString>
#include <QTemporaryDir>

#include <string>

#include "accelcal/coefficients.h"
#include "accelcal/readers.h"
#include "accelcal/stillness.h"

namespace accelcal::test {

/// The shared folder (real recordings, GGIR golden cases); "" when absent.
std::string sharedDir();
/// sharedDir() + "/" + relative, or QSKIP with a clear message when it is missing.
#define ACCELCAL_SHARED_FILE(var, relative)                                      \
    const std::string var = accelcal::test::sharedPath(relative);                \
    if (var.empty())                                                             \
        QSKIP(qPrintable(QString("needs ../shared/%1 (set ACCELCAL_SHARED_DIR)") \
                             .arg(QString::fromStdString(std::string(relative)))));
std::string sharedPath(const std::string& relative);

/// Reads a GGIR spheredata table (Euclidean Norm, meanx..z, sdx..z[, temperature]).
StillPoints readGgirStillWindows(const std::string& path);

/// Every sample of a recording (its clock runs merged across chunks), and its
/// description after reading.
struct Recording {
    RecordingInfo info;
    SampleChunk samples;
};
Recording readAllSamples(const std::string& path, const ReadOptions& options = {});

/// The Error message reading path gives, or "(no error)".
std::string readError(const std::string& path, const ReadOptions& options = {});

/// The SHA-256 of a file's bytes, in hex ("" when it cannot be read): inputs are
/// checked byte for byte before and after.
QByteArray sha256(const QString& path);

/// Writes text to path (for test inputs).
void writeText(const std::string& path, const std::string& text);

/// The largest |cal_a(raw, T) - truth_a(raw, T)| over raw in [-1, 1] g on every axis and
/// T in [t0, t1] °C, in g. Both models are linear in raw and T, so the corners decide.
double calibrationFunctionDistanceG(const Coefficients& fitted, const Coefficients& truth,
                                    double t0 = 20, double t1 = 30);

}  // namespace accelcal::test
