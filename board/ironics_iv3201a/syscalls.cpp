// newlib's system calls, retargeted to the board: stdout/stderr/stdin on the console,
// a bounded heap for newlib's own start-up allocations, exit back to the monitor.
#include <signal.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstddef>

#include "board/ironics_iv3201a/runtime.hpp"

#undef errno
extern "C" int errno;

extern "C" {
extern char __heap_start[], __heap_end[];
}

namespace mitpar::board::iv3201a {
namespace {
char* heap_top = __heap_start;
bool heap_sealed = false;
unsigned refused_allocations = 0;
}  // namespace

void seal_heap() {
    heap_sealed = true;
}
unsigned heap_refusals() {
    return refused_allocations;
}

}  // namespace mitpar::board::iv3201a

// newlib is configured for m68k-elf with MISSING_SYSCALL_NAMES: its reentrant wrappers
// call the plain POSIX names (write, sbrk, ...), so those are what the board supplies.
extern "C" {

void* sbrk(std::ptrdiff_t increment) {
    using namespace mitpar::board::iv3201a;
    if (heap_sealed || increment > __heap_end - heap_top || heap_top + increment < __heap_start) {
        ++refused_allocations;
        errno = ENOMEM;
        return reinterpret_cast<void*>(-1);
    }
    char* previous = heap_top;
    heap_top += increment;
    return previous;
}

_ssize_t write(int fd, const void* buffer, std::size_t length) {
    if (fd != 1 && fd != 2) {
        errno = EBADF;
        return -1;
    }
    // Synchronous: stdio is start-up's and the last resort's; the background's replies go
    // through hal::Console, which never waits.
    mitpar::board::iv3201a::console().write_now(static_cast<const char*>(buffer), length);
    return static_cast<_ssize_t>(length);
}

_ssize_t read(int fd, void* buffer, std::size_t length) {
    if (fd != 0) {
        errno = EBADF;
        return -1;
    }
    if (length == 0) {
        return 0;
    }
    // Blocking, one character at a time: stdin is the operator's terminal.
    auto& console = mitpar::board::iv3201a::console();
    char* data = static_cast<char*>(buffer);
    while (!console.try_get(data[0])) {
    }
    return 1;
}

int close(int) {
    errno = EBADF;
    return -1;
}

int fstat(int, struct stat* status) {
    status->st_mode = S_IFCHR;
    return 0;
}

int isatty(int fd) {
    return fd >= 0 && fd <= 2 ? 1 : 0;
}

off_t lseek(int, off_t, int) {
    return 0;
}

pid_t getpid() {
    return 1;
}

int kill(pid_t, int) {
    mitpar::board::iv3201a::fatal_stop("abort() called");
}

[[noreturn]] void _exit(int) {
    mitpar::board::iv3201a::enter_safe_state();
    board_return_to_monitor();
}

}  // extern "C"
