// One driver's bus on the host: its own device's window decoded once, every other
// address through the full bus. The tick-path drivers touch their registers dozens of
// times a simulated millisecond; through ModelBus each access is a window lookup and a
// virtual call, here it is one compare and the model's register, inlined (by number for
// byte registers: read_register8). Which device answers, what it answers and bus errors
// are exactly the full bus's: the window must be the one the full bus maps for that
// device, and the bus untimed (its models timed by a scheduler, as the cage's are; an
// access through the window takes no model time): maps_the_same() says. Satisfies the
// board/common/bus.hpp Bus concept.
#pragma once

#include <cstdint>

#include "board/common/byte_lane.hpp"
#include "host_sim/devices/model_bus.hpp"
#include "host_sim/devices/sized_access.hpp"

namespace mitpar::devices {

template <class Model>
class WindowBus : public SizedAccess<WindowBus<Model>> {
  public:
    WindowBus(ModelBus& bus, std::uint32_t base, std::uint32_t size, Model& model)
        : bus_(bus), base_(base), size_(size), model_(model) {}

    // True when the full bus maps exactly this window to this model (after the map is
    // built) and times no access: the fast path then changes nothing but the time an
    // access takes on the host.
    bool maps_the_same() const {
        return !bus_.timed() && bus_.window_at(base_) == ModelBus::Window{base_, size_, &model_};
    }

    bool take_bus_error() { return bus_.take_bus_error(); }

    // A byte register by number (board/common/byte_registers.hpp): for this window's
    // device on its own lane, the register the address would decode to, without the
    // round trip through the address; anything else as the byte access at that address.
    template <board::ByteLane kLane>
    std::uint8_t read_register8(std::uint32_t base, unsigned reg) {
        if constexpr (on_model_lane<kLane>()) {
            if (base == base_ && kLane.offset_of(reg) < size_) {
                return model_.read_byte_register(reg);
            }
        }
        return this->read8(base + kLane.offset_of(reg));
    }
    template <board::ByteLane kLane>
    void write_register8(std::uint32_t base, unsigned reg, std::uint8_t value) {
        if constexpr (on_model_lane<kLane>()) {
            if (base == base_ && kLane.offset_of(reg) < size_) {
                model_.write_byte_register(reg, value);
                return;
            }
        }
        this->write8(base + kLane.offset_of(reg), value);
    }

  private:
    friend SizedAccess<WindowBus>;  // read8..write32 over read and write below

    template <board::ByteLane kLane>
    static constexpr bool on_model_lane() {
        if constexpr (requires { Model::lane; }) {
            return Model::lane == kLane;
        } else {
            return false;
        }
    }
    bool holds(std::uint32_t address, AccessSize size) const {
        const std::uint32_t offset = address - base_;  // below the base wraps past the end
        return offset < size_ && size_ - offset >= static_cast<std::uint32_t>(size);
    }
    std::uint32_t read(std::uint32_t address, AccessSize size) {
        if (!holds(address, size)) [[unlikely]] {
            return bus_.read(address, size);
        }
        return model_.Model::read(address - base_, size);
    }
    void write(std::uint32_t address, AccessSize size, std::uint32_t value) {
        if (!holds(address, size)) [[unlikely]] {
            bus_.write(address, size, value);
            return;
        }
        model_.Model::write(address - base_, size, value);
    }

    ModelBus& bus_;
    std::uint32_t base_;
    std::uint32_t size_;
    Model& model_;
};

}  // namespace mitpar::devices
