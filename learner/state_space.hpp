#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace mitpar::learner {

// The measured quantities of §2.2, in the order of that list and of Figure 4.1
// (the 7-state set uses this order).
enum class StateQuantity : std::uint8_t { kFx, kFz, kFtheta, kDFxDz, kDFzDz, kDFthetaDz, kZ };
inline constexpr std::size_t kQuantityCount = 7;
inline constexpr std::size_t kMaxStateDimension = 7;

// kDefault5: Fx, Fθ, ΔFx/ΔZ, ΔFθ/ΔZ, Z (Figure 2.5 column order).
// kFull7: all seven quantities. kTest5: Fx, Fθ, Z (§4.3.4). kTest6: ΔFx/ΔZ, ΔFθ/ΔZ, Z (§4.3.5).
enum class StateSet : std::uint8_t { kDefault5, kFull7, kTest5, kTest6 };

struct StateSetLayout {
    std::array<StateQuantity, kMaxStateDimension> quantities;
    std::uint8_t count;
};

StateSetLayout layout_of(StateSet set);

// One state's range and number of levels (Figure 2.2: six levels, 0 to 5).
struct StateRange {
    double min;
    double max;
    std::int32_t levels;
};

using StateRanges = std::array<StateRange, kQuantityCount>;

// The discrete state: one index per state of the set, unused slots zero.
struct StateKey {
    std::array<std::int16_t, kMaxStateDimension> index{};
    std::uint8_t count = 0;
    std::uint8_t reserved = 0;  // fills the padding: the table hashes the key's 16 bytes

    friend bool operator==(const StateKey&, const StateKey&) = default;
};

static_assert(sizeof(StateKey) == 16);

// The continuous state measured at a branch point.
struct StateSample {
    double fx = 0.0;
    double fz = 0.0;
    double ftheta = 0.0;
    double dfx_dz = 0.0;
    double dfz_dz = 0.0;
    double dftheta_dz = 0.0;
    double z = 0.0;
};

double value_of(const StateSample& sample, StateQuantity quantity);

// Figure 2.2 mapping. Basic: outside the range takes the nearest end. Flexible (Test3,
// §4.3.2): levels keep counting past the ends (e.g. ±1 lb, 10 levels, 1.1 lb -> 10),
// saturating only at the int16 limits.
std::int16_t discretise(double value, const StateRange& range, bool flexible);

StateKey make_key(const StateSample& sample, StateSet set, const StateRanges& ranges,
                  bool flexible);

}  // namespace mitpar::learner
