// SPDX-License-Identifier: GPL-3.0-or-later
// Writers of device formats, for tests and benchmarks only: they turn a sample source
// (the simulator) into an Axivity .cwa (AX3 packed), a GENEActiv .bin or an ActiGraph
// .gt3x (log.bin, ACTIVITY2), so that a recording with a known truth can go through
// each reader, and so that week-long files exist to measure decoding speed. They follow
// docs/formats.md; the readers are checked against real files independently of them.
#pragma once

#include <string>

#include "accelcal/recording.h"

namespace accelcal::test {

/// AX3 packed (120 samples a block) or unpacked (80, int16), 1/256 g, ±8 g. The rate
/// must be a .cwa rate code's (6.25 · 2^k Hz).
void writeCwa(SampleReader& source, const std::string& path, bool packed = true);

/// GENEActiv, 300 samples a page, gains 25600 and offsets 0 (so raw/256 g).
void writeGeneactivBin(SampleReader& source, const std::string& path);

/// ActiGraph wGT3X-style log.bin with ACTIVITY2 records of one second, 256 LSB/g, in a
/// stored (uncompressed) zip. The source must start on a whole second at a whole rate.
/// badChecksumRecord: the record (0-based) written with a wrong checksum, or -1.
void writeGt3x(SampleReader& source, const std::string& path, long badChecksumRecord = -1);

}  // namespace accelcal::test
