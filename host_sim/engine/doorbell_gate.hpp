// The VMEbus face of a board's mailbox, with a gate the fault injector can close: a ring
// that the gate drops never reaches the location monitor (a lost doorbell, which the
// receiver's polling must survive: hal/messaging/channel.hpp).
#pragma once

#include <cstdint>

#include "host_sim/devices/device_model.hpp"
#include "host_sim/plant/rng.hpp"

namespace mitpar::engine {

class DoorbellGate final : public devices::DeviceModel {
  public:
    explicit DoorbellGate(devices::DeviceModel& mailbox_vme) : inner_(mailbox_vme) {}

    std::uint32_t read(std::uint32_t offset, devices::AccessSize size) override {
        return inner_.read(offset, size);
    }
    void write(std::uint32_t offset, devices::AccessSize size, std::uint32_t value) override;

    void drop_next(std::uint64_t rings) { drop_next_ += rings; }
    // Each ring is dropped with this probability, drawn from a seeded stream.
    void drop_with_probability(double p, std::uint64_t seed);
    void reopen();

    std::uint64_t dropped() const { return dropped_; }
    std::uint64_t passed() const { return passed_; }

  private:
    devices::DeviceModel& inner_;
    std::uint64_t drop_next_ = 0;
    double probability_ = 0.0;
    plant::Rng rng_{0};
    std::uint64_t dropped_ = 0;
    std::uint64_t passed_ = 0;
};

}  // namespace mitpar::engine
