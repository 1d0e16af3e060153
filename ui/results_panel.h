// SPDX-License-Identifier: GPL-3.0-or-later
// The fit, read off: coefficients per axis with their standard errors (robust), the
// reference temperature, the error before and after in mg, still windows, iterations,
// and the QC verdict in plain words, green or red; and, after a comparison, the three
// methods side by side.
#pragma once

#include <QWidget>

#include "accelcal/calibration.h"

class QLabel;
class QPushButton;
class QTableWidget;

namespace accelcal::ui {

class Session;

class ResultsPanel : public QWidget {
    Q_OBJECT
public:
    explicit ResultsPanel(Session* session, QWidget* parent = nullptr);
    QTableWidget* coefficients() const { return table_; }
    QTableWidget* comparison() const { return comparison_; }
    QString verdict() const;
    QString summary() const;
    QPushButton* rejectButton() const { return reject_; }

signals:
    void calibrateRequested();
    void compareRequested();
    void loadRequested();
    void saveRequested();

private:
    static QString verdictHtml(const CalibrationResult& result);
    void update();
    void fillComparison();
    Session* session_;
    QLabel* status_;
    QTableWidget* table_;
    QLabel* summary_;
    QLabel* verdict_;
    QPushButton* reject_;
    QTableWidget* comparison_;
};

}  // namespace accelcal::ui
