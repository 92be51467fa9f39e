// newlib's system calls, retargeted to the board: stdout/stderr/stdin on the console,
// a bounded heap for newlib's own start-up allocations, exit back to the monitor.
#include <sys/stat.h>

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

extern "C" {

void* _sbrk(std::ptrdiff_t increment) {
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

int _write(int fd, const char* data, int length) {
    if (fd != 1 && fd != 2) {
        errno = EBADF;
        return -1;
    }
    auto& console = mitpar::board::iv3201a::console();
    for (int i = 0; i < length; ++i) {
        if (data[i] == '\n') {
            console.put('\r');
        }
        console.put(data[i]);
    }
    return length;
}

int _read(int fd, char* data, int length) {
    if (fd != 0) {
        errno = EBADF;
        return -1;
    }
    if (length <= 0) {
        return 0;
    }
    // Blocking, one character at a time: stdin is the operator's terminal.
    auto& console = mitpar::board::iv3201a::console();
    while (!console.try_get(data[0])) {
    }
    return 1;
}

int _close(int) {
    return -1;
}

int _fstat(int, struct stat* status) {
    status->st_mode = S_IFCHR;
    return 0;
}

int _isatty(int fd) {
    return fd >= 0 && fd <= 2 ? 1 : 0;
}

int _lseek(int, int, int) {
    return 0;
}

int _getpid() {
    return 1;
}

int _kill(int, int) {
    mitpar::board::iv3201a::fatal_stop("abort() called");
}

[[noreturn]] void _exit(int) {
    mitpar::board::iv3201a::enter_safe_state();
    board_return_to_monitor();
}

}  // extern "C"
