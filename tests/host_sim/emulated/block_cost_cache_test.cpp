#include "host_sim/emulated/block_cost_cache.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

namespace mitpar::emulated {
namespace {

// MOVE.L D0,D1; ADD.L (A0)+,D0; BNE.S *-4
const std::vector<std::uint8_t> kLoop = {0x22, 0x00, 0xD0, 0x98, 0x66, 0xFA};
// MOVEQ #1,D0; MOVEQ #2,D1; NOP (as long as kLoop)
const std::vector<std::uint8_t> kOther = {0x70, 0x01, 0x72, 0x02, 0x4E, 0x71};

class BlockCostCacheTest : public ::testing::Test {
  protected:
    CycleModel model_;
    BlockCostCache cache_{model_};
};

TEST_F(BlockCostCacheTest, BlockIsTheSumOfItsInstructions) {
    const BlockCost block = cache_.block(0x10000, kLoop);
    EXPECT_EQ(block.instructions, 3u);
    // Falling through: MOVE 0/2/3 + ADD (A0)+ 4/6/7 + BNE.S not taken 1/4/5 = 5/12/15.
    EXPECT_EQ(block.fallthrough, (Cycles{5, 12, 15}));
    // Branching back: 0/2/3 + 4/6/7 + BNE.S taken 3/6/9 = 7/14/19.
    EXPECT_EQ(block.taken, (Cycles{7, 14, 19}));
    EXPECT_TRUE(block.ends_in_transfer);
    EXPECT_EQ(block.reads, 1u);
    EXPECT_EQ(block.writes, 0u);
    EXPECT_EQ(block.unknown, 0u);
}

TEST_F(BlockCostCacheTest, BlockIsDecodedOnceWhileItStays) {
    const BlockCost first = cache_.block(0x10000, kLoop);
    // Other bytes of the same size at the same address: the cached block answers (the
    // engine hands in a block only when Unicorn translates it).
    const BlockCost again = cache_.block(0x10000, kOther);
    EXPECT_EQ(again.fallthrough, first.fallthrough);
    EXPECT_EQ(cache_.size(), 1u);
}

TEST_F(BlockCostCacheTest, ReloadedCodeIsDecodedAgainAfterInvalidation) {
    const BlockCost loop = cache_.block(0x10000, kLoop);
    cache_.invalidate(0x10000, 0x100);
    EXPECT_EQ(cache_.size(), 0u);
    const BlockCost other = cache_.block(0x10000, kOther);
    // MOVEQ 0/2/3 + MOVEQ 0/2/3 + NOP: a different cost from the loop's.
    EXPECT_NE(other.fallthrough, loop.fallthrough);
    EXPECT_FALSE(other.ends_in_transfer);
}

TEST_F(BlockCostCacheTest, RetranslatedBlockOfAnotherSizeIsDecodedAgain) {
    cache_.block(0x10000, kLoop);
    const std::vector<std::uint8_t> shorter(kLoop.begin(), kLoop.begin() + 2);
    const BlockCost block = cache_.block(0x10000, shorter);
    EXPECT_EQ(block.instructions, 1u);
    EXPECT_EQ(block.fallthrough, (Cycles{0, 2, 3}));
}

TEST_F(BlockCostCacheTest, InvalidationForgetsOnlyOverlappingBlocks) {
    cache_.block(0x10000, kLoop);   // 0x10000-0x10005
    cache_.block(0x10006, kOther);  // 0x10006-0x1000B, ends where the range below begins
    cache_.block(0x20000, kLoop);
    // A range starting inside the first block removes it, though the block starts before.
    cache_.invalidate(0x10004, 2);
    EXPECT_EQ(cache_.size(), 2u);
    // A range that only touches a block's end leaves it.
    cache_.invalidate(0x1000C, 0x10);
    EXPECT_EQ(cache_.size(), 2u);
    cache_.invalidate(0x1FFFF, 2);
    EXPECT_EQ(cache_.size(), 1u);
}

TEST_F(BlockCostCacheTest, UnknownInstructionsAreCounted) {
    // $A000 (line A); NOP
    const BlockCost block =
        cache_.block(0x10000, std::vector<std::uint8_t>{0xA0, 0x00, 0x4E, 0x71});
    EXPECT_EQ(block.instructions, 2u);
    EXPECT_EQ(block.unknown, 1u);
    EXPECT_EQ(block.provenance, Provenance::kEstimated);
}

}  // namespace
}  // namespace mitpar::emulated
