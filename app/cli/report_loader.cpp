// SPDX-License-Identifier: GPL-3.0-or-later
#include "report_loader.h"

#include <dlfcn.h>

#include <cstdlib>
#include <filesystem>

#include "accelcal/error.h"
#include "accelcal/version.h"

namespace accelcal::cli {

namespace {

std::string pluginPath() {
    if (const char* given = std::getenv("ACCELCAL_REPORT_PLUGIN"); given && *given) return given;
    std::error_code ec;
    const std::filesystem::path program = std::filesystem::canonical("/proc/self/exe", ec);
    return (program.parent_path() / report_plugin::kFolderFromProgram / report_plugin::kFileName)
        .lexically_normal()
        .string();
}

}  // namespace

ReportWriter::ReportWriter() : path_(pluginPath()) {
    const std::string cannot =
        "--report needs the report plugin, which the desktop application's package (accelcal) "
        "installs; ";
    // The plugin stays loaded to the end: Qt and VTK do not unload cleanly.
    void* handle = dlopen(path_.c_str(), RTLD_NOW | RTLD_LOCAL | RTLD_NODELETE);
    if (!handle) throw Error(path_, "", cannot + "it cannot be loaded: " + dlerror());
    const auto entry =
        reinterpret_cast<report_plugin::EntryPoint>(dlsym(handle, report_plugin::kEntryPoint));
    if (!entry)
        throw Error(path_, "",
                    cannot + "this file is not it (no " + report_plugin::kEntryPoint + ")");
    const report_plugin::Api* api = entry();
    if (std::string(api->version) != ACCELCAL_VERSION ||
        api->fileCalibrationBytes != sizeof(FileCalibration))
        throw Error(path_, "",
                    cannot + "this one is of accelcal " + api->version +
                        ", not of this accelcal-cli (" + ACCELCAL_VERSION + ")");
    api->start();
    api_ = api;
}

ReportWriter::~ReportWriter() {
    api_->stop();
}

void ReportWriter::write(const FileCalibration& calibration, const std::string& path) const {
    api_->write(calibration, path);
}

}  // namespace accelcal::cli
