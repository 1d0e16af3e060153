// SPDX-License-Identifier: GPL-3.0-or-later
// --report: loads the report plugin (report_plugin.h) and starts it, or says plainly
// why it cannot (not installed, another build).
#pragma once

#include <string>

#include "report_plugin.h"

namespace accelcal::cli {

class ReportWriter {
public:
    /// Loads the plugin from ACCELCAL_REPORT_PLUGIN when set, else from beside this
    /// program (report_plugin::kFolderFromProgram). Throws Error saying what is missing.
    ReportWriter();
    ~ReportWriter();
    ReportWriter(const ReportWriter&) = delete;
    ReportWriter& operator=(const ReportWriter&) = delete;

    /// Draws and writes one report; throws Error naming path. Any thread.
    void write(const FileCalibration& calibration, const std::string& path) const;
    const std::string& path() const { return path_; }

private:
    std::string path_;
    const report_plugin::Api* api_ = nullptr;
};

}  // namespace accelcal::cli
