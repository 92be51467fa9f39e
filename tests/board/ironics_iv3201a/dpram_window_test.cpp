#include "board/ironics_iv3201a/dpram_window.hpp"

#include <gtest/gtest.h>

namespace mitpar::board::iv3201a {
namespace {

TEST(DpramWindow, LocalWindowIsTheTopOfDramAndWordAligned) {
    const WindowAddress window = local_dpram_window();
    EXPECT_EQ(window.base + window.size, kRamBase + kRamSize);
    EXPECT_EQ(window.base % 4, 0u);
    EXPECT_EQ(window.size % 4, 0u);
    EXPECT_EQ(to_shared_window(window).word_count, window.size / 4);
}

TEST(DpramWindow, VmeWindowsDoNotShadowTheLocalMap) {
    // The A24 and A16 windows sit above DRAM and clear of the console and mailbox.
    EXPECT_GE(kVmeA24LocalBase, kRamBase + kRamSize);
    EXPECT_LE(std::uint64_t{kVmeA24LocalBase} + vme::kA24Size, std::uint64_t{kDuartBase});
    EXPECT_LE(std::uint64_t{kVmeA24LocalBase} + vme::kA24Size, std::uint64_t{mailbox::kLocalBase});
    EXPECT_GT(kVmeA16LocalBase, kDuartBase);
}

}  // namespace
}  // namespace mitpar::board::iv3201a
