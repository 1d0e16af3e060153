// SPDX-License-Identifier: GPL-3.0-or-later
// Stretches a person excludes by hand: not worn, on a shaker, in transport. Windows
// that touch one never count as still, nor as data for the gates. The desktop
// application draws them on the time plot and saves them; the command line takes the
// same list (`accelcal-cli calibrate --exclude FILE`).
//
// The file: one stretch a line, "start,end[,reason]", times as ISO-8601 on the
// recording's clock ("2026-01-05 22:10:00") or Unix seconds; '#' starts a comment;
// a first line "start,end,reason" is a header.
#pragma once

#include <string>
#include <vector>

namespace accelcal {

struct Exclusion {
    double startS = 0, endS = 0;  // on the recording's clock, start < end
    std::string reason;           // free text, "" when none

    bool operator==(const Exclusion&) const = default;
};

/// Whether [startS, endS) touches any of the stretches.
bool touchesExclusion(const std::vector<Exclusion>& exclusions, double startS, double endS);

/// Reads a list; throws Error naming the file and the line for a line it cannot read.
std::vector<Exclusion> readExclusions(const std::string& path);
/// The list as text, times as ISO-8601 with milliseconds.
std::string exclusionsText(const std::vector<Exclusion>& exclusions);

}  // namespace accelcal
