// A Bus that forwards to another and logs every access (kind, size, address, value),
// so a test can assert a driver's exact register traffic, and an emulator can trace.
#pragma once

#include <cstdint>
#include <ostream>
#include <vector>

#include "host_sim/devices/device_model.hpp"

namespace mitpar::devices {

struct Access {
    enum class Kind : std::uint8_t { kRead, kWrite };
    Kind kind;
    AccessSize size;
    std::uint32_t address;
    std::uint32_t value;

    friend bool operator==(const Access&, const Access&) = default;
};

inline Access read_access(AccessSize size, std::uint32_t address, std::uint32_t value) {
    return {Access::Kind::kRead, size, address, value};
}
inline Access write_access(AccessSize size, std::uint32_t address, std::uint32_t value) {
    return {Access::Kind::kWrite, size, address, value};
}

std::ostream& operator<<(std::ostream& out, const Access& access);

template <typename Inner>
class RecordingBus {
  public:
    explicit RecordingBus(Inner& inner) : inner_(inner) {}

    std::uint8_t read8(std::uint32_t address) {
        return log_read(AccessSize::kByte, address, inner_.read8(address));
    }
    std::uint16_t read16(std::uint32_t address) {
        return log_read(AccessSize::kWord, address, inner_.read16(address));
    }
    std::uint32_t read32(std::uint32_t address) {
        return log_read(AccessSize::kLong, address, inner_.read32(address));
    }
    void write8(std::uint32_t address, std::uint8_t value) {
        log_.push_back(write_access(AccessSize::kByte, address, value));
        inner_.write8(address, value);
    }
    void write16(std::uint32_t address, std::uint16_t value) {
        log_.push_back(write_access(AccessSize::kWord, address, value));
        inner_.write16(address, value);
    }
    void write32(std::uint32_t address, std::uint32_t value) {
        log_.push_back(write_access(AccessSize::kLong, address, value));
        inner_.write32(address, value);
    }
    bool take_bus_error() { return inner_.take_bus_error(); }

    const std::vector<Access>& log() const { return log_; }
    void clear() { log_.clear(); }

  private:
    template <typename T>
    T log_read(AccessSize size, std::uint32_t address, T value) {
        log_.push_back(read_access(size, address, value));
        return value;
    }

    Inner& inner_;
    std::vector<Access> log_;
};

}  // namespace mitpar::devices
