// SPDX-License-Identifier: GPL-3.0-or-later
// The report plugin's contract. accelcal-cli draws reports with Qt and VTK, but links
// neither: it loads this plugin (dlopen) only when --report is asked, so a cluster node
// installs the command line (package accelcal-cli) without a desktop stack, and the
// plugin comes with the desktop application (package accelcal). Both sides share
// libaccelcal, so the result and the errors cross as the C++ types they are.
#pragma once

#include <cstddef>
#include <string>

#include "accelcal/file_calibration.h"

namespace accelcal::report_plugin {

/// The plugin's file, and its folder relative to the folder of accelcal-cli (the same in
/// the build tree and installed: bin/ and lib/accelcal/).
inline constexpr const char* kFileName = "accelcal-report.so";
inline constexpr const char* kFolderFromProgram = "../lib/accelcal";
/// The symbol accelcal-cli looks up: a function returning the Api.
inline constexpr const char* kEntryPoint = "accelcal_report_plugin";

struct Api {
    /// What the plugin was built with: a plugin of another build is refused, since
    /// FileCalibration must be the same type on both sides.
    const char* version;
    std::size_t fileCalibrationBytes;
    /// Starts Qt on the offscreen platform. From the main thread, before any write.
    void (*start)();
    /// Draws the report of a calibration and writes it to path as PNG, atomically.
    /// Throws accelcal::Error naming path. Any thread (the drawing is serialised).
    void (*write)(const FileCalibration& calibration, const std::string& path);
    /// Ends Qt. From the main thread, after the last write.
    void (*stop)();
};

using EntryPoint = const Api* (*)();

}  // namespace accelcal::report_plugin
