// Shared memory (a DPRAM window, the memory board) as host words: images reach it
// through hal::SharedWindow pointers, and a bus reaches the same words through the
// DeviceModel face, big-endian as the 68020 and VMEbus see them.
#pragma once

#include <cstdint>
#include <vector>

#include "hal/shared_window.hpp"
#include "host_sim/devices/device_model.hpp"

namespace mitpar::engine {

class RamModel final : public devices::DeviceModel {
  public:
    explicit RamModel(std::uint32_t bytes) : words_(bytes / sizeof(std::uint32_t), 0) {}

    std::uint32_t read(std::uint32_t offset, devices::AccessSize size) override;
    void write(std::uint32_t offset, devices::AccessSize size, std::uint32_t value) override;

    hal::SharedWindow window() { return {words_.data(), words_.size()}; }
    std::uint32_t size_bytes() const {
        return static_cast<std::uint32_t>(words_.size() * sizeof(std::uint32_t));
    }

  private:
    std::vector<std::uint32_t> words_;  // sized once; SharedWindows point into it
};

}  // namespace mitpar::engine
