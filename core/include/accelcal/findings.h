// SPDX-License-Identifier: GPL-3.0-or-later
// What the gates, the fit and the QC found, as codes with sentences (as Ceres gives a
// termination type and a message): programs and tests compare the codes, people read
// the sentences. The codes below are a stable interface, documented in docs/method.md
// ("Findings"); a new one is added at the end of kAllFindingCodes and in that table.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace accelcal {

enum class FindingKind {
    Verdict,  // the first finding: what happened to the calibration
    Refusal,  // a reason it is not applied
    Warning,  // does not refuse, but worth knowing
    Note,     // how it was done (temperature left out, terms dropped...)
};

const char* findingKindName(FindingKind kind);  // "verdict", "refusal", "warning", "note"

struct Finding {
    std::string code;  // one of kAllFindingCodes
    FindingKind kind = FindingKind::Note;
    std::string sentence;

    bool operator==(const Finding&) const = default;
};

namespace finding {
// Verdicts.
inline constexpr std::string_view kCalibrated = "calibrated";         // fitted and applied
inline constexpr std::string_view kRefused = "refused";               // fitted, not applied
inline constexpr std::string_view kNotCalibrated = "not_calibrated";  // the gates stopped the fit
inline constexpr std::string_view kGivenApplied = "given_applied";    // given coefficients applied
inline constexpr std::string_view kGivenRefused =
    "given_refused";  // given coefficients not applied
inline constexpr std::string_view kRejectedByUser = "rejected_by_user";  // the GUI's Reject
inline constexpr std::string_view kNotFittedYet = "not_fitted_yet";      // the GUI before Calibrate
// Gates.
inline constexpr std::string_view kTooShort = "too_short";
inline constexpr std::string_view kTooFewStillWindows = "too_few_still_windows";
inline constexpr std::string_view kSphereNotCovered = "sphere_not_covered";
inline constexpr std::string_view kFewStillWindows = "few_still_windows";  // a warning
// Identifiability.
inline constexpr std::string_view kTooFewOrientations = "too_few_orientations";
inline constexpr std::string_view kOrientationsOnAPlane = "orientations_on_a_plane";
inline constexpr std::string_view kOrientationsOnALine = "orientations_on_a_line";
inline constexpr std::string_view kUndetermined = "undetermined";
inline constexpr std::string_view kUncertaintyTooHigh = "uncertainty_too_high";
inline constexpr std::string_view kUncertaintyUnknown = "uncertainty_unknown";  // given, a warning
// Acceptance.
inline constexpr std::string_view kNotFinite = "not_finite";
inline constexpr std::string_view kErrorIncreased = "error_increased";
inline constexpr std::string_view kErrorTooHigh = "error_too_high";
inline constexpr std::string_view kScaleImplausible = "scale_implausible";
inline constexpr std::string_view kOffsetImplausible = "offset_implausible";
inline constexpr std::string_view kTemperatureSlopeImplausible = "temperature_slope_implausible";
inline constexpr std::string_view kGivenWorse = "given_worse";
inline constexpr std::string_view kGivenUnchecked =
    "given_unchecked";  // a warning: no still windows
// Temperature.
inline constexpr std::string_view kTemperatureOff = "temperature_off";
inline constexpr std::string_view kTemperatureConstant = "temperature_constant";
inline constexpr std::string_view kTemperatureImplausible = "temperature_implausible";
inline constexpr std::string_view kTemperatureMissing = "temperature_missing";
inline constexpr std::string_view kTemperatureTermsDropped = "temperature_terms_dropped";
// The device given coefficients are of.
inline constexpr std::string_view kOtherDevice = "other_device";  // a refusal
inline constexpr std::string_view kOtherDeviceAllowed =
    "other_device_allowed";  // --any-device: a warning
inline constexpr std::string_view kDeviceNotChecked =
    "device_not_checked";  // a serial unknown: a warning
inline constexpr std::string_view kFromSameDevice = "from_same_device";  // chosen by serial: a note
inline constexpr std::string_view kPooled = "pooled";  // other recordings' still windows: a note
}  // namespace finding

/// Every code there is, in the order of the table in docs/method.md.
inline constexpr std::string_view kAllFindingCodes[] = {
    finding::kCalibrated,
    finding::kRefused,
    finding::kNotCalibrated,
    finding::kGivenApplied,
    finding::kGivenRefused,
    finding::kRejectedByUser,
    finding::kNotFittedYet,
    finding::kTooShort,
    finding::kTooFewStillWindows,
    finding::kSphereNotCovered,
    finding::kFewStillWindows,
    finding::kTooFewOrientations,
    finding::kOrientationsOnAPlane,
    finding::kOrientationsOnALine,
    finding::kUndetermined,
    finding::kUncertaintyTooHigh,
    finding::kUncertaintyUnknown,
    finding::kNotFinite,
    finding::kErrorIncreased,
    finding::kErrorTooHigh,
    finding::kScaleImplausible,
    finding::kOffsetImplausible,
    finding::kTemperatureSlopeImplausible,
    finding::kGivenWorse,
    finding::kGivenUnchecked,
    finding::kTemperatureOff,
    finding::kTemperatureConstant,
    finding::kTemperatureImplausible,
    finding::kTemperatureMissing,
    finding::kTemperatureTermsDropped,
    finding::kOtherDevice,
    finding::kOtherDeviceAllowed,
    finding::kDeviceNotChecked,
    finding::kFromSameDevice,
    finding::kPooled,
};

/// A finding whose sentence is formatted like printf.
Finding makeFinding(std::string_view code, FindingKind kind, const char* format, ...)
    __attribute__((format(printf, 3, 4)));

/// The sentences alone, in order (the JSON's "qc", the panel, the report).
std::vector<std::string> sentencesOf(const std::vector<Finding>& findings);
/// Whether a finding with this code is among them.
bool hasFinding(const std::vector<Finding>& findings, std::string_view code);

}  // namespace accelcal
