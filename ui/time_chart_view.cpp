// SPDX-License-Identifier: GPL-3.0-or-later
#include "time_chart_view.h"

#include <QApplication>
#include <QDateTime>
#include <QFontMetrics>
#include <QGraphicsLayout>
#include <QMouseEvent>
#include <QRubberBand>
#include <QTimer>
#include <QWheelEvent>

#include <cmath>
#include <cstdlib>
#include <ctime>

#include "overlay_bands.h"
#include "still_shading.h"

namespace accelcal::ui {

void useRecordingClock() {
    qputenv("TZ", "UTC");
    tzset();
}

TimeChartView::TimeChartView(Session* session, ViewRange* range, QWidget* parent)
    : QChartView(parent), session_(session), range_(range) {
    chart()->legend()->hide();
    timeAxis_ = new QDateTimeAxis;
    timeAxis_->setTickCount(7);
    chart()->addAxis(timeAxis_, Qt::AlignBottom);
    shading_ = new StillShading(session, this, chart());
    gaps_ = new OverlayBands(OverlayBands::Kind::Gap, session, this, chart());
    exclusions_ = new OverlayBands(OverlayBands::Kind::Exclusion, session, this, chart());
    setMinimumHeight(150);
    setRenderHint(QPainter::Antialiasing, false);
    setHorizontalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setVerticalScrollBarPolicy(Qt::ScrollBarAlwaysOff);
    setMouseTracking(true);
    setToolTip(
        tr("Wheel: zoom around the cursor. Drag: pan. Shift+drag or right-drag: zoom to a stretch. "
           "Ctrl+drag: exclude a stretch (not worn, on a shaker): its windows are never still; "
           "Ctrl+click "
           "in it: take it back. Double-click: whole recording."));
    connect(range_, &ViewRange::changed, this, &TimeChartView::applyRange);
    connect(chart(), &QChart::plotAreaChanged, this, [this](const QRectF& area) {
        shading_->setArea(area);
        gaps_->setArea(area);
        exclusions_->setArea(area);
        // The envelope has a column per pixel: only a new width needs new points, and
        // several layout passes in a row need them once.
        if (area.width() != refreshedWidth_ && !refreshPending_) {
            refreshPending_ = true;
            QTimer::singleShot(0, this, [this] {
                refreshPending_ = false;
                refreshedWidth_ = plotArea().width();
                refresh();
            });
        }
    });
    connect(session_, &Session::selectionChanged, this, [this] { shading_->update(); });
    connect(session_, &Session::recordingChanged, this, [this] { gaps_->update(); });
    connect(session_, &Session::exclusionsChanged, this, [this] { exclusions_->update(); });
    connect(session_, &Session::selectedWindowChanged, this, [this] { shading_->update(); });
}

void TimeChartView::setShadingVisible(bool visible) {
    shadingVisible_ = visible;
    shading_->setVisible(visible && !previewing_);
}

void TimeChartView::showPreviewSpan(double startS, double endS) {
    if (!previewing_) {
        previewing_ = true;
        shading_->hide();
        gaps_->hide();
        exclusions_->hide();
    }
    setAxisSpan(startS, endS);
}

void TimeChartView::endPreview() {
    if (!previewing_) return;
    previewing_ = false;
    shading_->setVisible(shadingVisible_);
    gaps_->show();
    exclusions_->show();
    setAxisSpan(range_->startS(), range_->endS());
}

int TimeChartView::leftRoomPx() {
    // The value axis' title (turned on its side) and labels as wide as "-10.00".
    const QFontMetrics metrics(QApplication::font());
    return metrics.height() + metrics.horizontalAdvance("-10.00") + 26;
}

void TimeChartView::setTopRoomPx(int px) {
    topRoomPx_ = px;
    placePlotArea();
}

void TimeChartView::placePlotArea() {
    const QSizeF size = chart()->size();
    const QRectF area(leftRoomPx(), topRoomPx_,
                      std::max(10.0, size.width() - leftRoomPx() - kRightRoomPx),
                      std::max(10.0, size.height() - topRoomPx_ - kBottomRoomPx));
    if (chart()->plotArea() != area) {
        chart()->setPlotArea(area);
        // Qt Charts lays the axes out again only when the chart's size changes; a new
        // plot area at the same size (a wider window, the same height) needs asking.
        chart()->layout()->invalidate();
    }
    // A legend sits in the room above, placed too: the layout would squeeze it.
    QLegend* legend = chart()->legend();
    if (legend->isVisible()) {
        if (legend->isAttachedToChart()) legend->detachFromChart();
        legend->setGeometry(QRectF(area.left(), 2, area.width(), topRoomPx_ - 4));
    }
}

void TimeChartView::cacheChartItems() {
    const QList<QGraphicsItem*> children = chart()->childItems();
    std::vector<QGraphicsItem*> pending(children.begin(), children.end());
    while (!pending.empty()) {
        QGraphicsItem* item = pending.back();
        pending.pop_back();
        if (item == chart()->legend()) continue;  // its labels are laid out later: not cached
        item->setCacheMode(QGraphicsItem::DeviceCoordinateCache);
        for (QGraphicsItem* child : item->childItems())
            pending.push_back(child);
    }
}

QRectF TimeChartView::plotArea() const {
    return chart()->plotArea();
}

double TimeChartView::timeAt(qreal x) const {
    const QRectF a = plotArea();
    return range_->startS() + (x - a.left()) / a.width() * range_->spanS();
}

qreal TimeChartView::xAt(double t) const {
    const QRectF a = plotArea();
    return a.left() + (t - range_->startS()) / range_->spanS() * a.width();
}

void TimeChartView::setAxisSpan(double startS, double endS) {
    timeAxis_->setRange(
        QDateTime::fromMSecsSinceEpoch(static_cast<qint64>(std::floor(startS * 1000))),
        QDateTime::fromMSecsSinceEpoch(static_cast<qint64>(std::ceil(endS * 1000))));
    // Labels as precise as the span needs.
    const double span = endS - startS;
    const QString format = span > 3 * 86400 ? "ddd d MMM hh:mm"
                           : span > 3600    ? "d MMM hh:mm"
                           : span > 60      ? "hh:mm:ss"
                                            : "hh:mm:ss.zzz";
    if (timeAxis_->format() != format) timeAxis_->setFormat(format);
}

void TimeChartView::applyRange() {
    setAxisSpan(range_->startS(), range_->endS());
    refreshedWidth_ = plotArea().width();
    refresh();
    shading_->update();
    gaps_->update();
    exclusions_->update();
}

void TimeChartView::resizeEvent(QResizeEvent* event) {
    QChartView::resizeEvent(event);
    placePlotArea();
    refresh();
}

void TimeChartView::wheelEvent(QWheelEvent* event) {
    const double steps = event->angleDelta().y() / 120.0;
    if (steps == 0 || !session_->hasRecording()) return;
    if (previewing_) return;  // the recording before is not what is shown: no zoom
    range_->zoomAround(timeAt(event->position().x()), std::pow(0.8, steps));
    event->accept();
}

void TimeChartView::mousePressEvent(QMouseEvent* event) {
    if (!session_->hasRecording()) return;
    if (previewing_) return;  // nor pan, nor exclude
    if (event->button() == Qt::LeftButton && pressContent(event)) {
        drag_ = Drag::Content;
        return;
    }
    pressAt_ = event->pos();
    pressStartS_ = range_->startS();
    pressEndS_ = range_->endS();
    const bool exclude =
        event->button() == Qt::LeftButton && (event->modifiers() & Qt::ControlModifier);
    const bool zoom =
        event->button() == Qt::RightButton ||
        (event->button() == Qt::LeftButton && (event->modifiers() & Qt::ShiftModifier));
    if (exclude || zoom) {
        drag_ = exclude ? Drag::Exclude : Drag::Zoom;
        if (!rubberBand_) rubberBand_ = new QRubberBand(QRubberBand::Rectangle, viewport());
        rubberBand_->setGeometry(QRect(pressAt_, QSize(1, static_cast<int>(plotArea().height()))));
        rubberBand_->show();
    } else if (event->button() == Qt::LeftButton) {
        drag_ = Drag::Pan;
        setCursor(Qt::ClosedHandCursor);
    }
}

void TimeChartView::mouseMoveEvent(QMouseEvent* event) {
    switch (drag_) {
        case Drag::Content:
            moveContent(event);
            return;
        case Drag::Pan: {
            const double perPixel = (pressEndS_ - pressStartS_) / plotArea().width();
            const double shift = -(event->pos().x() - pressAt_.x()) * perPixel;
            range_->show(pressStartS_ + shift, pressEndS_ + shift);
            return;
        }
        case Drag::Exclude:
        case Drag::Zoom: {
            const QRectF a = plotArea();
            const int x0 = std::min(pressAt_.x(), event->pos().x()),
                      x1 = std::max(pressAt_.x(), event->pos().x());
            rubberBand_->setGeometry(QRect(x0, static_cast<int>(a.top()), std::max(1, x1 - x0),
                                           static_cast<int>(a.height())));
            return;
        }
        case Drag::None:
            moveContent(event);
            return;
    }
}

void TimeChartView::mouseReleaseEvent(QMouseEvent* event) {
    const Drag drag = drag_;
    drag_ = Drag::None;
    unsetCursor();
    if (drag == Drag::Content) {
        releaseContent(event);
    } else if (drag == Drag::Pan && (event->pos() - pressAt_).manhattanLength() <= 3) {
        range_->show(pressStartS_, pressEndS_);
        emit clickedAt(timeAt(event->pos().x()));
    } else if (drag == Drag::Zoom) {
        rubberBand_->hide();
        const int x0 = std::min(pressAt_.x(), event->pos().x()),
                  x1 = std::max(pressAt_.x(), event->pos().x());
        if (x1 - x0 >= 4) range_->show(timeAt(x0), timeAt(x1));
    } else if (drag == Drag::Exclude) {
        // Ctrl+drag: exclude the stretch; Ctrl+click in an excluded stretch: take it back.
        rubberBand_->hide();
        const int x0 = std::min(pressAt_.x(), event->pos().x()),
                  x1 = std::max(pressAt_.x(), event->pos().x());
        if (x1 - x0 >= 4)
            session_->addExclusion(timeAt(x0), timeAt(x1));
        else
            session_->removeExclusionAt(timeAt(event->pos().x()));
    }
}

void TimeChartView::mouseDoubleClickEvent(QMouseEvent*) {
    if (!previewing_) range_->reset();
}

}  // namespace accelcal::ui
