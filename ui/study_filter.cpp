// SPDX-License-Identifier: GPL-3.0-or-later
#include "study_filter.h"

#include <QFileInfo>

#include <cmath>

#include "study_model.h"

namespace accelcal::ui {

StudyFilter::StudyFilter(QObject* parent) : QSortFilterProxyModel(parent) {
    setSortRole(StudyModel::SortRole);
}

void StudyFilter::setShow(Show show) {
    if (show == show_) return;
    show_ = show;
    refilter();
}

void StudyFilter::setUncertaintyAboveMg(double mg) {
    if (mg == uncertaintyAboveMg_) return;
    uncertaintyAboveMg_ = mg;
    refilter();
}

void StudyFilter::setSerial(const QString& serial) {
    if (serial == serial_) return;
    serial_ = serial;
    refilter();
}

void StudyFilter::setNameContains(const QString& text) {
    if (text == name_) return;
    name_ = text;
    refilter();
}

void StudyFilter::refilter() {
    invalidateRowsFilter();
}

bool StudyFilter::filterAcceptsRow(int row, const QModelIndex&) const {
    const auto* model = static_cast<const StudyModel*>(sourceModel());
    const StudyEntry& e = model->entry(row);
    const StudyStatus status = studyStatus(e);
    if (show_ == Show::Accepted && status != StudyStatus::Accepted) return false;
    if (show_ == Show::NeedsALook && status == StudyStatus::Accepted) return false;
    // NaN (no figure) is never above; an undetermined fit's infinity always is.
    if (uncertaintyAboveMg_ > 0 && !(e.record.calibrationUncertaintyMg > uncertaintyAboveMg_))
        return false;
    if (!serial_.isEmpty() && QString::fromStdString(e.record.serial) != serial_) return false;
    if (!name_.isEmpty() && !QFileInfo(QString::fromStdString(e.recordingPath()))
                                 .fileName()
                                 .contains(name_, Qt::CaseInsensitive))
        return false;
    return true;
}

}  // namespace accelcal::ui
