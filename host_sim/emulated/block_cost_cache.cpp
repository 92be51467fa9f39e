#include "host_sim/emulated/block_cost_cache.hpp"

namespace mitpar::emulated {

namespace {
// Opcodes 0xF2xx: coprocessor 1's general instructions (FPn arithmetic, FMOVE, FMOVEM,
// FBcc ...), whose first word's high byte says so.
constexpr std::uint8_t kFpuOpcodeHighByte = 0xF2;
}  // namespace

BlockCost BlockCostCache::block(std::uint32_t address, std::span<const std::uint8_t> code) {
    const auto size = static_cast<std::uint32_t>(code.size());
    const auto found = blocks_.find(address);
    if (found != blocks_.end() && found->second.size == size) {
        return found->second.cost;
    }
    const BlockCost cost = decode(address, code);
    blocks_.insert_or_assign(address, Entry{size, cost});
    if (size > largest_block_) {
        largest_block_ = size;
    }
    return cost;
}

void BlockCostCache::invalidate(std::uint32_t address, std::uint32_t size) {
    const std::uint64_t end = std::uint64_t{address} + size;
    // A block that starts before `address` reaches into the range only if it starts within
    // the largest block's size of it.
    const std::uint32_t from = address > largest_block_ ? address - largest_block_ : 0;
    for (auto it = blocks_.lower_bound(from); it != blocks_.end() && it->first < end;) {
        const std::uint64_t block_end = std::uint64_t{it->first} + it->second.size;
        if (block_end > address) {
            it = blocks_.erase(it);
        } else {
            ++it;
        }
    }
}

BlockCost BlockCostCache::decode(std::uint32_t address, std::span<const std::uint8_t> code) {
    BlockCost block;
    Cycles before_last;
    InstructionCost last;
    std::size_t offset = 0;
    while (offset < code.size()) {
        unsigned length = 0;
        const InstructionCost cost =
            model_.cost(code.subspan(offset), address + static_cast<std::uint32_t>(offset), length);
        before_last = block.fallthrough;
        block.fallthrough += cost.cycles;
        block.reads += cost.reads;
        block.writes += cost.writes;
        block.unknown += cost.known ? 0 : 1;
        block.provenance = weakest(block.provenance, cost.provenance);
        ++block.instructions;
        block.fpu_instructions += code[offset] == kFpuOpcodeHighByte ? 1 : 0;
        last = cost;
        offset += length;
    }
    block.taken = before_last + last.taken;
    block.ends_in_transfer = last.transfers_control;
    return block;
}

}  // namespace mitpar::emulated
