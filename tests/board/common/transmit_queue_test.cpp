#include "board/common/transmit_queue.hpp"

#include <gtest/gtest.h>

#include <string>

namespace mitpar::board {
namespace {

std::string drain(TransmitQueue<8>& queue, std::size_t most) {
    std::string out;
    for (; !queue.empty() && out.size() < most; queue.pop()) {
        out += queue.front();
    }
    return out;
}

TEST(TransmitQueue, KeepsOrderAcrossTheWrapAndRefusesWhatDoesNotFit) {
    TransmitQueue<8> queue;
    EXPECT_TRUE(queue.empty());
    EXPECT_EQ(queue.room(), 8u);
    EXPECT_EQ(queue.push("abcde", 5), 5u);
    EXPECT_EQ(drain(queue, 3), "abc");
    EXPECT_EQ(queue.push("fghijkl", 7), 6u);  // two left in, six of room: 'l' refused
    EXPECT_EQ(queue.room(), 0u);
    EXPECT_EQ(queue.push("m", 1), 0u);
    EXPECT_EQ(queue.size(), 8u);
    EXPECT_EQ(drain(queue, 100), "defghijk");
    EXPECT_TRUE(queue.empty());
    EXPECT_EQ(queue.room(), 8u);
}

}  // namespace
}  // namespace mitpar::board
