// SPDX-License-Identifier: GPL-3.0-or-later
// How to read a plain CSV the automatic detection cannot: which columns hold time, x, y,
// z and temperature, the units, the rate (for files without times) and the delimiter,
// with the first lines shown as the choices split them. What is chosen is remembered
// for the file-name pattern (digits as #: "P##_wrist.csv"), so a study's files open
// alike; the command line's --columns, --units, --rate and --delimiter say the same.
#pragma once

#include <QDialog>

#include "accelcal/readers.h"

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QTableWidget;

namespace accelcal::ui {

class CsvImportDialog : public QDialog {
    Q_OBJECT
public:
    /// problem: why the automatic reading failed ("" when asked for from the menu).
    CsvImportDialog(const QString& path, const ReadOptions& start, const QString& problem,
                    QWidget* parent = nullptr);
    ReadOptions options() const;
    /// The same choices as accelcal-cli options ("--columns time=1,x=2,... --units g").
    QString commandLine() const;

    /// The pattern a file's choices are remembered under, and what is remembered.
    static QString patternOf(const QString& path);
    static std::optional<ReadOptions> remembered(const QString& path);
    static void remember(const QString& path, const ReadOptions& options);

    // For tests: the widgets.
    QComboBox* columnBox(int which) const {
        return columns_[which];
    }  // 0 time, 1 x, 2 y, 3 z, 4 temperature
    QComboBox* unitsBox() const { return units_; }
    QComboBox* delimiterBox() const { return delimiter_; }
    QDoubleSpinBox* rateBox() const { return rate_; }
    QTableWidget* preview() const { return preview_; }

private:
    void refreshPreview();
    QString path_;
    QStringList lines_;  // the file's first lines
    QComboBox* columns_[5];
    QComboBox* units_;
    QComboBox* delimiter_;
    QDoubleSpinBox* rate_;
    QTableWidget* preview_;
    QLabel* command_;
};

}  // namespace accelcal::ui
