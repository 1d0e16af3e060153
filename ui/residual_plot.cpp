// SPDX-License-Identifier: GPL-3.0-or-later
#include "residual_plot.h"

#include <QComboBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QVBoxLayout>

#include <algorithm>
#include <cmath>

namespace accelcal::ui {

ResidualPlot::ResidualPlot(Session* session, QWidget* parent) : QWidget(parent), session_(session) {
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(0, 0, 0, 0);
    auto* bar = new QHBoxLayout;
    bar->addWidget(new QLabel(tr("||v|| − 1 against")));
    againstBox_ = new QComboBox;
    againstBox_->addItems({tr("temperature"), tr("time")});
    againstBox_->setToolTip(
        tr("A temperature effect shows as a slope against temperature; a drift as a trend "
           "against time"));
    connect(againstBox_, &QComboBox::currentIndexChanged, this,
            [this](int i) { setAgainst(Against(i)); });
    bar->addWidget(againstBox_);
    bar->addStretch();
    layout->addLayout(bar);
    view_ = new QChartView;
    view_->setRenderHint(QPainter::Antialiasing, false);
    view_->setMinimumSize(260, 200);
    QChart* chart = view_->chart();
    chart->legend()->setAlignment(Qt::AlignTop);
    before_ = new QScatterSeries;
    after_ = new QScatterSeries;
    for (auto [series, colour] :
         {std::pair{before_, QColor(237, 125, 33)}, std::pair{after_, QColor(31, 102, 204)}}) {
        series->setMarkerSize(4);
        series->setColor(colour);
        series->setBorderColor(colour);
        chart->addSeries(series);
    }
    xAxis_ = new QValueAxis;
    yAxis_ = new QValueAxis;
    yAxis_->setTitleText(tr("||v|| − 1 (mg)"));
    yAxis_->setLabelFormat("%.0f");
    chart->addAxis(xAxis_, Qt::AlignBottom);
    chart->addAxis(yAxis_, Qt::AlignLeft);
    for (QScatterSeries* s : {before_, after_}) {
        s->attachAxis(xAxis_);
        s->attachAxis(yAxis_);
    }
    layout->addWidget(view_, 1);
    connect(session_, &Session::selectionChanged, this, &ResidualPlot::rebuildWhenShown);
    connect(session_, &Session::calibrationChanged, this, &ResidualPlot::rebuildWhenShown);
    connect(session_, &Session::recordingChanged, this, &ResidualPlot::rebuildWhenShown);
    rebuild();
}

void ResidualPlot::setAgainst(Against against) {
    against_ = against;
    if (againstBox_->currentIndex() != int(against)) againstBox_->setCurrentIndex(int(against));
    rebuild();
}

int ResidualPlot::pointCount(bool after) const {
    return static_cast<int>((after ? after_ : before_)->count());
}

QString ResidualPlot::title() const {
    return view_->chart()->title();
}

void ResidualPlot::rebuildWhenShown() {
    if (onScreen())
        rebuild();
    else
        stale_ = true;
}

void ResidualPlot::setOnScreen(bool onScreen) {
    onScreen_ = onScreen;
    if (stale_ && this->onScreen()) rebuild();
}

void ResidualPlot::showEvent(QShowEvent* event) {
    QWidget::showEvent(event);
    if (stale_ && onScreen()) rebuild();
}

void ResidualPlot::rebuild() {
    stale_ = false;
    QList<QPointF> before, after;
    const auto recording = session_->recording();
    const bool byTemperature =
        against_ == Against::Temperature && recording && recording->info.hasTemperature;
    const std::optional<Coefficients> c = session_->shown();
    double lo = 1e300, hi = -1e300, ylo = 0, yhi = 0;
    std::size_t shown = 0, all = 0;
    if (recording) {
        const auto& windows = session_->features().windows;
        const auto& still = session_->still().windows;
        all = still.size();
        // Every k-th window: thousands of markers draw in milliseconds, 60,000 do not.
        const std::size_t step =
            std::max<std::size_t>(1, (still.size() + kMostPoints - 1) / kMostPoints);
        for (std::size_t k = 0; k < still.size(); k += step) {
            const Window& w = windows[still[k]];
            const double x = byTemperature
                                 ? w.meanTemperatureC
                                 : (w.startS - session_->features().timeline.firstS) / 3600;
            if (!std::isfinite(x)) continue;
            const double raw = std::sqrt(w.meanG[0] * w.meanG[0] + w.meanG[1] * w.meanG[1] +
                                         w.meanG[2] * w.meanG[2]);
            before.append(QPointF(x, (raw - 1) * 1000));
            if (c) {
                double n2 = 0;
                for (int a = 0; a < 3; ++a) {
                    const double v = c->apply(a, w.meanG[a], w.meanTemperatureC);
                    n2 += v * v;
                }
                after.append(QPointF(x, (std::sqrt(n2) - 1) * 1000));
            }
            lo = std::min(lo, x);
            hi = std::max(hi, x);
            ++shown;
        }
        for (const QList<QPointF>* list : {&before, &after})
            for (const QPointF& p : *list) {
                ylo = std::min(ylo, p.y());
                yhi = std::max(yhi, p.y());
            }
    }
    before_->replace(before);
    after_->replace(after);
    before_->setName(tr("before"));
    after_->setName(c ? tr("after: %1").arg(session_->shownLabel())
                      : tr("after: not calibrated yet"));
    xAxis_->setTitleText(byTemperature ? tr("temperature (°C)") : tr("time since the start (h)"));
    if (shown > 0) {
        const double pad = std::max(0.5, 0.04 * (hi - lo));
        xAxis_->setRange(lo - pad, hi + pad);
        const double ypad = std::max(1.0, 0.08 * (yhi - ylo));
        yAxis_->setRange(ylo - ypad, yhi + ypad);
    }
    QString t;
    if (against_ == Against::Temperature && recording && !recording->info.hasTemperature)
        t = tr("This recording has no temperature: shown against time.");
    else if (shown < all)
        t = tr("Every %1th of %2 still windows")
                .arg((all + shown - 1) / std::max<std::size_t>(shown, 1))
                .arg(all);
    view_->chart()->setTitle(t);
}

}  // namespace accelcal::ui
