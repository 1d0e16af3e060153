// SPDX-License-Identifier: GPL-3.0-or-later
#include "device_plot.h"

#include <QChart>
#include <QChartView>
#include <QDateTime>
#include <QDateTimeAxis>
#include <QLabel>
#include <QLegendMarker>
#include <QLineSeries>
#include <QScatterSeries>
#include <QVBoxLayout>
#include <QValueAxis>

#include <algorithm>
#include <cmath>

#include "axis_colours.h"

namespace accelcal::ui {
namespace {

// The bar covers ±1.96 standard errors: 95 % of the estimate's spread.
constexpr double kBarStandardErrors = 1.96;

struct Figure {
    const char* title;
    const char* unit;
    double (*value)(const StudyEntry&, int axis);
    double (*se)(const StudyEntry&, int axis);
};

const Figure kOffset{"Offset", "mg",
                     [](const StudyEntry& e, int a) { return e.found.offsetG[a] * 1000; },
                     [](const StudyEntry& e, int a) { return e.offsetSeG[a] * 1000; }};
const Figure kGain{"Gain error", "%",
                   [](const StudyEntry& e, int a) { return (e.found.scale[a] - 1) * 100; },
                   [](const StudyEntry& e, int a) { return e.scaleSe[a] * 100; }};

QChart* chartOf(const std::vector<const StudyEntry*>& entries, const Figure& f) {
    auto* chart = new QChart;
    chart->setTitle(QObject::tr("%1 (%2) per axis, ±%3 standard errors")
                        .arg(f.title, f.unit)
                        .arg(kBarStandardErrors));
    auto* time = new QDateTimeAxis;
    time->setFormat("yyyy-MM-dd");
    time->setTitleText(QObject::tr("recording start"));
    auto* value = new QValueAxis;
    value->setTitleText(QString("%1 (%2)").arg(f.title, f.unit));
    chart->addAxis(time, Qt::AlignBottom);
    chart->addAxis(value, Qt::AlignLeft);
    double lo = 1e300, hi = -1e300, first = 1e300, last = -1e300;
    const char* names[3] = {"x", "y", "z"};
    const auto attach = [&](QXYSeries* s) {
        chart->addSeries(s);
        s->attachAxis(time);
        s->attachAxis(value);
    };
    for (int a = 0; a < 3; ++a) {
        auto* applied = new QScatterSeries;
        auto* refused = new QScatterSeries;
        applied->setName(names[a]);
        applied->setColor(axisColour(a));
        refused->setColor(axisColour(a));
        refused->setBrush(Qt::NoBrush);  // hollow: a fit that was not applied
        for (auto* s : {applied, refused}) {
            s->setMarkerSize(9);
            s->setBorderColor(axisColour(a));
        }
        for (const StudyEntry* e : entries) {
            const double ms = e->record.startS * 1000;
            const double v = f.value(*e, a), bar = kBarStandardErrors * f.se(*e, a);
            (e->record.accepted ? applied : refused)->append(ms, v);
            lo = std::min(lo, v);
            hi = std::max(hi, v);
            first = std::min(first, ms);
            last = std::max(last, ms);
            if (!std::isfinite(bar)) continue;
            auto* line = new QLineSeries;
            line->setPen(QPen(axisColour(a), 1.5));
            line->append(ms, v - bar);
            line->append(ms, v + bar);
            attach(line);
            lo = std::min(lo, v - bar);
            hi = std::max(hi, v + bar);
        }
        attach(applied);
        attach(refused);
    }
    for (QLegendMarker* m : chart->legend()->markers())  // x, y, z only, not the bars
        m->setVisible(qobject_cast<QScatterSeries*>(m->series()) && !m->series()->name().isEmpty());
    if (lo <= hi) {
        const double pad = std::max(0.05 * (hi - lo), 0.01);
        value->setRange(lo - pad, hi + pad);
        // Ticks on midnights, a whole number of days apart (a date label then names the
        // day its tick starts), with a day to spare either side.
        const double dayMs = 86400e3;
        const double startDay = std::floor(first / dayMs) - 1;
        double days = std::ceil(last / dayMs) + 1 - startDay;
        double step = 1;
        for (double s : {1.0, 2.0, 7.0, 14.0, 28.0, 91.0, 182.0, 364.0})
            if (days / s <= 8) {
                step = s;
                break;
            }
        days = std::ceil(days / step) * step;
        time->setTickCount(static_cast<int>(days / step) + 1);
        time->setRange(
            QDateTime::fromMSecsSinceEpoch(static_cast<qint64>(startDay * dayMs), Qt::UTC),
            QDateTime::fromMSecsSinceEpoch(static_cast<qint64>((startDay + days) * dayMs),
                                           Qt::UTC));
    }
    return chart;
}

}  // namespace

DevicePlot::DevicePlot(const Study& study, const std::string& serial, QWidget* parent)
    : QWidget(parent, Qt::Window), serial_(serial) {
    std::vector<const StudyEntry*> entries;
    for (const StudyEntry& e : study.entries) {
        if (e.record.serial != serial) continue;
        if (e.fitted && std::isfinite(e.record.startS))
            entries.push_back(&e);
        else
            ++leftOut_;
    }
    std::sort(entries.begin(), entries.end(), [](const StudyEntry* a, const StudyEntry* b) {
        return a->record.startS < b->record.startS;
    });
    drawn_ = static_cast<int>(entries.size());
    setWindowTitle(tr("Device %1 – accelcal").arg(QString::fromStdString(serial)));
    offsets_ = chartOf(entries, kOffset);
    gains_ = chartOf(entries, kGain);
    const QString device = QString::fromStdString(serial);
    QString note = drawn_ == 1 ? tr("1 recording of device %1 fitted").arg(device)
                               : tr("%1 recordings of device %2 fitted").arg(drawn_).arg(device);
    note += tr("; filled: applied, hollow: a refused fit, not applied.");
    if (leftOut_ > 0) note += tr(" Not drawn, without a fit or a start time: %1.").arg(leftOut_);
    note_ = new QLabel(note);
    note_->setWordWrap(true);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(note_);
    for (QChart* c : {offsets_, gains_}) {
        auto* view = new QChartView(c);
        view->setRenderHint(QPainter::Antialiasing);
        view->setMinimumHeight(240);
        layout->addWidget(view, 1);
    }
    resize(900, 640);
}

}  // namespace accelcal::ui
