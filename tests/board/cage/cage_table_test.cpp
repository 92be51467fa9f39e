// The cage's table: where each board answers on VMEbus and how every CPU reaches it.
#include "board/cage/cage_table.hpp"

#include <gtest/gtest.h>

namespace mitpar::board::cage {
namespace {

using hal::BoardId;
using iv3201a::WindowAddress;

using hal::kBoards;

TEST(CageTable, DpramWindowsAreDisjointInA24AndReachedThroughTheA24Window) {
    for (BoardId a : kBoards) {
        const WindowAddress vme_window = vme_dpram_window(a);
        EXPECT_LE(vme_window.base + vme_window.size, vme::kA24Size);
        EXPECT_EQ(peer_dpram_window(a).base, iv3201a::kVmeA24LocalBase + vme_window.base);
        EXPECT_EQ(peer_dpram_window(a).size, iv3201a::kDpramWindowSize);
        for (BoardId b : kBoards) {
            if (a == b) {
                continue;
            }
            const WindowAddress other = vme_dpram_window(b);
            EXPECT_TRUE(vme_window.base + vme_window.size <= other.base ||
                        other.base + other.size <= vme_window.base);
        }
    }
}

TEST(CageTable, TheMemoryBoardSitsBelowTheDpramWindowsInA24) {
    for (BoardId board : kBoards) {
        EXPECT_LE(kMemoryBoardA24Base + kMemoryBoardSize, vme_dpram_window(board).base);
    }
    EXPECT_EQ(kMemoryBoardWindow.base, iv3201a::kVmeA24LocalBase + kMemoryBoardA24Base);
}

TEST(CageTable, EveryCpuRingsEachBoardAtItsJumperedMailbox) {
    const iv3201a::MailboxConfig config = mailbox_config();
    for (BoardId board : kBoards) {
        EXPECT_EQ(config.ring_address[hal::index_of(board)],
                  iv3201a::kVmeA16LocalBase + kMailboxA16Address[hal::index_of(board)]);
    }
}

}  // namespace
}  // namespace mitpar::board::cage
