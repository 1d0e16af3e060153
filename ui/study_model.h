// SPDX-License-Identifier: GPL-3.0-or-later
// The study's table: one row per result of a results folder (study.h), a column per
// figure. Model/view, no widget per row, so 10,000 rows stay fluid. Each cell gives its
// text, a sort key (SortRole: numbers sort as numbers, unknown values last) and a
// tooltip that says what the number means.
#pragma once

#include <QAbstractTableModel>

#include <vector>

#include "accelcal/study.h"

namespace accelcal::ui {

class StudyModel : public QAbstractTableModel {
    Q_OBJECT
public:
    enum Column {
        Recording,
        Status,
        Reason,
        ErrorBefore,
        ErrorAfter,
        Uncertainty,
        StillHours,
        Device,
        Serial,
        Start,
        CoefficientsFrom,
        Sphere,
        Review,
        ColumnCount
    };
    enum Role { SortRole = Qt::UserRole + 1, EntryRole };

    explicit StudyModel(QObject* parent = nullptr);

    void setStudy(Study study);
    const Study& study() const { return study_; }
    const StudyEntry& entry(int row) const { return study_.entries[static_cast<std::size_t>(row)]; }
    /// The row of the result at this path, or -1.
    int rowOf(const std::string& resultPath) const;
    /// Replaces the row of entry.resultPath (a result saved again).
    void updateEntry(StudyEntry entry);
    /// The serials of the study's recordings, sorted, each once ("" left out).
    QStringList serials() const;

    int rowCount(const QModelIndex& parent = {}) const override;
    int columnCount(const QModelIndex& parent = {}) const override;
    QVariant data(const QModelIndex& index, int role) const override;
    QVariant headerData(int section, Qt::Orientation orientation, int role) const override;

private:
    Study study_;
};

/// The status a row shows: accepted (coefficients applied), refused (fitted or given but
/// not applied), or not calibrated (the gates stopped the fit).
enum class StudyStatus { Accepted, Refused, NotCalibrated };
StudyStatus studyStatus(const StudyEntry& entry);

}  // namespace accelcal::ui
