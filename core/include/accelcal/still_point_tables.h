// SPDX-License-Identifier: GPL-3.0-or-later
// A recording's still windows as a table, for others to pool or re-fit (as GGIR's
// spheredata and biobank's stationary points allow), and the still windows of several
// recordings of one device fitted together: a device calibrated from several short
// recordings, none of which covers the sphere alone.
#pragma once

#include <string>
#include <vector>

#include "accelcal/file_calibration.h"

namespace accelcal {

/// Columns: recording, serial, recording_hours (its complete hours), start_s (seconds
/// on the file's clock; UTC when the file gives zones), start_time (the same as
/// ISO-8601), mean_x_g, mean_y_g, mean_z_g, sd_x_g, sd_y_g, sd_z_g, temperature_c
/// (empty without), used (1 when the fit took it; 0 for a window still by the
/// thresholds but left out: excluded, repeated, past GGIR's whole hours).
std::string stillPointTableCsv(const FileCalibration& calibration);

/// One recording's table as read back: the rows it used.
struct StillPointTable {
    std::string path;
    std::string recording, serial;
    double recordingHours = 0;
    StillPoints points;  // the used rows (temperatures only when every used row has one)
};
/// Throws Error naming the file and line when it is not such a table.
StillPointTable readStillPointTable(const std::string& path);

/// The still points of this recording and of the tables together, for one fit: a table
/// of another serial than the recording's is an Error unless anyDevice; notes (the
/// pooling, a serial not checked, temperatures left out) go to findings.
StillPoints poolStillPoints(const StillPoints& own, const std::string& ownSerial,
                            const std::vector<StillPointTable>& tables, bool anyDevice,
                            std::vector<Finding>& findings);

}  // namespace accelcal
