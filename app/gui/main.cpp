// accelcal: the desktop application. Argument parsing only; the window is ui/.
#include <QApplication>
#include <QCommandLineParser>

#include "accelcal/version.h"
#include "main_window.h"
#include "time_chart_view.h"

int main(int argc, char** argv) {
    accelcal::ui::useRecordingClock();    // times on the recording's own clock
    QApplication app(argc, argv);
    QApplication::setApplicationName("accelcal");
    QApplication::setOrganizationName("accelcal");
    QApplication::setApplicationVersion(ACCELCAL_VERSION);
    QCommandLineParser parser;
    parser.setApplicationDescription("Auto-calibration of accelerometer recordings: open a recording, set the stillness "
                                     "threshold by eye, calibrate.");
    parser.addHelpOption();
    parser.addVersionOption();
    parser.addPositionalArgument("file", "a recording to open (.cwa, .bin, .gt3x, ActiLife CSV, CSV)", "[file]");
    parser.process(app);
    accelcal::ui::MainWindow window;
    window.resize(1400, 900);
    window.show();
    if (!parser.positionalArguments().isEmpty()) window.open(parser.positionalArguments().first());
    return app.exec();
}
