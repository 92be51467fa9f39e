#pragma once
// Runs tasks in child processes, at most `jobs` at once: each task runs in a process of its
// own (fork), so two series share no memory, whatever the engine or the images hold, and
// a crash ends only its own series.

#include <cstddef>
#include <functional>

namespace mitpar::sweep {

// `task(i)` runs in a child for i in [0, count); its return value is the child's exit
// status (an exception is status 1). `on_start(i)` and `on_end(i, status)` run in the parent
// as each starts and ends (status: the exit status, or 128 + the signal that ended it).
// Returns the number of tasks whose status was not 0. Throws std::system_error if it cannot
// fork.
std::size_t run_in_processes(std::size_t count, unsigned jobs,
                             const std::function<int(std::size_t)>& task,
                             const std::function<void(std::size_t)>& on_start,
                             const std::function<void(std::size_t, int)>& on_end);

}  // namespace mitpar::sweep
