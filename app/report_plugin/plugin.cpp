// SPDX-License-Identifier: GPL-3.0-or-later
// The report plugin (report_plugin.h): the report library behind the plugin's contract,
// with the Qt application it needs.
#include <QGuiApplication>

#include <cstdio>
#include <memory>

#include "accelcal/version.h"
#include "report.h"
#include "report_plugin.h"

namespace {

std::unique_ptr<QGuiApplication> application;

void start() {
    static int argc = 1;
    static char name[] = "accelcal-cli";
    static char* argv[] = {name, nullptr};
    // The report is drawn offscreen: no screen, no X server on a cluster node.
    qputenv("QT_QPA_PLATFORM", "offscreen");
    // Qt's notes about the desktop (no XDG_RUNTIME_DIR on a cluster node...) are not the
    // user's business here; its errors still are.
    qInstallMessageHandler([](QtMsgType type, const QMessageLogContext&, const QString& message) {
        if (type == QtCriticalMsg || type == QtFatalMsg)
            std::fprintf(stderr, "accelcal-cli: Qt: %s\n", qPrintable(message));
    });
    if (!application) application = std::make_unique<QGuiApplication>(argc, argv);
}

void write(const accelcal::FileCalibration& calibration, const std::string& path) {
    accelcal::ui::writeReportPng(calibration, path);
}

void stop() {
    application.reset();
}

const accelcal::report_plugin::Api api{ACCELCAL_VERSION, sizeof(accelcal::FileCalibration), start,
                                       write, stop};

}  // namespace

extern "C" __attribute__((visibility("default"))) const accelcal::report_plugin::Api*
accelcal_report_plugin() {
    return &api;
}
