// The CPU's view of its bus on the host: decodes 32-bit addresses to mapped device
// models. An access nobody answers is a bus error (flag + count), as the IV-3273 bus
// timer would make it; a listener (the IV-3273 model) may latch it.
// Satisfies the board/common/bus.hpp Bus concept, so the real drivers run on it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "host_sim/devices/device_model.hpp"
#include "host_sim/devices/sized_access.hpp"

namespace mitpar::devices {

struct BusFault {
    std::uint32_t address;
    AccessSize size;
    bool write;
};

class BusFaultListener {
  public:
    virtual void on_bus_fault(const BusFault& fault) = 0;

  protected:
    ~BusFaultListener() = default;
};

// An open bus: unmapped reads return all ones, as the 68020 sees a floating D bus.
inline constexpr std::uint32_t kOpenBus = 0xFFFFFFFF;

class ModelBus : public SizedAccess<ModelBus> {
  public:
    // Throws std::invalid_argument if the window is empty, wraps, or overlaps another.
    void map(std::uint32_t base, std::uint32_t size, DeviceModel& device);
    void set_fault_listener(BusFaultListener* listener) { listener_ = listener; }
    // Every access also advances every mapped model by this many ticks (0: only
    // advance() moves time), so a polling driver sees a conversion finish.
    void set_ticks_per_access(std::uint64_t ticks) { ticks_per_access_ = ticks; }
    bool timed() const { return ticks_per_access_ != 0; }
    void advance(std::uint64_t ticks);

    bool take_bus_error() {
        const bool error = bus_error_;
        bus_error_ = false;
        return error;
    }
    std::uint64_t bus_error_count() const { return bus_error_count_; }
    const BusFault& last_fault() const { return last_fault_; }

    struct Window {
        std::uint32_t base = 0;
        std::uint32_t size = 0;
        DeviceModel* device = nullptr;

        friend bool operator==(const Window&, const Window&) = default;
    };
    // The window holding the address ({} if none), as mapped.
    Window window_at(std::uint32_t address) const;

    // Any access size (read8..write32 come from SizedAccess); public for a WindowBus's
    // other addresses.
    std::uint32_t read(std::uint32_t address, AccessSize size) {
        std::uint32_t value = kOpenBus;
        if (const Window* w = find(address, size)) {
            value = w->device->read(address - w->base, size);
        } else {
            fault(address, size, false);
        }
        after_access();
        return value;
    }
    void write(std::uint32_t address, AccessSize size, std::uint32_t value) {
        if (const Window* w = find(address, size)) {
            w->device->write(address - w->base, size, value);
        } else {
            fault(address, size, true);
        }
        after_access();
    }

  private:
    // An access's share of model time (set_ticks_per_access).
    void after_access() {
        if (ticks_per_access_ != 0) {
            advance(ticks_per_access_);
        }
    }
    // The window each 16-byte granule was last found in, a copy (tag: granule + 1, 0
    // empty), direct mapped: the drivers keep touching the same few registers, so a
    // lookup is mostly one compare instead of a walk over the map. A granule two windows
    // share simply misses the cache for the other.
    struct CacheEntry {
        std::uint32_t tag = 0;
        Window window{};
    };
    static constexpr unsigned kGranuleShift = 4;
    static constexpr std::size_t kCacheEntries = 1024;

    static bool holds(const Window& w, std::uint32_t address, AccessSize size) {
        // Unsigned: an address below the base wraps to an offset past the window.
        const std::uint32_t offset = address - w.base;
        return offset < w.size && w.size - offset >= static_cast<std::uint32_t>(size);
    }
    const Window* find(std::uint32_t address, AccessSize size) {
        const std::uint32_t granule = address >> kGranuleShift;
        const CacheEntry& entry = cache_[granule % kCacheEntries];
        if (entry.tag == granule + 1 && holds(entry.window, address, size)) {
            return &entry.window;
        }
        return search(address, size);
    }
    // The mapped window holding the access, or null: the walk over the map.
    const Window* mapped(std::uint32_t address, AccessSize size) const;
    // mapped(), its answer kept in the cache.
    const Window* search(std::uint32_t address, AccessSize size);
    void fault(std::uint32_t address, AccessSize size, bool write);

    std::vector<Window> windows_;
    std::array<CacheEntry, kCacheEntries> cache_{};
    BusFaultListener* listener_ = nullptr;
    std::uint64_t ticks_per_access_ = 0;
    bool bus_error_ = false;
    std::uint64_t bus_error_count_ = 0;
    BusFault last_fault_{};
};

}  // namespace mitpar::devices
