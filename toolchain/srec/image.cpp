#include "toolchain/srec/image.hpp"

#include <fmt/format.h>

#include <stdexcept>

namespace mitpar::srec {

namespace {
constexpr std::uint64_t kAddressSpace = std::uint64_t{1} << 32;

std::uint64_t end_of(const std::pair<const std::uint32_t, std::vector<std::uint8_t>>& chunk) {
    return std::uint64_t{chunk.first} + chunk.second.size();
}
}  // namespace

std::optional<std::uint32_t> Image::first_overlap(std::uint32_t address, std::uint64_t size) const {
    if (size == 0)
        return std::nullopt;
    const std::uint64_t end = std::uint64_t{address} + size;
    auto next = chunks_.upper_bound(address);
    if (next != chunks_.begin()) {
        auto prev = std::prev(next);
        if (end_of(*prev) > address)
            return address;
    }
    if (next != chunks_.end() && next->first < end)
        return next->first;
    return std::nullopt;
}

void Image::add(std::uint32_t address, std::span<const std::uint8_t> bytes) {
    if (bytes.empty())
        return;
    const std::uint64_t end = std::uint64_t{address} + bytes.size();
    if (end > kAddressSpace)
        throw std::invalid_argument(
            fmt::format("data at 0x{:X} ({} bytes) passes the top of the 32-bit address space",
                        address, bytes.size()));
    if (auto at = first_overlap(address, bytes.size()))
        throw std::invalid_argument(fmt::format("data at 0x{:X} is already set", *at));

    auto next = chunks_.upper_bound(address);
    std::vector<std::uint8_t>* target = nullptr;
    if (next != chunks_.begin()) {
        auto prev = std::prev(next);
        if (end_of(*prev) == address)
            target = &prev->second;
    }
    if (target == nullptr)
        target = &chunks_[address];
    target->insert(target->end(), bytes.begin(), bytes.end());
    if (next != chunks_.end() && next->first == end) {
        target->insert(target->end(), next->second.begin(), next->second.end());
        chunks_.erase(next);
    }
}

void Image::for_each_chunk(const ChunkVisitor& visit) const {
    for (const auto& [address, bytes] : chunks_)
        visit(address, bytes);
}

std::size_t Image::size_bytes() const {
    std::size_t total = 0;
    for (const auto& chunk : chunks_)
        total += chunk.second.size();
    return total;
}

std::uint32_t Image::lowest_address() const {
    return chunks_.empty() ? 0 : chunks_.begin()->first;
}

std::uint64_t Image::end_address() const {
    return chunks_.empty() ? 0 : end_of(*chunks_.rbegin());
}

}  // namespace mitpar::srec
