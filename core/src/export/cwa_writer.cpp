// SPDX-License-Identifier: GPL-3.0-or-later
#include "accelcal/cwa_writer.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "accelcal/datetime.h"
#include "accelcal/error.h"
#include "accelcal/output_file.h"
#include "sample_puller.h"

namespace accelcal {
namespace {

// Seconds (naive) -> the .cwa packed RTC time: 6 bits of year since 2000, month, day,
// hours, minutes, seconds.
std::uint32_t packTime(double seconds) {
    const std::int64_t whole = static_cast<std::int64_t>(std::floor(seconds));
    const std::int64_t days = whole / 86400, sod = whole % 86400;
    const std::string iso = formatIsoDateTime(static_cast<double>(days * 86400), 0);
    const int year = std::stoi(iso.substr(0, 4)), month = std::stoi(iso.substr(5, 2)),
              day = std::stoi(iso.substr(8, 2));
    return static_cast<std::uint32_t>(year - 2000) << 26 | static_cast<std::uint32_t>(month) << 22 |
           static_cast<std::uint32_t>(day) << 17 | static_cast<std::uint32_t>(sod / 3600) << 12 |
           static_cast<std::uint32_t>(sod / 60 % 60) << 6 | static_cast<std::uint32_t>(sod % 60);
}

// The header's rate code: 3200 / 2^(15 - code) Hz.
int rateCode(double rateHz) {
    for (int code = 6; code <= 15; ++code)
        if (std::fabs(3200.0 / (1 << (15 - code)) - rateHz) < 1e-9) return code;
    return -1;
}

// One sample packed as the AX3 does: an exponent e shared by the axes so that each fits
// 10 signed bits at 1/256 g · 2^e (e at most 3: ±16 g).
std::uint32_t packedSample(const float v[3]) {
    const float largest = std::max({std::fabs(v[0]), std::fabs(v[1]), std::fabs(v[2])});
    int e = 0;
    while (e < 3 && largest * 256 / static_cast<float>(1 << e) > 511)
        ++e;
    std::uint32_t word = static_cast<std::uint32_t>(e) << 30;
    for (int a = 0; a < 3; ++a) {
        const long raw = std::clamp(std::lround(v[a] * 256 / (1 << e)), -512L, 511L);
        word |= (static_cast<std::uint32_t>(raw) & 0x3FF) << (10 * a);
    }
    return word;
}

}  // namespace

bool isCwaRate(double rateHz) {
    return rateCode(rateHz) > 0;
}

void writeCwa(SampleReader& source, const std::string& path, const CwaWriterOptions& options,
              const Progress& progress) {
    const double fs = options.headerRateHz > 0 ? options.headerRateHz : source.info().nominalRateHz;
    if (!isCwaRate(fs))
        throw Error(path, "",
                    "a .cwa holds 6.25, 12.5, 25, 50, 100, 200, 400, 800, 1600 or 3200 Hz",
                    "choose one of those rates");
    const int code = rateCode(fs) | 0x40;  // ±8 g
    OutputFile out(path);
    unsigned char header[1024];
    std::memset(header, 0, 512);
    std::memset(header + 512, 0xFF, 512);
    header[0] = 'M';
    header[1] = 'D';
    putLe16(header + 2, 1020);
    header[4] = 0x17;
    putLe16(header + 5, options.deviceId);
    putLe32(header + 7, 77);  // session id
    putLe16(header + 11, 0);
    header[36] = static_cast<unsigned char>(code);
    header[41] = 45;
    std::memset(header + 64, ' ', 448);
    std::memcpy(header + 64, options.annotation.data(),
                std::min<std::size_t>(options.annotation.size(), 448));
    SamplePuller samples(source, progress);
    double t = 0;
    float v[3] = {0, 0, 0}, temperature = 0;
    bool more = samples.next(t, v, temperature);
    putLe32(header + 13, packTime(t));
    out.write(std::string_view(reinterpret_cast<const char*>(header), sizeof header));
    std::string blocks;  // written a few MB at a time
    std::uint32_t sequence = 0;
    while (more) {
        unsigned char b[512] = {};
        b[0] = 'A';
        b[1] = 'X';
        putLe16(b + 2, 508);
        // The first sample's time: whole seconds, a 15-bit fraction, no offset.
        const double blockT =
            t + (options.blockShiftS ? options.blockShiftS(static_cast<long>(sequence)) : 0.0);
        double whole = std::floor(blockT);
        int frac15 = static_cast<int>(std::lround((blockT - whole) * 32768));
        if (frac15 == 32768) {
            frac15 = 0;
            whole += 1;
        }
        putLe16(b + 4, 0x8000u | static_cast<unsigned>(frac15));
        putLe32(b + 6, 77);
        putLe32(b + 10, sequence++);
        putLe32(b + 14, packTime(whole));
        putLe16(b + 20, static_cast<unsigned>(std::lround((temperature + 50) * 256 / 75)) & 0x3FF);
        b[23] = 190;  // battery
        b[24] = static_cast<unsigned char>(code);
        b[25] = options.packed ? 0x30 : 0x32;  // 3 axes, packed or int16
        putLe16(b + 26, static_cast<unsigned>(static_cast<std::uint16_t>(
                            -(((frac15 << 1) * static_cast<int>(fs)) >> 16))));
        int count = 0;
        for (; count < (options.packed ? 120 : 80) && more; ++count) {
            if (options.packed) {
                putLe32(b + 30 + 4 * count, packedSample(v));
            } else {
                for (int a = 0; a < 3; ++a)
                    putLe16(b + 30 + 6 * count + 2 * a,
                            static_cast<std::uint16_t>(
                                std::clamp(std::lround(v[a] * 256), -32768L, 32767L)));
            }
            more = samples.next(t, v, temperature);
        }
        putLe16(b + 28, static_cast<unsigned>(count));
        std::uint16_t sum = 0;
        for (int i = 0; i < 510; i += 2)
            sum = static_cast<std::uint16_t>(sum + (b[i] | b[i + 1] << 8));
        putLe16(b + 510, static_cast<std::uint16_t>(-sum));
        blocks.append(reinterpret_cast<const char*>(b), sizeof b);
        if (blocks.size() >= (4u << 20) || !more) {
            out.write(blocks);
            blocks.clear();
        }
    }
    progress.update(1, "writing");
    out.commit();
}

}  // namespace accelcal
