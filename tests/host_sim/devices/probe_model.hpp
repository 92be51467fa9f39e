// Test doubles for bus tests: a model that remembers its last access and counts ticks,
// and a listener that logs bus faults.
#pragma once

#include <cstdint>
#include <vector>

#include "host_sim/devices/device_model.hpp"
#include "host_sim/devices/model_bus.hpp"

namespace mitpar::devices {

class ProbeModel final : public DeviceModel {
  public:
    std::uint32_t read(std::uint32_t offset, AccessSize size) override {
        last_offset = offset;
        last_size = size;
        ++accesses;
        return 0x1000 + offset;
    }
    void write(std::uint32_t offset, AccessSize size, std::uint32_t value) override {
        last_offset = offset;
        last_size = size;
        last_value = value;
        ++accesses;
    }
    void advance(std::uint64_t ticks) override { ticks_seen += ticks; }

    std::uint32_t last_offset = 0;
    AccessSize last_size = AccessSize::kByte;
    std::uint32_t last_value = 0;
    std::uint64_t ticks_seen = 0;
    unsigned accesses = 0;
};

class FaultLog final : public BusFaultListener {
  public:
    void on_bus_fault(const BusFault& fault) override { faults.push_back(fault); }
    std::vector<BusFault> faults;
};

}  // namespace mitpar::devices
