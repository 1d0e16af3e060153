// SPDX-License-Identifier: GPL-3.0-or-later
#include "study_overview.h"

#include <QDateTime>
#include <QDir>
#include <QPainter>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>
#include <vector>

#include "accelcal/error.h"
#include "accelcal/output_file.h"
#include "accelcal/version.h"
#include "page_style.h"
#include "study_model.h"

namespace accelcal::ui {
namespace {

using page::font;
using page::kGrid;
using page::kInk;
using page::kMargin;
using page::kMuted;
using page::title;

const QColor kApplied(46, 139, 62), kRefused(190, 40, 40), kNotCalibrated(150, 150, 150),
    kBefore(230, 130, 30), kAfter(31, 119, 180);

double median(std::vector<double> v) {
    if (v.empty()) return std::nan("");
    std::sort(v.begin(), v.end());
    const std::size_t n = v.size();
    return n % 2 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

QString mg(double v) {
    return std::isfinite(v) ? QString::number(v, 'f', 2) : QString("–");
}

// Verdict codes in the order a reader wants them, each with how it is drawn.
struct VerdictRow {
    std::string code;
    QString label;
    QColor colour;
    int count = 0;
};

void drawVerdicts(QPainter& p, const QRect& area, std::vector<VerdictRow>& rows, int reviewed) {
    title(p, area, QObject::tr("Verdicts"));
    int largest = 1;
    for (const VerdictRow& r : rows)
        largest = std::max(largest, r.count);
    const int labelWidth = 230, barLeft = area.left() + labelWidth;
    const int barSpan = area.right() - barLeft - 70;
    int y = area.top() + 44;
    p.setFont(font(15));
    for (const VerdictRow& r : rows) {
        p.setPen(kInk);
        p.drawText(QRect(area.left(), y, labelWidth - 12, 26), Qt::AlignRight | Qt::AlignVCenter,
                   r.label);
        const int w = r.count ? std::max(2, r.count * barSpan / largest) : 0;
        p.fillRect(barLeft, y + 3, w, 20, r.colour);
        p.drawText(QRect(barLeft + w + 8, y, 70, 26), Qt::AlignLeft | Qt::AlignVCenter,
                   QString::number(r.count));
        y += 34;
    }
    p.setPen(kMuted);
    p.setFont(font(14));
    p.drawText(QRect(area.left(), y + 8, area.width(), 24), Qt::AlignLeft,
               QObject::tr("Changed by a person in the study view: %1").arg(reviewed));
}

void drawErrors(QPainter& p, const QRect& area, const std::vector<double>& before,
                const std::vector<double>& after) {
    title(p, area, QObject::tr("Error before and after calibration (mg): recordings per bin"));
    const QRect plot = area.adjusted(56, 40, -12, -76);
    p.setPen(QPen(kGrid, 1));
    p.drawRect(plot);
    if (before.empty()) return;
    // The range: up to the 95th percentile of the errors before, whole mg, at least 5.
    std::vector<double> sorted = before;
    std::sort(sorted.begin(), sorted.end());
    const double top =
        std::max(5.0, std::ceil(sorted[static_cast<std::size_t>(0.95 * (sorted.size() - 1))]));
    constexpr int kBins = 40;
    const auto histogram = [&](const std::vector<double>& v) {
        std::vector<int> counts(kBins, 0);
        for (double x : v)
            if (std::isfinite(x))
                ++counts[std::clamp(static_cast<int>(x / top * kBins), 0, kBins - 1)];
        return counts;
    };
    const std::vector<int> b = histogram(before), a = histogram(after);
    const int most = std::max(
        1, std::max(*std::max_element(b.begin(), b.end()), *std::max_element(a.begin(), a.end())));
    const double binWidth = plot.width() / double(kBins);
    for (int k = 0; k < kBins; ++k)
        for (const auto& [counts, colour, inset] :
             {std::tuple{&b, kBefore, 0.0}, std::tuple{&a, kAfter, binWidth * 0.3}}) {
            const double h = (*counts)[k] * double(plot.height() - 4) / most;
            QColor fill = colour;
            fill.setAlpha(170);
            p.fillRect(QRectF(plot.left() + k * binWidth + inset, plot.bottom() - h,
                              binWidth * 0.7 - 1, h),
                       fill);
        }
    p.setFont(font(12));
    p.setPen(kMuted);
    for (int t = 0; t <= 5; ++t) {
        const double v = top * t / 5;
        const double x = plot.left() + plot.width() * t / 5.0;
        p.drawText(QRectF(x - 40, plot.bottom() + 4, 80, 16), Qt::AlignCenter,
                   t == 5 ? QString("≥ %1").arg(v, 0, 'g', 3) : QString::number(v, 'g', 3));
    }
    p.drawText(QRectF(area.left(), plot.top() - 2, 50, 16), Qt::AlignRight, QString::number(most));
    p.setFont(font(14));
    p.setPen(kInk);
    const int legendY = plot.bottom() + 24;
    p.fillRect(plot.left(), legendY + 4, 14, 14, kBefore);
    p.drawText(plot.left() + 20, legendY + 16,
               QObject::tr("before: %1 recordings, median %2 mg")
                   .arg(before.size())
                   .arg(mg(median(before))));
    p.fillRect(plot.left(), legendY + 26, 14, 14, kAfter);
    p.drawText(plot.left() + 20, legendY + 38,
               QObject::tr("after, where applied: %1 recordings, median %2 mg")
                   .arg(after.size())
                   .arg(mg(median(after))));
}

// A device's largest change between two of its recordings in a row (accepted ones).
struct Drift {
    std::string serial;
    int recordings = 0;
    double offsetMg = 0, gainPercent = 0;
};

std::vector<Drift> drifts(const Study& study) {
    std::map<std::string, std::vector<const StudyEntry*>> bySerial;
    for (const StudyEntry& e : study.entries)
        if (e.record.accepted && e.fitted && !e.record.serial.empty() &&
            std::isfinite(e.record.startS))
            bySerial[e.record.serial].push_back(&e);
    std::vector<Drift> out;
    for (auto& [serial, list] : bySerial) {
        if (list.size() < 2) continue;
        std::sort(list.begin(), list.end(), [](const StudyEntry* a, const StudyEntry* b) {
            return a->record.startS < b->record.startS;
        });
        Drift d{serial, static_cast<int>(list.size())};
        for (std::size_t i = 1; i < list.size(); ++i)
            for (int a = 0; a < 3; ++a) {
                d.offsetMg = std::max(
                    d.offsetMg,
                    std::fabs(list[i]->found.offsetG[a] - list[i - 1]->found.offsetG[a]) * 1000);
                d.gainPercent = std::max(
                    d.gainPercent,
                    std::fabs(list[i]->found.scale[a] - list[i - 1]->found.scale[a]) * 100);
            }
        out.push_back(d);
    }
    std::sort(out.begin(), out.end(),
              [](const Drift& a, const Drift& b) { return a.offsetMg > b.offsetMg; });
    return out;
}

void drawDrifts(QPainter& p, const QRect& area, const std::vector<Drift>& list, int devices) {
    title(p, area,
          QObject::tr("Devices: the largest change of an offset (mg) and a gain (%) between two "
                      "of their accepted recordings in a row"));
    p.setFont(font(14));
    p.setPen(kMuted);
    p.drawText(QRect(area.left(), area.top() + 26, area.width(), 22), Qt::AlignLeft,
               QObject::tr("%1 devices; %2 with two or more accepted recordings (the 20 that "
                           "moved most are drawn)")
                   .arg(devices)
                   .arg(list.size()));
    if (list.empty()) return;
    double largest = 0.01;
    for (const Drift& d : list)
        largest = std::max(largest, d.offsetMg);
    const int rows = std::min<int>(20, static_cast<int>(list.size()));
    const int rowHeight = std::min(22, (area.height() - 60) / std::max(rows, 1));
    const int labelWidth = 260, barLeft = area.left() + labelWidth,
              barSpan = area.width() - labelWidth - 260;
    int y = area.top() + 56;
    p.setFont(font(13));
    for (int i = 0; i < rows; ++i) {
        const Drift& d = list[static_cast<std::size_t>(i)];
        p.setPen(kInk);
        p.drawText(QRect(area.left(), y, labelWidth - 10, rowHeight),
                   Qt::AlignRight | Qt::AlignVCenter,
                   QObject::tr("%1 (%2 recordings)")
                       .arg(QString::fromStdString(d.serial))
                       .arg(d.recordings));
        const int w = std::max(1, static_cast<int>(d.offsetMg / largest * barSpan));
        p.fillRect(barLeft, y + 3, w, rowHeight - 6, kAfter);
        p.drawText(QRect(barLeft + w + 8, y, 250, rowHeight), Qt::AlignLeft | Qt::AlignVCenter,
                   QObject::tr("%1 mg, %2 %").arg(mg(d.offsetMg)).arg(d.gainPercent, 0, 'f', 2));
        y += rowHeight;
    }
}

}  // namespace

StudyOverview renderStudyOverview(const Study& study) {
    StudyOverview overview;
    QImage& image = overview.image;
    image = QImage(page::kWidth, page::kHeight, QImage::Format_RGB32);
    image.fill(Qt::white);
    QPainter p(&image);
    p.setRenderHint(QPainter::Antialiasing);
    auto& figures = overview.figures;

    std::vector<VerdictRow> verdicts = {
        {"calibrated", QObject::tr("calibrated"), kApplied},
        {"given_applied", QObject::tr("given coefficients applied"), kApplied},
        {"refused", QObject::tr("fitted, refused"), kRefused},
        {"given_refused", QObject::tr("given coefficients refused"), kRefused},
        {"rejected_by_user", QObject::tr("rejected by a person"), kRefused},
        {"not_calibrated", QObject::tr("not calibrated (the gates)"), kNotCalibrated}};
    VerdictRow other{"", QObject::tr("other"), kNotCalibrated};
    std::vector<double> before, after;
    int accepted = 0, refused = 0, notCalibrated = 0, reviewed = 0;
    std::set<std::string> serials;
    for (const StudyEntry& e : study.entries) {
        auto row = std::find_if(verdicts.begin(), verdicts.end(),
                                [&](const VerdictRow& r) { return r.code == e.verdict(); });
        ++(row == verdicts.end() ? other : *row).count;
        switch (studyStatus(e)) {
            case StudyStatus::Accepted:
                ++accepted;
                break;
            case StudyStatus::Refused:
                ++refused;
                break;
            case StudyStatus::NotCalibrated:
                ++notCalibrated;
                break;
        }
        reviewed += !e.reviewedAt.empty();
        if (!e.record.serial.empty()) serials.insert(e.record.serial);
        if (std::isfinite(e.record.errorBeforeMg)) before.push_back(e.record.errorBeforeMg);
        if (e.record.accepted && std::isfinite(e.record.errorAfterMg))
            after.push_back(e.record.errorAfterMg);
    }
    if (other.count) verdicts.push_back(other);
    const std::vector<Drift> moved = drifts(study);

    const QString name = QDir(QString::fromStdString(study.folder)).dirName();
    p.setPen(kInk);
    p.setFont(font(28, true));
    p.drawText(kMargin, 52, QObject::tr("Study overview: %1").arg(name));
    p.setFont(font(15));
    p.setPen(kMuted);
    QString line = QObject::tr("%1 recordings: %2 accepted, %3 refused, %4 not calibrated")
                       .arg(study.entries.size())
                       .arg(accepted)
                       .arg(refused)
                       .arg(notCalibrated);
    if (study.unreadable.size() == 1)
        line += QObject::tr("; 1 result file could not be read");
    else if (!study.unreadable.empty())
        line += QObject::tr("; %1 result files could not be read").arg(study.unreadable.size());
    p.drawText(kMargin, 82, line);
    p.drawText(kMargin, 104,
               QObject::tr("%1 · accelcal %2 · drawn %3 UTC")
                   .arg(QString::fromStdString(study.folder), ACCELCAL_VERSION,
                        QDateTime::currentDateTimeUtc().toString("yyyy-MM-dd hh:mm")));
    const int top = 130, half = (page::kWidth - 3 * kMargin) / 2;
    drawVerdicts(p, QRect(kMargin, top, half, 420), verdicts, reviewed);
    drawErrors(p, QRect(2 * kMargin + half, top, half, 420), before, after);
    drawDrifts(p, QRect(kMargin, top + 450, page::kWidth - 2 * kMargin, 590), moved,
               static_cast<int>(serials.size()));
    p.end();

    figures["recordings"] = QString::number(study.entries.size());
    figures["accepted"] = QString::number(accepted);
    figures["refused"] = QString::number(refused);
    figures["not_calibrated"] = QString::number(notCalibrated);
    figures["reviewed"] = QString::number(reviewed);
    figures["unreadable"] = QString::number(study.unreadable.size());
    figures["median_error_before_mg"] = mg(median(before));
    figures["median_error_after_mg"] = mg(median(after));
    figures["devices"] = QString::number(serials.size());
    figures["devices_with_repeats"] = QString::number(moved.size());
    if (!moved.empty()) {
        figures["largest_offset_change_mg"] = mg(moved.front().offsetMg);
        figures["largest_offset_change_serial"] = QString::fromStdString(moved.front().serial);
    }
    for (const auto& [key, value] : figures)
        image.setText(key, value);
    return overview;
}

void writeStudyOverviewPng(const Study& study, const std::string& path) {
    const StudyOverview overview = renderStudyOverview(study);
    page::writePng(overview.image, path);
}

}  // namespace accelcal::ui
