// mitpar-boot IMAGE.srec: runs an image on the 68020 boot harness and prints what it
// wrote to its console, then how it stopped. For looking at a build without a cage.
#include <CLI/CLI.hpp>

#include <cstdio>
#include <exception>
#include <string>

#include "toolchain/boot_harness/boot_harness.hpp"
#include "toolchain/srec/reader.hpp"

namespace {

const char* describe(mitpar::toolchain::BootStop stop) {
    using mitpar::toolchain::BootStop;
    switch (stop) {
        case BootStop::kReturnedToMonitor:
            return "returned to the monitor";
        case BootStop::kMonitorCaughtVector:
            return "the monitor caught a vector";
        case BootStop::kInstructionLimit:
            return "instruction limit reached";
        case BootStop::kCpuStopped:
            return "CPU stopped";
        case BootStop::kEmulationError:
            return "emulation error";
    }
    return "unknown";
}

}  // namespace

int main(int argc, char** argv) {
    CLI::App app{"Run an IV-3201A S-record image on a minimal 68020 + 68881 harness"};
    std::string image_path;
    std::uint64_t limit = 50'000'000;
    app.add_option("image", image_path, "S-record image")->required()->check(CLI::ExistingFile);
    app.add_option("--instructions", limit, "stop after this many instructions");
    CLI11_PARSE(app, argc, argv);

    try {
        const auto image = mitpar::srec::read_image_file(image_path);
        if (!image.entry()) {
            std::fprintf(stderr, "mitpar-boot: %s has no start address\n", image_path.c_str());
            return 2;
        }
        mitpar::toolchain::BootHarness harness;
        image.for_each_chunk([&](std::uint32_t address, std::span<const std::uint8_t> bytes) {
            harness.load(address, bytes);
        });
        const auto result = harness.run(*image.entry(), limit);
        std::fwrite(result.console.data(), 1, result.console.size(), stdout);
        std::fprintf(stderr, "mitpar-boot: %s at PC 0x%08X", describe(result.stop), result.pc);
        if (result.stop == mitpar::toolchain::BootStop::kMonitorCaughtVector) {
            std::fprintf(stderr, " (vector %u)", result.vector);
        }
        if (!result.error.empty()) {
            std::fprintf(stderr, ": %s", result.error.c_str());
        }
        std::fprintf(stderr, "\n");
        return result.stop == mitpar::toolchain::BootStop::kReturnedToMonitor ? 0 : 1;
    } catch (const std::exception& error) {
        std::fprintf(stderr, "mitpar-boot: %s\n", error.what());
        return 2;
    }
}
