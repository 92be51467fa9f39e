#include "host_sim/sweep/process_pool.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <iostream>
#include <map>
#include <system_error>

namespace mitpar::sweep {
namespace {

[[noreturn]] void run_child(const std::function<int(std::size_t)>& task, std::size_t i) {
    int status = 1;
    try {
        status = task(i);
    } catch (const std::exception& e) {
        std::cerr << "task " << i << ": " << e.what() << "\n";
    }
    std::cout.flush();
    std::cerr.flush();
    std::fflush(nullptr);
    _exit(status);
}

int exit_status(int wait_status) {
    if (WIFEXITED(wait_status)) {
        return WEXITSTATUS(wait_status);
    }
    return WIFSIGNALED(wait_status) ? 128 + WTERMSIG(wait_status) : 1;
}

}  // namespace

std::size_t run_in_processes(std::size_t count, unsigned jobs,
                             const std::function<int(std::size_t)>& task,
                             const std::function<void(std::size_t)>& on_start,
                             const std::function<void(std::size_t, int)>& on_end) {
    std::map<pid_t, std::size_t> running;
    std::size_t next = 0;
    std::size_t failed = 0;
    const std::size_t width = jobs == 0 ? 1 : jobs;
    while (next < count || !running.empty()) {
        while (next < count && running.size() < width) {
            std::cout.flush();
            std::cerr.flush();
            std::fflush(nullptr);
            const pid_t pid = fork();
            if (pid < 0) {
                throw std::system_error(errno, std::generic_category(), "fork");
            }
            if (pid == 0) {
                run_child(task, next);
            }
            running.emplace(pid, next);
            on_start(next);
            ++next;
        }
        int wait_status = 0;
        const pid_t done = waitpid(-1, &wait_status, 0);
        if (done < 0) {
            if (errno == EINTR) {
                continue;
            }
            throw std::system_error(errno, std::generic_category(), "waitpid");
        }
        const auto it = running.find(done);
        if (it == running.end()) {
            continue;  // a child this pool did not start (none in mitpar-sim)
        }
        const std::size_t i = it->second;
        running.erase(it);
        const int status = exit_status(wait_status);
        failed += status != 0 ? 1 : 0;
        on_end(i, status);
    }
    return failed;
}

}  // namespace mitpar::sweep
