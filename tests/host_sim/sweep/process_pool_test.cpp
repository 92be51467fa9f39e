// Tasks in child processes: each runs once, in its own process, and the parent hears how
// each ended (exit status, an exception, a signal).
#include "host_sim/sweep/process_pool.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <csignal>
#include <map>
#include <set>
#include <stdexcept>

namespace mitpar::sweep {
namespace {

TEST(ProcessPool, EveryTaskOnceWithItsStatus) {
    for (unsigned jobs : {1u, 3u}) {
        std::vector<std::size_t> started;
        std::map<std::size_t, int> ended;
        std::size_t most_running = 0;
        const std::size_t failed = run_in_processes(
            7, jobs, [](std::size_t i) { return static_cast<int>(i % 3); },
            [&](std::size_t i) {
                started.push_back(i);
                most_running = std::max(most_running, started.size() - ended.size());
            },
            [&](std::size_t i, int status) { ended[i] = status; });
        EXPECT_EQ(started, (std::vector<std::size_t>{0, 1, 2, 3, 4, 5, 6}));
        ASSERT_EQ(ended.size(), 7u);
        for (const auto& [i, status] : ended) {
            EXPECT_EQ(status, static_cast<int>(i % 3)) << "task " << i;
        }
        EXPECT_EQ(failed, 4u);  // 1, 2, 4, 5
        EXPECT_EQ(most_running, jobs);
    }
}

TEST(ProcessPool, TasksRunInChildrenAndCrashesEndOnlyTheirOwn) {
    const pid_t parent = ::getpid();
    std::map<std::size_t, int> ended;
    run_in_processes(
        3, 2,
        [parent](std::size_t i) -> int {
            if (::getpid() == parent) {
                return 99;  // not in a child
            }
            if (i == 1) {
                throw std::runtime_error("a task that throws");
            }
            if (i == 2) {
                std::raise(SIGKILL);
            }
            return 0;
        },
        [](std::size_t) {}, [&](std::size_t i, int status) { ended[i] = status; });
    EXPECT_EQ(ended.at(0), 0);
    EXPECT_EQ(ended.at(1), 1);
    EXPECT_EQ(ended.at(2), 128 + SIGKILL);
}

}  // namespace
}  // namespace mitpar::sweep
