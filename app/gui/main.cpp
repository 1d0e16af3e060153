// SPDX-License-Identifier: GPL-3.0-or-later
// accelcal: the desktop application. Argument parsing only; the window is ui/.
#include <QApplication>
#include <QCommandLineParser>
#include <QFileInfo>
#include <QIcon>

#include <cstdio>
#include <cstring>

#include "accelcal/formats.h"
#include "accelcal/version.h"
#include "main_window.h"
#include "time_chart_view.h"

namespace {

// --help and --version answer without a screen; anything else needs one.
bool onlyAsksForText(int argc, char** argv) {
    for (int i = 1; i < argc; ++i)
        for (const char* option : {"--help", "-h", "--help-all", "--version", "-v"})
            if (std::strcmp(argv[i], option) == 0) return true;
    return false;
}

}  // namespace

int main(int argc, char** argv) {
    const bool screen = qEnvironmentVariableIsSet("DISPLAY") ||
                        qEnvironmentVariableIsSet("WAYLAND_DISPLAY") ||
                        qEnvironmentVariableIsSet("QT_QPA_PLATFORM");
    if (onlyAsksForText(argc, argv) && !screen)
        qputenv("QT_QPA_PLATFORM", "offscreen");
    else if (!screen) {
        std::fprintf(
            stderr,
            "accelcal: no display (DISPLAY is not set). On a machine without a screen, use "
            "accelcal-cli (accelcal-cli calibrate --help).\n");
        return 1;
    }
    accelcal::ui::useRecordingClock();  // times on the recording's own clock
    QApplication app(argc, argv);
    QApplication::setApplicationName("accelcal");
    QApplication::setOrganizationName("accelcal");
    QApplication::setApplicationVersion(ACCELCAL_VERSION);
    QApplication::setDesktopFileName("org.accelcal.accelcal");
    QApplication::setWindowIcon(QIcon::fromTheme("accelcal", QIcon(":/accelcal.png")));
    QCommandLineParser parser;
    parser.setApplicationDescription(
        "Auto-calibration of accelerometer recordings: open a recording, set the stillness "
        "threshold by eye, calibrate, export.");
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument(
        "file",
        QString::fromStdString("a recording to open (" + accelcal::formatDescriptions() +
                               "), or a results folder of accelcal-cli calibrate --out to "
                               "review as a study"),
        "[file|folder]");
    parser.process(app);
    accelcal::ui::MainWindow window;  // sized as it was left, or to fit the screen
    window.show();
    if (!parser.positionalArguments().isEmpty()) {
        const QString path = parser.positionalArguments().first();
        if (QFileInfo(path).isDir())
            window.openStudy(path);
        else
            window.open(path);
    }
    return app.exec();
}
