// What the board start-up hands an image: its memory layout and CPU facts, so the
// image can report them without knowing which board it runs on.
#pragma once

#include <cstddef>
#include <cstdint>

namespace mitpar::hal {

struct MemoryRegion {
    const char* name;
    std::uint32_t start;
    std::uint32_t size;
};

struct BootInfo {
    const char* board_name;
    const MemoryRegion* regions;
    std::size_t region_count;
    bool fpu_present;
};

}  // namespace mitpar::hal

// Each image defines this; the board start-up calls it once everything is set up and
// returns to the ROM monitor when it returns.
int firmware_main(const mitpar::hal::BootInfo& boot);
