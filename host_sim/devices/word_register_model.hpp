// Base for models of D16 boards with 16-bit registers at even offsets. A long access
// is two word cycles (high word first, as a 68020 splits it on a D16 bus); a byte
// read returns its half of the word, a byte write is ignored (the DT boards decode
// word cycles only).
#pragma once

#include <cstdint>

#include "host_sim/devices/device_model.hpp"

namespace mitpar::devices {

class WordRegisterModel : public DeviceModel {
  public:
    std::uint32_t read(std::uint32_t offset, AccessSize size) final;
    void write(std::uint32_t offset, AccessSize size, std::uint32_t value) final;

  protected:
    virtual std::uint16_t read_word(std::uint32_t offset) = 0;
    virtual void write_word(std::uint32_t offset, std::uint16_t value) = 0;
};

}  // namespace mitpar::devices
