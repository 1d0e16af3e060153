// SPDX-License-Identifier: GPL-3.0-or-later
// The residual view: ||v|| - 1 of each still window, in mg, against its temperature or
// its time, before calibration (orange) and with the coefficients shown (blue). A
// temperature effect shows as a slope before that the fit should flatten; a drift as a
// trend over time; a posture whose points sit apart as a band of its own.
#pragma once

#include <QChartView>
#include <QScatterSeries>
#include <QValueAxis>

#include "session.h"

class QComboBox;

namespace accelcal::ui {

class ResidualPlot : public QWidget {
    Q_OBJECT
public:
    enum class Against { Temperature, Time };

    explicit ResidualPlot(Session* session, QWidget* parent = nullptr);
    void setAgainst(Against against);
    Against against() const { return against_; }
    /// Points drawn before and after (at most kMostPoints each: every k-th window).
    int pointCount(bool after) const;
    QChartView* chartView() const { return view_; }
    QString title() const;

    static constexpr int kMostPoints = 4000;

    /// Whether it is on screen: a dock's tab behind another keeps its widgets "visible",
    /// so the window tells (QDockWidget::visibilityChanged).
    bool onScreen() const { return onScreen_ && isVisible(); }

public slots:
    void rebuild();
    void setOnScreen(bool onScreen);

protected:
    void showEvent(QShowEvent* event) override;

private:
    // Rebuilt now when on screen, else when next shown: behind the sphere's tab, its
    // markers took most of a threshold drag's frame.
    void rebuildWhenShown();
    bool onScreen_ = true;
    bool stale_ = false;
    Session* session_;
    QChartView* view_;
    QComboBox* againstBox_;
    QScatterSeries* before_;
    QScatterSeries* after_;
    QValueAxis* xAxis_;
    QValueAxis* yAxis_;
    Against against_ = Against::Temperature;
};

}  // namespace accelcal::ui
