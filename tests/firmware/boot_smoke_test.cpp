// Boot smoke test: each cross-built image, loaded from its S-records into the 68020
// harness as the monitor's LO would, starts from its entry point, prints its banner
// through newlib and the console driver, and returns to the monitor.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "toolchain/boot_harness/boot_harness.hpp"
#include "toolchain/srec/reader.hpp"

namespace mitpar {
namespace {

constexpr std::uint64_t kInstructionLimit = 5'000'000;

// Product images are built in firmware/, test images beside their tests.
std::filesystem::path image_path(const std::string& name) {
    const std::filesystem::path build(MITPAR_M68K_BUILD_DIR);
    if (name == "boot_check") {
        return build / "tests/firmware/boot_check/boot_check.srec";
    }
    return build / "firmware" / (name + ".srec");
}

toolchain::BootResult boot(const std::string& name) {
    const auto path = image_path(name);
    if (!std::filesystem::exists(path)) {
        ADD_FAILURE() << path << " is missing: cross-build the images first (./mitpar firmware)";
        return {};
    }
    const srec::Image image = srec::read_image_file(path.string());
    toolchain::BootHarness harness;
    image.for_each_chunk([&](std::uint32_t address, std::span<const std::uint8_t> bytes) {
        harness.load(address, bytes);
    });
    return harness.run(*image.entry(), kInstructionLimit);
}

class ProductImage : public ::testing::TestWithParam<std::string> {};

TEST_P(ProductImage, BootsPrintsItsBannerAndReturnsToTheMonitor) {
    const std::string name = GetParam();
    const toolchain::BootResult result = boot(name);
    EXPECT_EQ(result.stop, toolchain::BootStop::kReturnedToMonitor) << result.console;
    EXPECT_NE(result.console.find("MITPAR " + name + " image "), std::string::npos)
        << result.console;
    EXPECT_NE(result.console.find("68881: present"), std::string::npos) << result.console;
    EXPECT_NE(result.console.find("DPRAM window 0x000F0000-0x000FFFFF"), std::string::npos)
        << result.console;
    EXPECT_NE(result.console.find("image finished (status 0)"), std::string::npos)
        << result.console;
    EXPECT_EQ(result.exceptions_taken, 0u) << result.console;
}

INSTANTIATE_TEST_SUITE_P(Images, ProductImage, ::testing::Values("servo", "force_io", "learner"));

TEST(BootCheckImage, StaticConstructorsNewlibMathsAndFloatPrintfRunOnThe68881) {
    const toolchain::BootResult result = boot("boot_check");
    EXPECT_NE(result.console.find("static constructor ran: 42"), std::string::npos)
        << result.console;
    EXPECT_NE(result.console.find("boot_check on Ironics IV-3201A, 68881 present"),
              std::string::npos)
        << result.console;
    EXPECT_NE(result.console.find("sqrt(2) = 1.414214"), std::string::npos) << result.console;
    EXPECT_NE(result.console.find("size_t 4"), std::string::npos) << result.console;
}

TEST(BootCheckImage, IllegalInstructionReachesTheDefaultHandlerWithItsVectorAndPc) {
    const toolchain::BootResult result = boot("boot_check");
    const std::string marker = "illegal instruction at 0x";
    const auto at = result.console.find(marker);
    ASSERT_NE(at, std::string::npos) << result.console;
    const std::string address = result.console.substr(at + marker.size(), 8);

    EXPECT_NE(result.console.find("*** unhandled exception: vector 4 (illegal instruction) PC 0x" +
                                  address),
              std::string::npos)
        << result.console;
    EXPECT_EQ(result.console.find("not reached"), std::string::npos) << result.console;
    EXPECT_EQ(result.exceptions_taken, 1u);
    EXPECT_EQ(result.stop, toolchain::BootStop::kReturnedToMonitor) << result.console;
}

}  // namespace
}  // namespace mitpar
