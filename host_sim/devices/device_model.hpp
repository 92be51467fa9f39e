// A register-level model of one device, as a bus sees it: reads and writes at an
// offset inside the device's window, with the access size. Models know nothing of
// the drivers, so a later full emulator can map the same models on its own bus.
#pragma once

#include <cstdint>

namespace mitpar::devices {

enum class AccessSize : std::uint8_t { kByte = 1, kWord = 2, kLong = 4 };

class DeviceModel {
  public:
    virtual ~DeviceModel() = default;
    virtual std::uint32_t read(std::uint32_t offset, AccessSize size) = 0;
    virtual void write(std::uint32_t offset, AccessSize size, std::uint32_t value) = 0;
    // Model time: one tick is one cycle of the device's own clock (the test or the
    // emulator decides how ticks relate to CPU time). Time never passes by itself.
    virtual void advance(std::uint64_t ticks) { (void)ticks; }
};

}  // namespace mitpar::devices
