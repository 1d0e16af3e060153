// SPDX-License-Identifier: GPL-3.0-or-later
// The corrected sample every export writes: the coefficients' terms taken once per chunk,
// not per sample; the same arithmetic as Coefficients::apply, in one place for the
// writers of every format.
#pragma once

#include <cstddef>

#include "accelcal/coefficients.h"
#include "accelcal/recording.h"

namespace accelcal {

struct CorrectionTerms {
    double offset[3], scale[3], slope[3];
    double referenceC;
    bool useTemperature;  // the coefficients have temperature terms and the chunk temperatures

    CorrectionTerms(const SampleChunk& chunk, const Coefficients& c)
        : useTemperature(c.usesTemperature() && !chunk.temperatureC.empty()) {
        for (int a = 0; a < 3; ++a) {
            offset[a] = c.offsetG[a];
            scale[a] = c.scale[a];
            slope[a] = useTemperature ? c.temperatureCoefficientGPerC[a] : 0;
        }
        referenceC = useTemperature ? c.referenceTemperatureC : 0;
    }

    /// Sample i of the chunk, corrected: x, y, z in g.
    void correct(const SampleChunk& chunk, std::size_t i, double (&out)[3]) const {
        const double dT = useTemperature ? chunk.temperatureC[i] - referenceC : 0;
        out[0] = (chunk.x[i] + offset[0]) * scale[0] + dT * slope[0];
        out[1] = (chunk.y[i] + offset[1]) * scale[1] + dT * slope[1];
        out[2] = (chunk.z[i] + offset[2]) * scale[2] + dT * slope[2];
    }
};

}  // namespace accelcal
