// Raw coupled JR3 counts to forces and moments: the 6x6 decoupling matrix, then the
// full-scale scaling (decoupled counts ±16384 = full scale, as on every JR3 receiver).
// Offsets are subtracted by the caller (they change before each assembly; the
// calibration does not).
#pragma once

#include <array>

#include "firmware/force_io/jr3_stream.hpp"
#include "firmware/force_io/wrench.hpp"
#include "hal/status.hpp"

namespace mitpar::firmware::force_io {

using DecouplingMatrix = std::array<std::array<float, kRawChannels>, kWrenchComponents>;

constexpr DecouplingMatrix identity_matrix() {
    DecouplingMatrix m{};
    for (std::size_t i = 0; i < kWrenchComponents; ++i) {
        m[i][i] = 1.0F;
    }
    return m;
}

struct Jr3Calibration {
    // decoupled counts[i] = sum over j of matrix[i][j] * raw counts[j]
    DecouplingMatrix matrix = identity_matrix();
    // lb (Fx Fy Fz) and in·lb (Mx My Mz) at 16384 decoupled counts: the thesis' sensor.
    Wrench full_scale{25.0F, 25.0F, 50.0F, 50.0F, 50.0F, 50.0F};
};

// kInvalidArgument when a full scale is not positive.
hal::Status validate(const Jr3Calibration& calibration);

// Forces and moments (before offsets) of one raw sample: 36 multiply-adds.
Wrench decouple(const Jr3Calibration& calibration, const RawCounts& raw);

}  // namespace mitpar::firmware::force_io
