#include "host_sim/devices/model_bus.hpp"

#include <stdexcept>
#include <string>

namespace mitpar::devices {
namespace {

std::uint64_t end_of(std::uint32_t base, std::uint32_t size) {
    return std::uint64_t{base} + size;
}

std::string hex(std::uint32_t value) {
    static constexpr char kDigits[] = "0123456789ABCDEF";
    std::string text = "0x";
    for (int shift = 28; shift >= 0; shift -= 4) {
        text += kDigits[(value >> shift) & 0xF];
    }
    return text;
}

}  // namespace

void ModelBus::map(std::uint32_t base, std::uint32_t size, DeviceModel& device) {
    if (size == 0 || end_of(base, size) > (std::uint64_t{1} << 32)) {
        throw std::invalid_argument("ModelBus::map: bad window at " + hex(base) + " size " +
                                    hex(size));
    }
    for (const Window& w : windows_) {
        if (base < end_of(w.base, w.size) && w.base < end_of(base, size)) {
            throw std::invalid_argument("ModelBus::map: window at " + hex(base) +
                                        " overlaps the one at " + hex(w.base));
        }
    }
    windows_.push_back({base, size, &device});
}

void ModelBus::advance(std::uint64_t ticks) {
    for (const Window& w : windows_) {
        w.device->advance(ticks);
    }
}

const ModelBus::Window* ModelBus::mapped(std::uint32_t address, AccessSize size) const {
    for (const Window& w : windows_) {
        if (holds(w, address, size)) {
            return &w;
        }
    }
    return nullptr;
}

const ModelBus::Window* ModelBus::search(std::uint32_t address, AccessSize size) {
    const Window* w = mapped(address, size);
    if (w == nullptr) {
        return nullptr;
    }
    const std::uint32_t granule = address >> kGranuleShift;
    CacheEntry& entry = cache_[granule % kCacheEntries];
    entry = {granule + 1, *w};
    return &entry.window;
}

ModelBus::Window ModelBus::window_at(std::uint32_t address) const {
    const Window* w = mapped(address, AccessSize::kByte);
    return w != nullptr ? *w : Window{};
}

void ModelBus::fault(std::uint32_t address, AccessSize size, bool write) {
    bus_error_ = true;
    ++bus_error_count_;
    last_fault_ = {address, size, write};
    if (listener_ != nullptr) {
        listener_->on_bus_fault(last_fault_);
    }
}

}  // namespace mitpar::devices
