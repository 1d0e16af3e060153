// SPDX-License-Identifier: GPL-3.0-or-later
// Which of the study's rows are shown, and in what order: by status ("needs a look":
// refused or not calibrated), an uncertainty above so many mg, one device serial, and a
// text the recording's file name contains; sorted on the model's SortRole.
#pragma once

#include <QSortFilterProxyModel>

namespace accelcal::ui {

class StudyFilter : public QSortFilterProxyModel {
    Q_OBJECT
public:
    enum class Show { All, Accepted, NeedsALook };

    explicit StudyFilter(QObject* parent = nullptr);

    void setShow(Show show);
    /// Rows whose calibration uncertainty is above this (mg; an undetermined one is
    /// infinite, an unknown one never above); 0 shows every row.
    void setUncertaintyAboveMg(double mg);
    /// One serial only ("" : every serial).
    void setSerial(const QString& serial);
    /// Rows whose recording's file name contains this (any case; "" : every row).
    void setNameContains(const QString& text);

protected:
    bool filterAcceptsRow(int sourceRow, const QModelIndex& sourceParent) const override;

private:
    void refilter();

    Show show_ = Show::All;
    double uncertaintyAboveMg_ = 0;
    QString serial_;
    QString name_;
};

}  // namespace accelcal::ui
