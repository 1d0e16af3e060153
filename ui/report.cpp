// SPDX-License-Identifier: GPL-3.0-or-later
#include "report.h"

#include <QFileInfo>
#include <QPainter>
#include <QPainterPath>

#include <algorithm>
#include <cmath>
#include <limits>
#include <mutex>

#include "accelcal/datetime.h"
#include "accelcal/error.h"
#include "accelcal/output_file.h"
#include "accelcal/version.h"
#include "axis_colours.h"
#include "coefficient_text.h"
#include "offscreen_vtk.h"
#include "page_style.h"

#include <vtkCamera.h>
#include <vtkGenericOpenGLRenderWindow.h>
#include <vtkRenderer.h>
#include "sphere_scene.h"
#include "window_sd.h"

namespace accelcal::ui {

namespace {

using page::font;
using page::kGrid;
using page::kHeight;
using page::kInk;
using page::kMargin;
using page::kMuted;
using page::kWidth;
using page::title;
const QColor kStillBand(216, 238, 222);
const QColor kThreshold(220, 60, 20);
const char* const kAxes[3] = {"x", "y", "z"};
const char* const kMonths[12] = {"Jan", "Feb", "Mar", "Apr", "May", "Jun",
                                 "Jul", "Aug", "Sep", "Oct", "Nov", "Dec"};

// "5 Jan" or "5 Jan 06:00" on the file's clock; "12 h" for elapsed times.
QString tickLabel(double s, bool calendar, bool withTime) {
    if (!calendar) return QString("%1 h").arg(s / 3600, 0, 'g', 4);
    const std::string iso = formatIsoDateTime(s, 0);  // YYYY-MM-DD hh:mm:ss
    const int month = std::stoi(iso.substr(5, 2)), day = std::stoi(iso.substr(8, 2));
    QString label = QString("%1 %2").arg(day).arg(kMonths[std::clamp(month, 1, 12) - 1]);
    if (withTime) label += " " + QString::fromStdString(iso.substr(11, 5));
    return label;
}

QString clockText(const RecordingInfo& info, double s) {
    if (!std::isfinite(s)) return "–";
    if (info.timeFormat == TimeFormat::ElapsedSeconds) return QString("%1 s").arg(s, 0, 'f', 1);
    return QString::fromStdString(formatIsoDateTime(s, 0));
}

void drawTimePlot(QPainter& p, const QRect& area, const FileCalibration& c) {
    title(p, area,
          "Acceleration against time (g): extremes of x, y, z per column; still windows shaded");
    const QRect plot = area.adjusted(58, 30, -10, -30);
    p.setPen(QPen(kGrid, 1));
    p.drawRect(plot);
    const auto& windows = c.features.windows;
    if (windows.empty()) return;
    const double t0 = c.features.timeline.firstS;
    const double span = std::max(c.features.timeline.lastS - t0, c.features.windowS);
    const int columns = plot.width();
    auto columnOf = [&](double t) {
        return std::clamp(static_cast<int>((t - t0) / span * columns), 0, columns - 1);
    };
    // Columns holding still windows, shaded first.
    std::vector<char> still(static_cast<std::size_t>(columns), 0);
    for (std::size_t i : c.still.windows) {
        const Window& w = windows[i];
        for (int col = columnOf(w.startS); col <= columnOf(w.startS + c.features.windowS - 1e-6);
             ++col)
            still[col] = 1;
    }
    for (int col = 0; col < columns;) {
        if (!still[col]) {
            ++col;
            continue;
        }
        int end = col;
        while (end < columns && still[end])
            ++end;
        p.fillRect(plot.left() + col, plot.top() + 1, end - col, plot.height() - 1, kStillBand);
        col = end;
    }
    // The range: every extreme, rounded out to half a g, at least ±1.5 g, at most ±16 g.
    double extreme = 1.5;
    for (const Window& w : windows)
        for (int a = 0; a < 3; ++a)
            extreme =
                std::max({extreme, std::fabs(double(w.minG[a])), std::fabs(double(w.maxG[a]))});
    extreme = std::min(16.0, std::ceil(extreme * 2) / 2);
    auto yOf = [&](double g) {
        return plot.bottom() - (g + extreme) / (2 * extreme) * plot.height();
    };
    const double step = extreme > 4 ? 2 : extreme > 2 ? 1 : 0.5;
    p.setFont(font(12));
    for (double g = -std::floor(extreme / step) * step; g <= extreme + 1e-9; g += step) {
        const double y = yOf(g);
        p.setPen(QPen(std::fabs(g) < 1e-9 ? QColor(190, 190, 190) : kGrid, 1));
        p.drawLine(QPointF(plot.left(), y), QPointF(plot.right(), y));
        p.setPen(kMuted);
        p.drawText(QRectF(area.left(), y - 8, 52, 16), Qt::AlignRight | Qt::AlignVCenter,
                   QString::number(g, 'f', 1));
    }
    // Per column and axis, the extremes of the windows it holds.
    constexpr float kNone = std::numeric_limits<float>::infinity();
    std::array<std::vector<float>, 3> lo, hi;
    for (int a = 0; a < 3; ++a) {
        lo[a].assign(static_cast<std::size_t>(columns), kNone);
        hi[a].assign(static_cast<std::size_t>(columns), -kNone);
    }
    for (const Window& w : windows) {
        const int col = columnOf(w.startS);
        for (int a = 0; a < 3; ++a) {
            lo[a][col] = std::min(lo[a][col], w.minG[a]);
            hi[a][col] = std::max(hi[a][col], w.maxG[a]);
        }
    }
    for (int a = 0; a < 3; ++a) {
        QColor colour = axisColour(a);
        colour.setAlpha(200);
        p.setPen(QPen(colour, 1));
        for (int col = 0; col < columns; ++col) {
            if (lo[a][col] > hi[a][col]) continue;
            const double x = plot.left() + col + 0.5;
            const double yLo = yOf(std::clamp(double(lo[a][col]), -extreme, extreme));
            const double yHi = yOf(std::clamp(double(hi[a][col]), -extreme, extreme));
            p.drawLine(QPointF(x, yLo), QPointF(x, std::min(yHi, yLo - 1)));
        }
    }
    // Time ticks: the smallest step that gives at most nine.
    const bool calendar = c.info.timeFormat != TimeFormat::ElapsedSeconds;
    double tickS = 3600;
    for (double s : {3600.0, 3 * 3600.0, 6 * 3600.0, 12 * 3600.0, 86400.0, 2 * 86400.0, 7 * 86400.0,
                     28 * 86400.0}) {
        tickS = s;
        if (span / s <= 9) break;
    }
    p.setFont(font(12));
    for (double t = std::ceil(t0 / tickS) * tickS; t <= t0 + span; t += tickS) {
        const double x = plot.left() + (t - t0) / span * columns;
        p.setPen(QPen(kGrid, 1));
        p.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
        p.setPen(kMuted);
        p.drawText(QRectF(x - 70, plot.bottom() + 4, 140, 18), Qt::AlignHCenter | Qt::AlignTop,
                   tickLabel(t, calendar, tickS < 86400));
    }
    // Legend.
    p.setFont(font(13));
    int x = plot.right() - 150;
    for (int a = 0; a < 3; ++a, x += 48) {
        p.fillRect(x, area.top() + 6, 12, 12, axisColour(a));
        p.setPen(kInk);
        p.drawText(x + 16, area.top() + 17, kAxes[a]);
    }
    p.fillRect(x, area.top() + 6, 12, 12, kStillBand);
    p.drawText(x + 16, area.top() + 17, "still");
}

void drawHistogram(QPainter& p, const QRect& area, const FileCalibration& c) {
    const double thresholdMg = c.options.stillness.sdThresholdG * 1000;
    title(p, area,
          QString("Window SDs (largest of x, y, z) and the threshold, %1 mg")
              .arg(thresholdMg, 0, 'g', 4));
    const QRect plot = area.adjusted(58, 30, -10, -36);
    p.setPen(QPen(kGrid, 1));
    p.drawRect(plot);
    const std::vector<int> counts = sdHistogram(c.features);
    const int top = std::max(1, *std::max_element(counts.begin(), counts.end()));
    const double logMin = std::log10(kSdAxisMinMg), logSpan = std::log10(kSdAxisMaxMg) - logMin;
    auto xOf = [&](double mg) {
        return plot.left() + (std::log10(mg) - logMin) / logSpan * plot.width();
    };
    p.setFont(font(12));
    for (double mg : {1.0, 10.0, 100.0, 1000.0}) {
        const double x = xOf(mg);
        p.setPen(QPen(kGrid, 1));
        p.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
        p.setPen(kMuted);
        p.drawText(QRectF(x - 40, plot.bottom() + 4, 80, 16), Qt::AlignHCenter | Qt::AlignTop,
                   QString::number(mg));
    }
    p.drawText(QRectF(plot.left(), plot.bottom() + 18, plot.width(), 16),
               Qt::AlignHCenter | Qt::AlignTop, "window SD (mg)");
    for (int v : {0, top / 2, top}) {
        const double y = plot.bottom() - double(v) / top * plot.height();
        p.drawText(QRectF(area.left(), y - 8, 52, 16), Qt::AlignRight | Qt::AlignVCenter,
                   QString::number(v));
    }
    p.setPen(Qt::NoPen);
    p.setBrush(QColor(70, 120, 180, 150));
    for (int b = 0; b < kSdHistogramBins; ++b) {
        if (!counts[b]) continue;
        const double x0 = xOf(sdBinEdgeMg(b)), x1 = xOf(sdBinEdgeMg(b + 1));
        const double h = double(counts[b]) / top * plot.height();
        p.drawRect(QRectF(x0, plot.bottom() - h, std::max(1.0, x1 - x0 - 0.5), h));
    }
    const double x = xOf(std::clamp(thresholdMg, kSdAxisMinMg, kSdAxisMaxMg));
    p.setPen(QPen(kThreshold, 2));
    p.drawLine(QPointF(x, plot.top()), QPointF(x, plot.bottom()));
}

// The still means before and after, each on its own sphere, from the same camera.
std::pair<QImage, QImage> renderSpheres(const FileCalibration& c, int size, QString& unavailable) {
    std::vector<std::array<double, 3>> raw, corrected;
    const CalibrationResult& r = c.result;
    for (std::size_t i : c.still.windows) {
        const Window& w = c.features.windows[i];
        raw.push_back(w.meanG);
        if (r.hasCoefficients()) {
            std::array<double, 3> v{};
            for (int a = 0; a < 3; ++a)
                v[a] = r.coefficients.apply(a, w.meanG[a], w.meanTemperatureC);
            corrected.push_back(v);
        }
    }
    // VTK keeps state shared between render windows: one report renders at a time.
    static std::mutex vtkMutex;
    std::lock_guard lock(vtkMutex);
    try {
        OffscreenVtk vtk;
        SphereScene scene(vtk.renderer(), c.options.calibration.gates.sphereCriterionG);
        scene.setPoints(SphereScene::kRaw, raw);
        scene.setPoints(SphereScene::kCorrected, corrected);
        scene.showLayerLegend(false);
        vtk.renderer()->GetActiveCamera()->Zoom(1.25);  // no legend to leave room for
        scene.setLayerVisible(SphereScene::kCorrected, false);
        const QImage before = vtk.render(size, size);
        scene.setLayerVisible(SphereScene::kCorrected, true);
        scene.setLayerVisible(SphereScene::kRaw, false);
        const QImage after = vtk.render(size, size);
        return {before, after};
    } catch (const std::exception& e) {
        unavailable =
            QString("The sphere cannot be drawn here: %1").arg(QString::fromUtf8(e.what()));
        return {};
    }
}

void drawSphere(QPainter& p, const QRect& area, const QImage& image, const QString& heading,
                const QString& caption, const QString& unavailable) {
    title(p, area, heading);
    const QRect frame(area.left(), area.top() + 26, area.width(), area.width());
    if (image.isNull()) {
        p.fillRect(frame, QColor(245, 245, 245));
        p.setPen(kMuted);
        p.setFont(font(13));
        p.drawText(frame.adjusted(12, 12, -12, -12), Qt::AlignCenter | Qt::TextWordWrap,
                   unavailable);
    } else {
        p.drawImage(frame, image);
    }
    p.setPen(QPen(kGrid, 1));
    p.setBrush(Qt::NoBrush);
    p.drawRect(frame);
    p.setPen(kMuted);
    p.setFont(font(13));
    p.drawText(QRect(area.left(), frame.bottom() + 6, area.width(), 40),
               Qt::AlignLeft | Qt::TextWordWrap, caption);
}

}  // namespace

Report renderReport(const FileCalibration& c) {
    Report report;
    auto& figures = report.figures;
    QImage& image = report.image;
    image = QImage(kWidth, kHeight, QImage::Format_RGB32);
    image.fill(Qt::white);
    QPainter p(&image);
    p.setRenderHint(QPainter::Antialiasing);
    p.setRenderHint(QPainter::TextAntialiasing);
    const RecordingInfo& info = c.info;
    const CalibrationResult& r = c.result;
    const Timeline& tl = c.features.timeline;

    // Header: the recording, the settings.
    const QString file = QFileInfo(QString::fromStdString(info.path)).fileName();
    figures["file"] = file;
    p.setPen(kInk);
    p.setFont(font(28, true));
    p.drawText(kMargin, 52, "Calibration report: " + file);
    QStringList left, right;
    const QString device = QString::fromStdString(
        info.device.empty() ? info.format : info.format + ", " + info.device);
    left << QString("Format and device: %1%2")
                .arg(device,
                     info.serial.empty() ? "" : ", serial " + QString::fromStdString(info.serial));
    left << QString("From %1 to %2 (%3 h, %4)")
                .arg(clockText(info, tl.firstS), clockText(info, tl.lastS))
                .arg(tl.durationS() / 3600, 0, 'f', 1)
                .arg(QString::fromStdString(info.timeZone));
    left << QString("%1 samples at %2 Hz (measured %3 Hz); %4 gaps; temperature: %5")
                .arg(tl.samples)
                .arg(info.nominalRateHz, 0, 'g', 6)
                .arg(tl.measuredRateHz, 0, 'f', 3)
                .arg(tl.gaps.size())
                .arg(info.hasTemperature ? "yes" : "no");
    const auto& o = c.options;
    right << QString("Still: SD below %1 mg on every axis, |mean| below %2 g, %3 s windows")
                 .arg(o.stillness.sdThresholdG * 1000, 0, 'g', 4)
                 .arg(o.stillness.meanGuardG, 0, 'g', 3)
                 .arg(c.features.windowS, 0, 'g', 4);
    right << QString("%1 still windows of %2 complete (%3 h)")
                 .arg(c.still.windows.size())
                 .arg(c.still.completeWindows)
                 .arg(c.still.stillHours(), 0, 'f', 1);
    right << QString("Method: %1; accelcal %2")
                 .arg(r.coefficientsFrom.empty() ? methodName(r.method) : "given coefficients",
                      ACCELCAL_VERSION);
    p.setFont(font(15));
    for (int i = 0; i < 3; ++i) {
        p.setPen(kInk);
        p.drawText(kMargin, 84 + 22 * i, left[i]);
        p.drawText(kWidth / 2 + 40, 84 + 22 * i, right[i]);
    }
    figures["samples"] = QString::number(tl.samples);
    figures["still_windows"] = QString::number(c.still.windows.size());
    figures["threshold_mg"] = QString::number(o.stillness.sdThresholdG * 1000, 'g', 4);

    drawTimePlot(p, QRect(kMargin, 160, kWidth - 2 * kMargin, 330), c);

    // The spheres, before and after.
    constexpr int kSphereSize = 400;
    QString unavailable;
    const auto [before, after] = renderSpheres(c, kSphereSize, unavailable);
    const QString beforeMg = decimalText(r.errorBeforeMg, 2),
                  afterMg = decimalText(r.errorAfterMg, 2);
    drawSphere(p, QRect(kMargin, 520, kSphereSize, kSphereSize), before, "Before calibration",
               QString("%1 still-window means; error %2 mg. Circles: the ±%3 g coverage test.")
                   .arg(c.still.windows.size())
                   .arg(beforeMg)
                   .arg(o.calibration.gates.sphereCriterionG, 0, 'g', 2),
               unavailable);
    drawSphere(p, QRect(kMargin + kSphereSize + 24, 520, kSphereSize, kSphereSize), after,
               r.hasCoefficients()
                   ? (r.accepted ? "After calibration" : "After the refused fit (not applied)")
                   : "After calibration: not fitted",
               r.hasCoefficients() ? QString("The same means calibrated; error %1 mg.").arg(afterMg)
                                   : QString("No coefficients: see the verdict."),
               r.hasCoefficients() ? unavailable : QString("Not calibrated"));

    // Under the spheres: how the still means cover each axis (the gate's test).
    const GateReport& gates = r.gates;
    title(p, QRect(kMargin, 1004, 2 * kSphereSize, 20),
          "Coverage of the sphere by the still means");
    p.setFont(font(14));
    for (int a = 0; a < 3; ++a) {
        const AxisCoverage& axis = gates.axes[a];
        const bool any = r.stillWindows > 0;
        const QString line = any ? QString("%1: %2 to %3 g")
                                       .arg(kAxes[a])
                                       .arg(axis.minG, 0, 'f', 2)
                                       .arg(axis.maxG, 0, 'f', 2)
                                 : QString("%1: no still windows").arg(kAxes[a]);
        p.setPen(axis.covered() ? QColor(26, 127, 55) : QColor(207, 34, 46));
        p.drawText(kMargin, 1050 + 22 * a, (axis.covered() ? "✓ " : "✗ ") + line);
        figures[QString("coverage_%1").arg(kAxes[a])] = line;
    }
    p.setPen(kInk);
    p.drawText(
        QRect(kMargin + 260, 1034, 2 * kSphereSize - 260, 70),
        Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap,
        gates.populated
            ? QString(
                  "Every axis has still means below -%1 g and above +%1 g: the sphere is covered.")
                  .arg(gates.sphereCriterionG, 0, 'g', 2)
            : QString("Some axis lacks still means below -%1 g or above +%1 g: the sphere is not "
                      "covered, and no fit can be trusted.")
                  .arg(gates.sphereCriterionG, 0, 'g', 2));

    // What the reader noticed (fills, gaps, dropped blocks, a clock off nominal): the
    // report is often all a reviewer sees of a recording.
    const std::vector<std::string> notes = recordingNotes(c.info, c.features.timeline);
    QStringList noteText;
    for (const std::string& n : notes)
        noteText << QString::fromStdString(n);
    const QString readNotes = noteText.isEmpty() ? QString("Reading: nothing to note.")
                                                 : "Reading: " + noteText.join(" ");
    p.setFont(font(12));
    p.setPen(kInk);
    const QRect notesBox(kMargin, 1122, 2 * kSphereSize + 24, kHeight - kMargin - 1122);
    const QFontMetrics fm = p.fontMetrics();
    // As many lines as fit; the rest ends in an ellipsis (all of it is in the PNG's text).
    const int noteLines = std::max(1, notesBox.height() / fm.lineSpacing());
    QString shown = readNotes;
    while (fm.boundingRect(notesBox, Qt::TextWordWrap, shown).height() >
               noteLines * fm.lineSpacing() &&
           shown.size() > 20)
        shown = shown.left(shown.size() * 9 / 10) + "…";
    p.drawText(notesBox, Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap, shown);
    figures["notes"] = readNotes;

    // Right column: histogram, coefficients, figures, verdict.
    const int x0 = kMargin + 2 * kSphereSize + 56, width = kWidth - kMargin - x0;
    drawHistogram(p, QRect(x0, 520, width, 230), c);
    title(p, QRect(x0, 776, width, 20),
          "Coefficients: (raw + offset) × scale + (T − Tref) × slope");
    const int rowH = 26, nameW = 156, cellW = (width - nameW) / 3;
    p.setFont(font(14, true));
    for (int a = 0; a < 3; ++a)
        p.drawText(QRect(x0 + nameW + a * cellW, 802, cellW, rowH), Qt::AlignCenter, kAxes[a]);
    const char* const rowKeys[kCoefficientRows] = {"offset", "scale", "slope", "intercept"};
    for (int row = 0; row < kCoefficientRows; ++row) {
        const int y = 802 + rowH * (row + 1);
        if (row % 2 == 0) p.fillRect(x0, y, width, rowH, QColor(246, 246, 246));
        p.setPen(kInk);
        p.setFont(font(14));
        p.drawText(QRect(x0 + 6, y, nameW, rowH), Qt::AlignLeft | Qt::AlignVCenter,
                   coefficientRowName(CoefficientRow(row)));
        for (int a = 0; a < 3; ++a) {
            const QString cell = coefficientCell(r, CoefficientRow(row), a);
            figures[QString("%1_%2").arg(rowKeys[row], kAxes[a])] = cell;
            p.drawText(QRect(x0 + nameW + a * cellW, y, cellW - 6, rowH),
                       Qt::AlignRight | Qt::AlignVCenter, cell);
        }
    }
    p.setFont(font(14));
    p.setPen(kInk);
    const QStringList lines = summaryLines(r);
    for (int i = 0; i < lines.size(); ++i)
        p.drawText(x0, 952 + 20 * i, lines[i]);
    figures["error_before_mg"] = beforeMg;
    figures["error_after_mg"] = afterMg;
    figures["calibration_uncertainty_mg"] = decimalText(r.calibrationUncertaintyMg, 2);
    figures["distinct_orientations"] = QString::number(r.distinctOrientations);
    figures["norm_mean_before_g"] = decimalText(r.normBefore.meanG, 5);
    figures["norm_mean_after_g"] = decimalText(r.normAfter.meanG, 5);
    figures["norm_sd_before_mg"] = decimalText(r.normBefore.sdMg, 2);
    figures["norm_sd_after_mg"] = decimalText(r.normAfter.sdMg, 2);
    figures["reference_temperature_c"] =
        r.coefficients.usesTemperature()
            ? QString::number(r.coefficients.referenceTemperatureC, 'f', 2)
            : "none";

    const QRect verdict(x0, 1040, width, kHeight - kMargin - 1040);
    const bool accepted = r.accepted;
    p.setPen(QPen(accepted ? QColor(26, 127, 55) : QColor(207, 34, 46), 2));
    p.setBrush(accepted ? QColor(226, 244, 230) : QColor(252, 228, 228));
    p.drawRoundedRect(verdict, 6, 6);
    p.setFont(font(17, true));
    const QString heading =
        accepted ? "Accepted: the calibration is applied." : "Refused: identity is applied.";
    p.drawText(verdict.adjusted(14, 8, -14, 0), Qt::AlignLeft | Qt::AlignTop, heading);
    QStringList qc;
    for (const Finding& f : r.findings)
        qc << QString::fromStdString(f.sentence);
    p.setPen(kInk);
    p.setFont(font(14));
    p.drawText(verdict.adjusted(14, 36, -14, -8), Qt::AlignLeft | Qt::AlignTop | Qt::TextWordWrap,
               qc.join(" "));
    figures["verdict"] = accepted ? "accepted" : "refused";
    figures["qc"] = qc.join(" ");
    p.end();
    for (const auto& [key, value] : figures)
        image.setText(key, value);
    return report;
}

void writeReportPng(const FileCalibration& calibration, const std::string& path) {
    const Report report = renderReport(calibration);
    page::writePng(report.image, path);
}

}  // namespace accelcal::ui
