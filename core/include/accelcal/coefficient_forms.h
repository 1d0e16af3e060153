// SPDX-License-Identifier: GPL-3.0-or-later
// The coefficients in the other tools' own forms, both ways (docs/coefficients.md):
//   omconvert  -calibration "Sx,Sy,Sz,Ox,Oy,Oz,Tx,Ty,Tz,Tref"  (centred, omconvert's
//              AX3 temperature scale: T_omconvert = 0.512 T + 5.1)
//   biobank    --calOffset Ix Iy Iz --calSlope Sx Sy Sz --calTemp Tx Ty Tz  (intercept
//              form, uncentred T, three numbers an option)
//   actipy     info keys CalibxIntercept, CalibxSlope, CalibxSlopeT, ... (intercept form)
#pragma once

#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "accelcal/coefficients.h"

namespace accelcal {

/// omconvert reads AX3 temperatures as (raw · 150 − 20500) / 1000 °C, accelcal as
/// raw · 75/256 − 50: T_omconvert = kOmconvertTemperatureGain · T + kOmconvertTemperatureShiftC.
inline constexpr double kOmconvertTemperatureGain = 0.512;
inline constexpr double kOmconvertTemperatureShiftC = 5.1;

/// The ten numbers of omconvert's -calibration, temperature terms in its scale.
std::string toOmconvertCalibration(const Coefficients& c);
/// Ten numbers separated by commas, spaces or semicolons, optionally after
/// "-calibration" and in quotes; nullopt when text is not that.
std::optional<Coefficients> fromOmconvertCalibration(const std::string& text);

/// biobank's accProcess options: "--calOffset a b c --calSlope a b c --calTemp a b c".
std::string toBiobankArguments(const Coefficients& c);
/// Those options in any order (missing ones at their defaults 0, 1, 0); nullopt when
/// text has no --calOffset/--calSlope/--calTemp or a value is not a number.
std::optional<Coefficients> fromBiobankArguments(const std::string& text);

/// biobank's files.csv, which its accWriteCmds turns into a command per file: the
/// header "fileName,calOffset,calSlope,calTemp" (no meanTemp: current biobank fits
/// again when given one) and a row, three space-separated numbers a cell.
std::string biobankFilesCsvHeader();
std::string biobankFilesCsvRow(const std::string& fileName, const Coefficients& c);

/// actipy's calibration info keys (CalibxIntercept ... CalibzSlopeT).
nlohmann::ordered_json toActipyInfo(const Coefficients& c);
/// Those keys of a JSON object; nullopt when it has no CalibxIntercept.
std::optional<Coefficients> fromActipyInfo(const nlohmann::json& info);

/// The intercept form back in accelcal's: offset = intercept / slope with Tref = 0 when
/// there are temperature terms (any Tref describes the same line; the form has none).
Coefficients fromInterceptForm(const InterceptForm& f);

}  // namespace accelcal
