// SPDX-License-Identifier: GPL-3.0-or-later
// calibrate_one RECORDING: calibrates one recording with accelcal's defaults and prints
// what a study needs of it: the verdict, the errors and the coefficients that apply
// (identity when the calibration is refused), then the JSON result accelcal-cli writes.
#include <accelcal/error.h>
#include <accelcal/pipeline.h>
#include <accelcal/result_json.h>

#include <cstdio>
#include <iostream>

int main(int argc, char** argv) {
    if (argc != 2) {
        std::cerr << "usage: calibrate_one RECORDING\n";
        return 2;
    }
    try {
        const accelcal::FileCalibration c =
            accelcal::calibrateFile(argv[1], accelcal::PipelineOptions{});
        const accelcal::CalibrationResult& r = c.result;
        const accelcal::Coefficients applied = r.applied();
        std::printf("%s: %s, %zu still windows, error %.1f mg before, %.1f mg after\n", argv[1],
                    r.accepted ? "accepted" : "refused", r.stillWindows, r.errorBeforeMg,
                    r.errorAfterMg);
        for (int axis = 0; axis < 3; ++axis)
            std::printf("  %c: offset %+.4f g, scale %.4f\n", "xyz"[axis], applied.offsetG[axis],
                        applied.scale[axis]);
        for (const std::string& sentence : r.qc())
            std::printf("  %s\n", sentence.c_str());
        std::cout << accelcal::resultToJson(c);
        return r.accepted ? 0 : 1;
    } catch (const accelcal::Error& e) {
        std::cerr << "calibrate_one: " << e.what() << "\n";
        return 3;
    }
}
