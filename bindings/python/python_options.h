// SPDX-License-Identifier: GPL-3.0-or-later
// Python's keyword arguments as accelcal's options. The names are the command line's
// with '_' for '-' (accept_mg=8 is --accept-mg 8), and a flag is a bool named for what
// it turns on (temperature=False is --no-temperature); ranges and the rules between
// options are the option table's (option_table.h), checked by validate().
#pragma once

#include <pybind11/pybind11.h>

#include <string>
#include <string_view>
#include <vector>

#include "accelcal/file_calibration.h"

namespace accelcal::python {

/// An option's keyword: its command-line name with '_' for '-' ("accept-mg": accept_mg).
std::string pythonName(std::string_view optionName);
/// The names read() takes (the CSV and .gt3x options).
const std::vector<std::string>& readOptionNames();
/// The names calibrate() takes: readOptionNames() and the still-window, fit and
/// acceptance options.
const std::vector<std::string>& calibrateOptionNames();

/// Throws Error (where: "options") for a name not in readOptionNames() or a bad value.
ReadOptions readOptionsFrom(const pybind11::dict& kwargs);
/// Throws Error for a name not in calibrateOptionNames() or options validate() refuses.
PipelineOptions pipelineOptionsFrom(const pybind11::dict& kwargs);

}  // namespace accelcal::python
