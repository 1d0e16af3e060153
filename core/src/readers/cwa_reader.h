// SPDX-License-Identifier: GPL-3.0-or-later
// Axivity .cwa (AX3 packed and unpacked, AX6): a 1024-byte header and 512-byte data
// blocks with checksums, block timestamps with a fractional part, one temperature per
// block. docs/formats.md section 1.
#pragma once

#include <memory>
#include <string>

#include "accelcal/readers.h"

namespace accelcal::readers {

/// True when the first bytes are a .cwa header.
bool looksLikeCwa(std::string_view head);

std::unique_ptr<SampleReader> openCwa(const std::string& path, const ReadOptions& options);

}  // namespace accelcal::readers
