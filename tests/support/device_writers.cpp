// SPDX-License-Identifier: GPL-3.0-or-later
#include "device_writers.h"

#include <zip.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "../../core/src/export/sample_puller.h"
#include "accelcal/cwa_writer.h"
#include "accelcal/datetime.h"

namespace accelcal::test {

double faultShiftS(const DeviceFileFaults& f, long block) {
    double shift = 0;
    if (f.glitchBlock >= 0 && block == f.glitchBlock) shift += f.glitchS;
    if (f.gapFromBlock >= 0 && block >= f.gapFromBlock) shift += f.gapS;
    return shift;
}

void writeCwa(SampleReader& source, const std::string& path, bool packed,
              const DeviceFileFaults& faults) {
    CwaWriterOptions o;
    o.packed = packed;
    o.headerRateHz = faults.headerRateHz;
    o.deviceId = faults.cwaDeviceId;
    if (!faults.headerText.empty()) o.annotation = faults.headerText;
    if (faults.glitchBlock >= 0 || faults.gapFromBlock >= 0)
        o.blockShiftS = [faults](long block) { return faultShiftS(faults, block); };
    accelcal::writeCwa(source, path, o);
}

void writeGeneactivBin(SampleReader& source, const std::string& path,
                       const DeviceFileFaults& faults) {
    const double fs = faults.headerRateHz > 0 ? faults.headerRateHz : source.info().nominalRateHz;
    std::ofstream out(path, std::ios::binary);
    SamplePuller samples(source);
    double t = 0;
    float v[3] = {0, 0, 0}, temperature = 0;
    bool more = samples.next(t, v, temperature);
    auto msTime = [](double s) {
        std::string iso = formatIsoDateTime(s, 3);
        iso[19] = ':';  // milliseconds after a colon
        return iso;
    };
    char rate[32];
    std::snprintf(rate, sizeof rate, "%g", fs);
    out << "Device Identity\r\nDevice Unique Serial Code:012345\r\nDevice Type:GENEActiv\r\nDevice "
           "Model:1.1\r\n"
           "Device Firmware Version:Ver06.17 test\r\nCalibration Date:2020-01-01 "
           "00:00:00:000\r\n\r\n"
           "Device Capabilities\r\nAccelerometer Range:-8 to 8\r\nAccelerometer "
           "Resolution:0.0039\r\n"
           "Accelerometer Units:g\r\n\r\nConfiguration Info\r\nMeasurement Frequency:"
        << rate << " Hz\r\nMeasurement Period:168 Hours\r\nStart Time:" << msTime(t)
        << "\r\nTime Zone:GMT +00:00\r\n\r\nTrial Info\r\nStudy Centre:test\r\n\r\nSubject Info\r\n"
           "Device Location Code:left wrist\r\n"
        << (faults.headerText.empty() ? std::string()
                                      : "Subject Code:" + faults.headerText + "\r\n")
        << "\r\nCalibration Data\r\nx gain:25600\r\nx offset:0\r\ny gain:25600\r\n"
           "y offset:0\r\nz gain:25600\r\nz offset:0\r\nVolts:300\r\nLux:800\r\n\r\nMemory "
           "Status\r\n"
           "Number of Pages:0\r\n\r\n";
    static const char hex[] = "0123456789ABCDEF";
    for (int page = 0; more; ++page) {
        char temperatureText[16];
        std::snprintf(temperatureText, sizeof temperatureText, "%.1f", temperature);
        out << "Recorded Data\r\nDevice Unique Serial Code:012345\r\nSequence Number:" << page
            << "\r\nPage Time:" << msTime(t + faultShiftS(faults, page))
            << "\r\nUnassigned:\r\nTemperature:" << temperatureText
            << "\r\nBattery voltage:4.1\r\nDevice Status:Recording\r\nMeasurement Frequency:"
            << rate << "\r\n";
        std::string line;
        for (int i = 0; i < 300 && more; ++i) {
            for (int a = 0; a < 3; ++a) {
                const int raw =
                    static_cast<int>(std::clamp(std::lround(v[a] * 256), -2048L, 2047L)) & 0xFFF;
                line += hex[raw >> 8];
                line += hex[(raw >> 4) & 0xF];
                line += hex[raw & 0xF];
            }
            line += "000";
            more = samples.next(t, v, temperature);
        }
        out << line << "\r\n";
    }
    if (!out) throw std::runtime_error("cannot write " + path);
}

namespace {
// A zip source of some text and then n spaces, made as libzip reads it: a bomb without
// the memory.
struct Spaces {
    std::string text;
    std::size_t sent = 0, left = 0;
};
zip_int64_t spaces(void* state, void* data, zip_uint64_t length, zip_source_cmd_t command) {
    auto* s = static_cast<Spaces*>(state);
    switch (command) {
        case ZIP_SOURCE_OPEN:
            return 0;
        case ZIP_SOURCE_READ: {
            if (s->sent < s->text.size()) {
                const std::size_t n = std::min<std::size_t>(s->text.size() - s->sent, length);
                std::memcpy(data, s->text.data() + s->sent, n);
                s->sent += n;
                return static_cast<zip_int64_t>(n);
            }
            const std::size_t n = std::min<std::size_t>(s->left, length);
            std::memset(data, ' ', n);
            s->left -= n;
            return static_cast<zip_int64_t>(n);
        }
        case ZIP_SOURCE_CLOSE:
            return 0;
        case ZIP_SOURCE_STAT: {
            auto* st = static_cast<zip_stat_t*>(data);
            zip_stat_init(st);
            return sizeof(*st);
        }
        case ZIP_SOURCE_ERROR:
            return 0;
        case ZIP_SOURCE_FREE:
            delete s;
            return 0;
        case ZIP_SOURCE_SUPPORTS:
            return zip_source_make_command_bitmap(ZIP_SOURCE_OPEN, ZIP_SOURCE_READ,
                                                  ZIP_SOURCE_CLOSE, ZIP_SOURCE_STAT,
                                                  ZIP_SOURCE_ERROR, ZIP_SOURCE_FREE, -1);
        default:
            return -1;
    }
}
}  // namespace

namespace {
// A PARAMETERS record (docs/formats.md 3) holding ACCEL_SCALE (address space 0, id 55)
// as an "SSP" float: a signed 8-bit exponent and a signed 24-bit significand of 2^23ths.
void writeGt3xScaleRecord(std::ofstream& out, std::uint32_t second, double scaleLsbPerG) {
    int exponent = 0;
    const double fraction = std::frexp(scaleLsbPerG, &exponent);  // in [0.5, 1)
    const auto significand = static_cast<std::uint32_t>(std::lround(fraction * 8388608.0));
    unsigned char record[9 + 8] = {0x1E, 0x15};
    putLe32(record + 2, second);
    putLe16(record + 6, 8);
    putLe16(record + 8, 0);
    putLe16(record + 10, 55);
    putLe32(record + 12, static_cast<std::uint32_t>(exponent) << 24 | (significand & 0x00FFFFFF));
    unsigned char x = 0;
    for (std::size_t i = 0; i < 16; ++i)
        x ^= record[i];
    record[16] = static_cast<unsigned char>(~x);
    out.write(reinterpret_cast<char*>(record), sizeof record);
}
}  // namespace

void writeGt3x(SampleReader& source, const std::string& path, const DeviceFileFaults& faults) {
    const double fs = source.info().nominalRateHz;
    const std::size_t perSecond = static_cast<std::size_t>(std::lround(fs));
    const long badChecksumRecord = faults.badChecksumRecord;
    const std::string log = path + ".log.bin";
    double first = 0, last = 0;
    {
        std::ofstream out(log, std::ios::binary);
        SamplePuller samples(source);
        double t = 0;
        float v[3] = {0, 0, 0}, temperature = 0;
        bool more = samples.next(t, v, temperature);
        first = std::floor(t);
        std::vector<unsigned char> record(9 + 6 * perSecond);
        long records = 0;
        double scaleLsbPerG = 256;
        while (more) {
            const double second = std::floor(t + 1e-6);
            if (records == faults.scaleChangeRecord) {
                scaleLsbPerG = faults.laterScaleLsbPerG;
                writeGt3xScaleRecord(out, static_cast<std::uint32_t>(second), scaleLsbPerG);
            }
            std::size_t n = 0;
            while (more && std::floor(t + 1e-6) == second && n < perSecond) {
                for (int a = 0; a < 3; ++a) {
                    const long raw = std::clamp(std::lround(v[a] * scaleLsbPerG), -32768L, 32767L);
                    putLe16(record.data() + 8 + 6 * n + 2 * a,
                            static_cast<unsigned>(static_cast<std::uint16_t>(raw)));
                }
                ++n;
                more = samples.next(t, v, temperature);
            }
            record[0] = 0x1E;
            record[1] = 0x1A;
            putLe32(record.data() + 2,
                    static_cast<std::uint32_t>(second + faultShiftS(faults, records)));
            putLe16(record.data() + 6, static_cast<unsigned>(6 * n));
            unsigned char x = 0;
            for (std::size_t i = 0; i < 8 + 6 * n; ++i)
                x ^= record[i];
            record[8 + 6 * n] =
                static_cast<unsigned char>(~x ^ (records++ == badChecksumRecord ? 0x5A : 0));
            out.write(reinterpret_cast<char*>(record.data()),
                      static_cast<std::streamsize>(9 + 6 * n));
            last = second + faultShiftS(faults, records - 1);
        }
    }
    auto ticks = [](double s) {
        return std::to_string(static_cast<long long>(s * 1e7 + 621355968000000000.0));
    };
    const std::string claimedRate =
        faults.headerRateHz > 0
            ? std::to_string(static_cast<long>(std::lround(faults.headerRateHz)))
            : std::to_string(perSecond);
    const std::string info =
        "Serial Number: TAS1E99999999\r\nDevice Type: Link\r\nFirmware: 1.7.2\r\nBattery Voltage: "
        "4.15\r\n"
        "Sample Rate: " +
        claimedRate + "\r\nStart Date: " + ticks(first) +
        "\r\nStop Date: 0\r\nLast Sample Time: " + ticks(last + 1) +
        "\r\nTimeZone: 00:00:00\r\nDownload Date: " + ticks(last + 1) +
        "\r\nAcceleration Scale: 256.0\r\nAcceleration Min: -8.0\r\nAcceleration Max: 8.0\r\n" +
        (faults.headerText.empty() ? std::string() : "Subject Name: " + faults.headerText + "\r\n");
    int error = 0;
    zip_t* z = zip_open(path.c_str(), ZIP_CREATE | ZIP_TRUNCATE, &error);
    if (!z) throw std::runtime_error("cannot create " + path);
    zip_source_t* logSource = zip_source_file(z, log.c_str(), 0, -1);
    const zip_int64_t logIndex = zip_file_add(z, "log.bin", logSource, ZIP_FL_OVERWRITE);
    zip_set_file_compression(z, static_cast<zip_uint64_t>(logIndex), ZIP_CM_STORE, 0);
    if (faults.infoPaddingBytes == 0) {
        zip_source_t* infoSource = zip_source_buffer(z, info.data(), info.size(), 0);
        zip_file_add(z, "info.txt", infoSource, ZIP_FL_OVERWRITE);
    } else {
        // info.txt as its keys, then spaces: a few KB deflated, any size inflated.
        zip_source_t* padded =
            zip_source_function(z, spaces, new Spaces{info, 0, faults.infoPaddingBytes});
        const zip_int64_t index = zip_file_add(z, "info.txt", padded, ZIP_FL_OVERWRITE);
        zip_set_file_compression(z, static_cast<zip_uint64_t>(index), ZIP_CM_DEFLATE, 9);
    }
    if (zip_close(z) != 0) throw std::runtime_error("cannot write " + path);
    std::remove(log.c_str());
}

}  // namespace accelcal::test
