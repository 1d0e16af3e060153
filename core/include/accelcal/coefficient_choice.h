// SPDX-License-Identifier: GPL-3.0-or-later
// Which given coefficients a recording gets, and whether they are of its device: the
// rescue for a short or failed recording is another recording of the *same* device
// (biobank's tools choose by serial the same way). One place for the CLI's
// --coefficients and the desktop's Load coefficients.
#pragma once

#include <string>

#include "accelcal/calibration.h"
#include "accelcal/coefficient_files.h"
#include "accelcal/recording.h"

namespace accelcal {

/// The recording the coefficients are for: its file, serial and time span.
struct CoefficientTarget {
    std::string path;
    std::string serial;  // "" when the file does not say
    double firstS = std::numeric_limits<double>::quiet_NaN();
    double lastS = std::numeric_limits<double>::quiet_NaN();
};

/// From one coefficient file (accelcal JSON, or the GGIR CSV row named after the
/// recording): its coefficients, with a refusal (other_device) when both serials are
/// known and differ, unless anyDevice (other_device_allowed, a warning, then); a
/// warning (device_not_checked) when either serial is unknown.
GivenCoefficients givenFromRecord(const CoefficientRecord& record, const CoefficientTarget& target,
                                  bool anyDevice);

/// The accepted result in folder, fitted on its own recording's data, of the target's
/// serial, nearest in time (the gap between the two recordings; then by file name).
/// Throws Error when the target gives no serial or the folder has no such result.
CoefficientRecord nearestOfSameDevice(const std::string& folder, const CoefficientTarget& target);

/// The coefficients given to the target from fileOrFolder: a coefficient file as
/// givenFromRecord reads it, or a folder of accelcal results as nearestOfSameDevice
/// chooses in it (noted from_same_device). Throws Error naming the file or folder.
GivenCoefficients givenCoefficientsFor(const std::string& fileOrFolder,
                                       const CoefficientTarget& target, bool anyDevice);

}  // namespace accelcal
