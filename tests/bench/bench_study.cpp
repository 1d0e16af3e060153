// SPDX-License-Identifier: GPL-3.0-or-later
// Benchmark of the study view on a results folder of 10,000 results: reading the folder
// (against only reading its bytes, in the same run), on one thread and on all, then the
// window: open -> table painted, each filter, a sort and a scroll to the end, repainted.
// Prints figures; asserts nothing about time.
//
// Calibrating 10,000 recordings would take hours, so four simulated recordings are
// calibrated for real and their results written again under 10,000 names, serials and
// errors (what the table shows varies; what the reader parses is a real result).
//
//   accelcal-bench-study [--quick] [--work DIR]     (QT_QPA_PLATFORM=offscreen works)
#include <QApplication>
#include <QComboBox>
#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QLineEdit>
#include <QScrollBar>
#include <QTableView>

#include <nlohmann/json.hpp>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "accelcal/input_identity.h"
#include "accelcal/output_file.h"
#include "accelcal/pipeline.h"
#include "accelcal/result_json.h"
#include "accelcal/simulate.h"
#include "accelcal/study.h"
#include "gui_bench.h"
#include "study_filter.h"
#include "study_model.h"
#include "study_window.h"
#include "time_chart_view.h"

using namespace accelcal;
using namespace accelcal::ui;

namespace {

// Four real results (three calibrated, one too short), each a JSON text.
std::vector<nlohmann::json> realResults(const QString& work) {
    std::vector<nlohmann::json> results;
    for (int k = 0; k < 4; ++k) {
        SimulationOptions o;
        o.days = k == 3 ? 0.01 : 1;
        o.rateHz = 10;
        o.seed = static_cast<std::uint64_t>(k + 1);
        const std::string recording = QDir(work).filePath(QString("p%1.csv").arg(k)).toStdString();
        writeSimulatedCsv(o, recording);
        ResultWriteOptions write;
        write.input = identifyInput(recording);
        results.push_back(nlohmann::json::parse(resultToJson(calibrateFile(recording, {}), write)));
    }
    return results;
}

std::string makeStudy(const QString& work, int n) {
    const std::string folder = QDir(work).filePath(QString("study-%1").arg(n)).toStdString();
    if (QDir(QString::fromStdString(folder)).exists() &&
        static_cast<int>(resultFilesIn(folder).size()) == n)
        return folder;
    QDir().mkpath(QString::fromStdString(folder));
    const std::vector<nlohmann::json> real = realResults(work);
    for (int i = 0; i < n; ++i) {
        nlohmann::json j = real[static_cast<std::size_t>(i % 4)];
        const std::string name = "P" + std::to_string(10000 + i) + ".cwa";
        j["file"] = name;
        j["input"]["path"] = "/data/study/" + name;
        j["serial"] = std::to_string(3000 + i % 300);  // 300 devices
        j["error_before_mg"] = j["error_before_mg"].get<double>() * (0.5 + (i % 97) / 97.0);
        std::ofstream(folder + "/" + name + ".00000000" + kResultSuffix) << j.dump(2) << "\n";
    }
    return folder;
}

template <typename F>
double ms(F f) {
    QElapsedTimer t;
    t.start();
    f();
    return t.nsecsElapsed() / 1e6;
}

}  // namespace

int main(int argc, char** argv) {
    useRecordingClock();
    QApplication app(argc, argv);
    QCoreApplication::setOrganizationName("accelcal-bench");
    const auto [quick, work] = bench::guiBenchArgs(app);
    const int n = quick ? 200 : 10000;
    const std::string folder = makeStudy(work, n);
    std::printf("accelcal study benchmark%s: %d results in %s, platform %s\n",
                quick ? " (quick)" : "", n, folder.c_str(), qPrintable(app.platformName()));

    // Reading the folder, against reading its bytes only (page cache warm for both).
    std::size_t bytes = 0;
    const double bytesMs = ms([&] {
        for (const std::string& p : resultFilesIn(folder)) {
            std::ifstream in(p, std::ios::binary);
            std::stringstream s;
            s << in.rdbuf();
            bytes += s.str().size();
        }
    });
    std::size_t rows = 0;
    const double oneMs = ms([&] { rows = readStudy(folder, {}, 1).entries.size(); });
    const double allMs = ms([&] { readStudy(folder); });
    std::printf("reading the bytes only: %.0f ms (%.0f MB)\n", bytesMs, bytes / 1e6);
    std::printf("readStudy, 1 thread: %.0f ms (%zu rows; %.1fx the bytes' time)\n", oneMs, rows,
                oneMs / bytesMs);
    std::printf("readStudy, all cores: %.0f ms (%.2fx one thread's time)\n", allMs, allMs / oneMs);

    const double rssBefore = bench::residentMb();
    StudyWindow window;
    window.show();
    app.processEvents();
    bool loaded = false;
    QObject::connect(&window, &StudyWindow::loaded, [&] { loaded = true; });
    QElapsedTimer open;
    open.start();
    window.openFolder(QString::fromStdString(folder));
    while (!loaded)
        app.processEvents(QEventLoop::WaitForMoreEvents, 20);
    (void)window.grab();
    std::printf("open -> %d rows in the table, painted: %.0f ms (resident %.0f MB, %.0f before)\n",
                window.model()->rowCount(), open.nsecsElapsed() / 1e6, bench::residentMb(),
                rssBefore);

    const auto repainted = [&](auto change) {
        return ms([&] {
            change();
            app.processEvents();
            (void)window.table()->viewport()->grab();
        });
    };
    // Each change, then the rows it left (timed first: arguments have no order).
    const auto filtered = [&](const char* what, auto change) {
        const double t = repainted(change);
        std::printf("filter %s -> repainted: %.1f ms (%d rows)\n", what, t,
                    window.filter()->rowCount());
    };
    filtered("'refused or not calibrated'", [&] { window.showBox()->setCurrentIndex(2); });
    window.showBox()->setCurrentIndex(0);
    filtered("one serial", [&] { window.serialBox()->setCurrentIndex(7); });
    window.serialBox()->setCurrentIndex(0);
    filtered("a name typed ('P1234')", [&] { window.nameBox()->setText("P1234"); });
    window.nameBox()->clear();
    std::printf("sort by error before -> repainted: %.1f ms\n", repainted([&] {
                    window.table()->sortByColumn(StudyModel::ErrorBefore, Qt::DescendingOrder);
                }));
    std::printf("scroll to the end -> repainted: %.1f ms\n", repainted([&] {
                    QScrollBar* bar = window.table()->verticalScrollBar();
                    bar->setValue(bar->maximum());
                }));
    return 0;
}
