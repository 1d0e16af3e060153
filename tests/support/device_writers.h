// SPDX-License-Identifier: GPL-3.0-or-later
// Writers of device formats, for tests and benchmarks only: they turn a sample source
// (the simulator) into an Axivity .cwa (the core's writer, cwa_writer.h, with the
// faults below), a GENEActiv .bin or an ActiGraph .gt3x (log.bin, ACTIVITY2), so that a recording
// with a known truth can go through each reader, and so that week-long files exist to measure
// decoding speed. They follow docs/formats.md; the readers are checked against real files
// independently of them.
#pragma once

#include <cstddef>
#include <string>

#include "accelcal/recording.h"

namespace accelcal::test {

/// What a device file can get wrong, to construct the cases real files rarely show (and
/// which device wrote it).
struct DeviceFileFaults {
    /// The rate the header claims (0: the source's nominal rate); the samples keep the
    /// source's times (a clock 2.4 % slow: simulate at 97.6 Hz, claim 100).
    double headerRateHz = 0;
    /// One block/page/record (0-based) whose time is off by glitchS (-1: none).
    long glitchBlock = -1;
    double glitchS = 0;
    /// From this block/page/record (0-based) on, times are later by gapS (-1: none).
    long gapFromBlock = -1;
    double gapS = 0;
    /// Free text in the header, as raw bytes: a .cwa annotation (URL-encoded), the
    /// GENEActiv Subject Code, the .gt3x Subject Name.
    std::string headerText;
    /// .gt3x: info.txt padded with this many spaces, deflated (a zip bomb).
    std::size_t infoPaddingBytes = 0;
    /// .gt3x: the record (0-based) written with a wrong checksum, or -1.
    long badChecksumRecord = -1;
    /// .gt3x: a PARAMETERS record before this activity record (0-based, -1: none) sets
    /// the scale to laterScaleLsbPerG, in which it and the records after it are written.
    long scaleChangeRecord = -1;
    double laterScaleLsbPerG = 341;
    /// .cwa: the device id in the header, which the reader gives as the serial.
    unsigned cwaDeviceId = 4321;
};

/// AX3 packed (120 samples a block) or unpacked (80, int16), 1/256 g, ±8 g. The header
/// rate must be a .cwa rate code's (6.25 · 2^k Hz).
void writeCwa(SampleReader& source, const std::string& path, bool packed = true,
              const DeviceFileFaults& faults = {});

/// GENEActiv, 300 samples a page, gains 25600 and offsets 0 (so raw/256 g).
void writeGeneactivBin(SampleReader& source, const std::string& path,
                       const DeviceFileFaults& faults = {});

/// ActiGraph wGT3X-style log.bin with ACTIVITY2 records of one second, 256 LSB/g, in a
/// stored (uncompressed) zip. The source must start on a whole second at a whole rate.
void writeGt3x(SampleReader& source, const std::string& path, const DeviceFileFaults& faults = {});

/// The time shift the faults give block k.
double faultShiftS(const DeviceFileFaults& faults, long block);

}  // namespace accelcal::test
