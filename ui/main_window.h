// SPDX-License-Identifier: GPL-3.0-or-later
// The main window: open a recording (menu, dialog, drag and drop, recent files, command
// line), look at it against time, and set the stillness threshold by eye with live
// counters. Settings are remembered between sessions.
#pragma once

#include <QMainWindow>
#include <QMessageBox>
#include <QPointer>

#include "accelcal/file_calibration.h"

class QDoubleSpinBox;
class QLabel;
class QMenu;
class QProgressBar;
class QPushButton;
class QAction;
class QComboBox;

namespace accelcal::ui {

class CoveragePanel;
class MetadataPanel;
class ResultsPanel;
class SphereView;
class SdHistogram;
class SdPlot;
class Session;
class StudyWindow;
class TimePlot;
class ViewRange;

class MainWindow : public QMainWindow {
    Q_OBJECT
public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    Session* session() const { return session_; }
    ViewRange* viewRange() const { return range_; }
    TimePlot* timePlot() const { return timePlot_; }
    SdPlot* sdPlot() const { return sdPlot_; }
    SdHistogram* histogram() const { return histogram_; }
    CoveragePanel* coverage() const { return coverage_; }
    MetadataPanel* metadata() const { return metadata_; }
    SphereView* sphere() const { return sphere_; }
    class ResidualPlot* residuals() const {
        return residuals_;
    }
    ResultsPanel* results() const { return results_; }
    /// The study view, made on first use.
    StudyWindow* studyWindow();
    QComboBox* methodBox() const { return method_; }
    QDoubleSpinBox* thresholdBox() const { return threshold_; }
    QDoubleSpinBox* windowBox() const { return window_; }
    QDoubleSpinBox* guardBox() const { return guard_; }
    QProgressBar* progressBar() const { return progress_; }
    QPushButton* cancelButton() const { return cancel_; }
    /// The error shown for the last failed open, while it is on screen.
    QMessageBox* errorBox() const { return errorBox_; }

public slots:
    void open(const QString& path);
    /// Asks how to read a CSV (columns, units, rate, delimiter; remembered for its
    /// file-name pattern), then reads it. problem: why reading it automatically failed.
    void openCsvWithOptions(const QString& path, const QString& problem);
    void openCsvDialog();
    void openDialog();
    void loadCoefficientsDialog();
    /// Coefficients from a folder of results: this device's, nearest in time.
    void loadDeviceCoefficientsDialog();
    /// Opens the study view on a results folder (read in the background).
    void openStudy(const QString& folder);
    void openStudyDialog();
    /// Opens a study row's recording with the options its result (at resultPath) was
    /// made with; Save to study then writes that result.
    void openStudyRow(const QString& recordingPath, const QString& resultPath,
                      const accelcal::PipelineOptions& made);
    /// Writes the calibration as it stands into the study, in place of the result of the
    /// row it was opened from (the earlier one kept in the study's history, with the
    /// reason); false (and an error shown) when it cannot: no row, a stale or unfitted
    /// calibration, an empty reason.
    bool saveToStudy(const QString& reason);
    void saveToStudyDialog();
    /// The study result the recording shown was opened from ("" when none).
    const QString& studyResult() const { return studyResult_; }
    void saveCoefficientsDialog();
    /// Writes the coefficients: accelcal JSON for .json, GGIR's backup.cal.coef CSV otherwise.
    bool saveCoefficients(const QString& path);
    void exportCorrectedDialog();
    /// Starts writing the corrected recording to path (in the background, with progress).
    void exportCorrected(const QString& path);
    void exportReportDialog();
    void saveExclusionsDialog();
    void loadExclusionsDialog();
    /// The excluded stretches as the list accelcal-cli takes (--exclude); false on error.
    bool saveExclusions(const QString& path);
    bool loadExclusions(const QString& path);
    /// Writes the one-page report as PNG; false (and an error shown) when it cannot. A
    /// report shows one state: a calibration made with other settings than those shown
    /// (stale) is refused, never written beside them.
    bool exportReport(const QString& path);
    /// Calibrates with the settings shown, then writes the report (the choice offered
    /// when the calibration is stale).
    void calibrateThenExportReport(const QString& path);

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    void buildActions();
    void buildLayout();
    void restoreSettings();
    void saveSettings() const;
    void addRecent(const QString& path);
    void rebuildRecentMenu();
    void recordingChanged();
    void showError(const QString& path, const QString& message);

    Session* session_;
    ViewRange* range_;
    TimePlot* timePlot_;
    SdPlot* sdPlot_;
    SdHistogram* histogram_;
    CoveragePanel* coverage_;
    MetadataPanel* metadata_;
    SphereView* sphere_;
    class ResidualPlot* residuals_;
    ResultsPanel* results_;
    QComboBox* method_;
    QDoubleSpinBox* threshold_;
    QDoubleSpinBox* window_;
    QDoubleSpinBox* guard_;
    QAction* magnitude_;
    QMenu* recentMenu_;
    QProgressBar* progress_;
    QPushButton* cancel_;
    QLabel* status_;
    QPointer<QMessageBox> errorBox_;
    StudyWindow* study_ = nullptr;
    QString studyResult_;                          // the row the recording came from
    std::pair<QString, QString> pendingStudyRow_;  // recording, result: while it reads
    QAction* saveToStudy_ = nullptr;
    QStringList recent_;
    QString lastFolder_;
};

}  // namespace accelcal::ui
