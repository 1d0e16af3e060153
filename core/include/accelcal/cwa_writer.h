// SPDX-License-Identifier: GPL-3.0-or-later
// Axivity AX3 .cwa files written from a sample source, as docs/formats.md describes
// them: the 1024-byte header, then 512-byte blocks of 120 packed samples (or 80 int16),
// 1/256 g, ±8 g, each block with its time, temperature and checksum. `accelcal-cli
// simulate OUT.cwa` writes one; the tests and benchmarks write their .cwa cases with it.
#pragma once

#include <functional>
#include <string>

#include "accelcal/progress.h"
#include "accelcal/recording.h"

namespace accelcal {

struct CwaWriterOptions {
    bool packed = true;        // 120 samples of 10 bits and a shared exponent; else 80 int16
    double headerRateHz = 0;   // the rate the header claims (0: the source's nominal rate)
    unsigned deviceId = 4321;  // the header's device id: the serial the reader gives
    std::string annotation = "_sc=77&_p=left+wrist";  // the header's URL-encoded metadata
    /// Seconds added to block k's time (tests: a glitched block, a gap); none when empty.
    std::function<double(long block)> blockShiftS;
};

/// True for the rates a .cwa header can hold: 6.25 · 2^k Hz, 6.25 to 3200.
bool isCwaRate(double rateHz);

/// Writes the source's samples to path through an OutputFile (nothing at path until the
/// whole file is written). Throws Error naming path when the rate is not a .cwa rate
/// or the file cannot be written; Cancelled when progress asks.
void writeCwa(SampleReader& source, const std::string& path, const CwaWriterOptions& options = {},
              const Progress& progress = {});

}  // namespace accelcal
