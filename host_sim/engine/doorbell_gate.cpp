#include "host_sim/engine/doorbell_gate.hpp"

namespace mitpar::engine {

void DoorbellGate::write(std::uint32_t offset, devices::AccessSize size, std::uint32_t value) {
    bool drop = false;
    if (drop_next_ > 0) {
        --drop_next_;
        drop = true;
    } else if (probability_ > 0.0) {
        drop = rng_.uniform() < probability_;
    }
    if (drop) {
        ++dropped_;
        return;
    }
    ++passed_;
    inner_.write(offset, size, value);
}

void DoorbellGate::drop_with_probability(double p, std::uint64_t seed) {
    probability_ = p;
    rng_ = plant::Rng(seed);
}

void DoorbellGate::reopen() {
    drop_next_ = 0;
    probability_ = 0.0;
}

}  // namespace mitpar::engine
