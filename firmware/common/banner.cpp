#include "firmware/common/banner.hpp"

#include <cinttypes>

#include "firmware/common/integer_printf.hpp"

namespace mitpar::firmware {

const char* version() {
    return MITPAR_VERSION;
}

void print_banner(const char* image_name, const hal::BootInfo& boot) {
    print_text("MITPAR %s image %s on %s\n", image_name, version(), boot.board_name);
    print_text("68881: %s\n", boot.fpu_present ? "present" : "absent");
    print_text("memory layout:\n");
    for (std::size_t i = 0; i < boot.region_count; ++i) {
        const hal::MemoryRegion& region = boot.regions[i];
        print_text("  %-12s 0x%08" PRIX32 "-0x%08" PRIX32 " %7" PRIu32 " bytes\n", region.name,
                   region.start, region.start + region.size - 1, region.size);
    }
}

}  // namespace mitpar::firmware
