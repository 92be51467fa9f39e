#include "learner/state_space.hpp"

#include <cmath>
#include <cstdint>

namespace mitpar::learner {

StateSetLayout layout_of(StateSet set) {
    using Q = StateQuantity;
    switch (set) {
        case StateSet::kFull7:
            return {{Q::kFx, Q::kFz, Q::kFtheta, Q::kDFxDz, Q::kDFzDz, Q::kDFthetaDz, Q::kZ}, 7};
        case StateSet::kTest5:
            return {{Q::kFx, Q::kFtheta, Q::kZ}, 3};
        case StateSet::kTest6:
            return {{Q::kDFxDz, Q::kDFthetaDz, Q::kZ}, 3};
        case StateSet::kDefault5:
            break;
    }
    return {{Q::kFx, Q::kFtheta, Q::kDFxDz, Q::kDFthetaDz, Q::kZ}, 5};
}

double value_of(const StateSample& sample, StateQuantity quantity) {
    switch (quantity) {
        case StateQuantity::kFx:
            return sample.fx;
        case StateQuantity::kFz:
            return sample.fz;
        case StateQuantity::kFtheta:
            return sample.ftheta;
        case StateQuantity::kDFxDz:
            return sample.dfx_dz;
        case StateQuantity::kDFzDz:
            return sample.dfz_dz;
        case StateQuantity::kDFthetaDz:
            return sample.dftheta_dz;
        case StateQuantity::kZ:
            break;
    }
    return sample.z;
}

std::int16_t discretise(double value, const StateRange& range, bool flexible) {
    const double top = static_cast<double>(range.levels - 1);
    if (!std::isfinite(value)) {
        return 0;
    }
    double level = std::floor((value - range.min) / (range.max - range.min) *
                              static_cast<double>(range.levels));
    // The top of the range belongs to the last level, not to the one past it.
    if (value == range.max) {
        level = top;
    }
    const double low = flexible ? static_cast<double>(INT16_MIN + 1) : 0.0;
    const double high = flexible ? static_cast<double>(INT16_MAX) : top;
    if (level < low) {
        level = low;
    }
    if (level > high) {
        level = high;
    }
    return static_cast<std::int16_t>(level);
}

StateKey make_key(const StateSample& sample, StateSet set, const StateRanges& ranges,
                  bool flexible) {
    const StateSetLayout layout = layout_of(set);
    StateKey key;
    key.count = layout.count;
    for (std::size_t i = 0; i < layout.count; ++i) {
        const StateQuantity q = layout.quantities[i];
        key.index[i] =
            discretise(value_of(sample, q), ranges[static_cast<std::size_t>(q)], flexible);
    }
    return key;
}

}  // namespace mitpar::learner
