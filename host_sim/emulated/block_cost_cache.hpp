// The cost of translated blocks, decoded once. The engine hands in each block as Unicorn
// translates it (UC_HOOK_BLOCK: its start and size; the bytes read from the CPU's memory)
// and charges the block's cost each time it runs, instead of timing every instruction.
// Code that is reloaded must be invalidated by address range.
#pragma once

#include <cstddef>
#include <cstdint>
#include <map>
#include <span>

#include "host_sim/emulated/cycle_model.hpp"
#include "host_sim/emulated/cycles.hpp"

namespace mitpar::emulated {

struct BlockCost {
    std::uint32_t instructions = 0;
    // Execution left the block past its last instruction (a branch there not taken, or a
    // block that ends without one) or through its last instruction's transfer of control.
    Cycles fallthrough;
    Cycles taken;
    bool ends_in_transfer = false;  // the last instruction can transfer control
    std::uint32_t reads = 0;        // data accesses, as InstructionCost counts them
    std::uint32_t writes = 0;
    std::uint32_t unknown = 0;           // instructions the model had no rule for
    std::uint32_t fpu_instructions = 0;  // 68881 (coprocessor 1) general instructions
    Provenance provenance = Provenance::kManual;
};

class BlockCostCache {
  public:
    explicit BlockCostCache(CycleModel& model) : model_(model) {}

    // The cost of the block at `address` whose bytes are `code`: decoded the first time,
    // then from the cache while a block of the same size starts there.
    BlockCost block(std::uint32_t address, std::span<const std::uint8_t> code);

    // Forgets every block that overlaps [address, address + size).
    void invalidate(std::uint32_t address, std::uint32_t size);

    std::size_t size() const { return blocks_.size(); }

  private:
    struct Entry {
        std::uint32_t size;
        BlockCost cost;
    };

    BlockCost decode(std::uint32_t address, std::span<const std::uint8_t> code);

    CycleModel& model_;
    std::map<std::uint32_t, Entry> blocks_;
    std::uint32_t largest_block_ = 0;
};

}  // namespace mitpar::emulated
