// SPDX-License-Identifier: GPL-3.0-or-later
// The common part of the time-aligned plots: a chart whose x axis is the shared
// ViewRange (date-time on the recording's clock), with wheel zoom around the cursor,
// drag to pan, Shift+drag (or right-drag) to zoom to a stretch, Ctrl+drag to exclude a
// stretch (Ctrl+click takes it back), double-click to reset; the still windows shaded
// under the traces, gaps and excluded stretches drawn over them.
//
// The plot area is placed, not laid out: the same left and right edges in every time
// plot whatever its value axis' labels, so the plots line up, and nothing feeds back
// (a layout that moves margins to fit labels that move with the layout never settles).
#pragma once

#include <QChartView>
#include <QDateTimeAxis>

#include <vector>

#include "session.h"
#include "view_range.h"

class QRubberBand;

namespace accelcal::ui {

class StillShading;

class TimeChartView : public QChartView {
    Q_OBJECT
public:
    TimeChartView(Session* session, ViewRange* range, QWidget* parent = nullptr);

    QDateTimeAxis* timeAxis() const { return timeAxis_; }
    /// Time (s) at a viewport x, and back.
    double timeAt(qreal x) const;
    qreal xAt(double timeS) const;
    QRectF plotArea() const;
    const StillShading* shading() const { return shading_; }
    const class OverlayBands* gapBands() const { return gaps_; }
    const class OverlayBands* exclusionBands() const { return exclusions_; }

    /// Room outside the plot area, in pixels: the value axis' title and labels on the
    /// left, the time labels below.
    static int leftRoomPx();
    static constexpr int kRightRoomPx = 14, kBottomRoomPx = 30;

signals:
    /// A click (no drag) at this time.
    void clickedAt(double timeS);

protected:
    /// Rebuilds the series for the visible range (called on zoom, pan, resize, data).
    virtual void refresh() = 0;
    /// Lets a subclass take a press (a draggable line); true when taken.
    virtual bool pressContent(QMouseEvent*) { return false; }
    virtual bool moveContent(QMouseEvent*) { return false; }
    virtual bool releaseContent(QMouseEvent*) { return false; }
    /// Whether to shade the still windows.
    void setShadingVisible(bool visible);
    /// Shows a recording still being read, over [startS, endS) of its clock, instead of
    /// the range. The overlays, which belong to the recording open before (if any), are
    /// hidden, and the mouse's zoom, pan and exclusion are off until endPreview().
    void showPreviewSpan(double startS, double endS);
    void endPreview();
    bool previewing() const { return previewing_; }
    /// Room above the plot area (a legend); the plot area follows.
    void setTopRoomPx(int px);
    void placePlotArea();
    /// Keeps the chart's own items (series, axes, grid) as pixmaps, so that repainting the
    /// shading when the threshold moves does not redraw thousands of line segments.
    void cacheChartItems();

    void wheelEvent(QWheelEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void mouseDoubleClickEvent(QMouseEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

    Session* session_;
    ViewRange* range_;

private:
    void applyRange();
    void setAxisSpan(double startS, double endS);

    QDateTimeAxis* timeAxis_;
    StillShading* shading_;
    class OverlayBands* gaps_;
    class OverlayBands* exclusions_;
    int topRoomPx_ = 8;
    QRubberBand* rubberBand_ = nullptr;
    enum class Drag { None, Pan, Zoom, Exclude, Content } drag_ = Drag::None;
    QPoint pressAt_;
    double pressStartS_ = 0, pressEndS_ = 0;
    qreal refreshedWidth_ = -1;  // plot width the series were last built for
    bool refreshPending_ = false;
    bool shadingVisible_ = true;
    bool previewing_ = false;
};

/// Shows sample times (naive seconds on the recording's clock) with their own digits:
/// the process displays times as UTC, which is what the recordings' clocks are read as.
void useRecordingClock();

}  // namespace accelcal::ui
