// SPDX-License-Identifier: GPL-3.0-or-later
// The study view (File > Open study): the results folder of a batch run as one table,
// read in the background with progress and Cancel; filters for the rows that need a
// person (refused, an uncertainty above N mg, one serial, a name); opening a row opens
// its recording in the main window with the options its result was made with.
#pragma once

#include <QPointer>
#include <QString>
#include <QWidget>

#include "accelcal/file_calibration.h"
#include "accelcal/study.h"
#include "background_task.h"

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QLineEdit;
class QProgressBar;
class QPushButton;
class QTableView;

namespace accelcal::ui {

class DevicePlot;
class StudyFilter;
class StudyModel;

class StudyWindow : public QWidget {
    Q_OBJECT
public:
    explicit StudyWindow(QWidget* parent = nullptr);
    ~StudyWindow() override;

    /// Reads the folder's results in the background (the table shown stays until done).
    void openFolder(const QString& folder);
    const QString& folder() const { return folder_; }
    bool loading() const { return task_.running(); }

    StudyModel* model() const { return model_; }
    StudyFilter* filter() const { return filter_; }
    QTableView* table() const { return table_; }
    QComboBox* showBox() const { return show_; }
    QDoubleSpinBox* uncertaintyBox() const { return uncertainty_; }
    QComboBox* serialBox() const { return serial_; }
    QLineEdit* nameBox() const { return name_; }
    QLabel* countLabel() const { return count_; }
    QPushButton* cancelButton() const { return cancel_; }
    /// Shown while the study's tables are behind its results (a person's change).
    QLabel* tablesNote() const { return tablesNote_; }
    QPushButton* rebuildButton() const { return rebuild_; }
    QCheckBox* acceptedOnlyBox() const { return acceptedOnly_; }

    QPushButton* deviceButton() const { return device_; }
    /// Shows the coefficients of all this serial's recordings against time.
    DevicePlot* showDevice(const QString& serial);
    DevicePlot* devicePlot() const;

    QPushButton* poolButton() const { return pool_; }
    /// Writes the study's one-page overview (study_overview.h) as PNG; false and
    /// problem() when it cannot.
    bool exportOverview(const QString& path);
    void exportOverviewDialog();
    /// Opens the recording of the table's row (a row of the filtered view).
    void openRow(int viewRow);
    /// Opens it to be fitted with the still windows of its device's other recordings in
    /// the study: their still-point tables (--still-points), made in the background
    /// from the recordings (and kept in the study) where missing; problem() when it has
    /// no other recording, or none can be read.
    void openPooled(int viewRow);
    /// Reads the result at this path again into its row (after it was saved).
    void reloadResult(const QString& resultPath);
    /// Rebuilds the study's summary, GGIR CSV and biobank files.csv from every result (as
    /// accelcal-cli summarize does), in the background; tablesRebuilt() when done.
    void rebuildTables();

signals:
    /// A row asks its recording to be opened as its result (at resultPath) was made.
    void openRequested(const QString& recordingPath, const QString& resultPath,
                       const accelcal::PipelineOptions& options);
    /// The folder has been read (or could not be: error says why, and the table stays).
    void loaded(bool ok, const QString& error);
    /// Something asked of the study cannot be done: why, and the file or folder concerned.
    void problem(const QString& path, const QString& message);
    /// The tables were written again (or could not be: error says why).
    void tablesRebuilt(bool ok, const QString& error);

private:
    void finishTask(bool ok, bool cancelled, const QString& error);
    bool refuseUnreadableOptions(const StudyEntry& entry);
    void updateCount();
    /// The study's tables: behind its results, and its GGIR CSV accepted-only.
    struct TablesNow {
        bool behind = false, acceptedOnly = false;
    };
    static TablesNow tablesNow(const Study& study, bool behind);
    void showTables(const TablesNow& tables);

    BackgroundTask task_;
    enum class Job { None, Load, Tables, Pool } job_ = Job::None;
    PipelineOptions pendingPool_;                 // the row's options, while its pool is made
    std::pair<QString, QString> pendingPoolRow_;  // its recording and result
    QString folder_, pendingFolder_;
    StudyModel* model_;
    StudyFilter* filter_;
    QTableView* table_;
    QComboBox* show_;
    QDoubleSpinBox* uncertainty_;
    QComboBox* serial_;
    QLineEdit* name_;
    QLabel* count_;
    QProgressBar* progress_;
    QPushButton* cancel_;
    QLabel* tablesNote_;
    QPushButton* rebuild_;
    QCheckBox* acceptedOnly_;
    QPushButton* device_;
    QPushButton* pool_;
    QPushButton* overview_;
    QPointer<DevicePlot> devicePlot_;
};

}  // namespace accelcal::ui
