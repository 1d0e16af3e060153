// SPDX-License-Identifier: GPL-3.0-or-later
// Participant data in recording headers (a .gt3x's Subject Name, sex, height, mass; a
// GENEActiv's date of birth; an Axivity annotation): kept out of every file accelcal
// writes unless asked, so a shared results folder holds no personal data. Subject and
// study codes (pseudonyms the study needs to match files) are not personal here.
#pragma once

#include <map>
#include <string>

namespace accelcal {

/// True for a metadata key that holds participant data: name, sex, height, mass or
/// weight, age, date of birth, handedness or dominance, notes about the subject.
bool isPersonalMetadata(const std::string& key);

/// metadata without its personal fields (all of it when keepPersonal is true).
std::map<std::string, std::string> metadataToWrite(
    const std::map<std::string, std::string>& metadata, bool keepPersonal);

}  // namespace accelcal
