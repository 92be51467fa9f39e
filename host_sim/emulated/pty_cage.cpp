#include "host_sim/emulated/pty_cage.hpp"

#include <fcntl.h>
#include <stdlib.h>
#include <termios.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>

namespace mitpar::emulated {
namespace {

std::runtime_error pty_error(const char* what, hal::BoardId board) {
    return std::runtime_error(std::string("pty cage: ") + what + " for the " +
                              hal::to_string(board) + " console: " + std::strerror(errno));
}

}  // namespace

PtyCage::PtyCage(const plant::PlantConfig& plant, std::uint64_t seed) : cage_(plant, seed) {
    try {
        for (unsigned b = 0; b < hal::kBoardCount; ++b) {
            const auto board = static_cast<hal::BoardId>(b);
            Console& console = consoles_[b];
            console.master = ::posix_openpt(O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
            if (console.master < 0 || ::grantpt(console.master) != 0 ||
                ::unlockpt(console.master) != 0) {
                throw pty_error("cannot create a pseudo-terminal", board);
            }
            const char* name = ::ptsname(console.master);
            if (name == nullptr) {
                throw pty_error("no slave name", board);
            }
            console.slave_path = name;
            console.slave = ::open(name, O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
            termios raw{};
            if (console.slave < 0 || ::tcgetattr(console.slave, &raw) != 0) {
                throw pty_error("cannot open the slave", board);
            }
            ::cfmakeraw(&raw);
            if (::tcsetattr(console.slave, TCSANOW, &raw) != 0) {
                throw pty_error("cannot set raw mode", board);
            }
            cage_.start_in_monitor(board);
        }
    } catch (...) {
        close_all();
        throw;
    }
}

PtyCage::~PtyCage() {
    close_all();
}

void PtyCage::close_all() {
    for (Console& console : consoles_) {
        for (int* fd : {&console.slave, &console.master}) {
            if (*fd >= 0) {
                ::close(*fd);
                *fd = -1;
            }
        }
    }
}

void PtyCage::pump() {
    for (unsigned b = 0; b < hal::kBoardCount; ++b) {
        take_input(static_cast<hal::BoardId>(b));
    }
    cage_.run_for(EmulatedCage::kQuantum);
    for (unsigned b = 0; b < hal::kBoardCount; ++b) {
        send_output(static_cast<hal::BoardId>(b));
    }
}

void PtyCage::take_input(hal::BoardId board) {
    const int master = consoles_[hal::index_of(board)].master;
    char buffer[512];
    for (;;) {
        const ssize_t got = ::read(master, buffer, sizeof buffer);
        if (got > 0) {
            cage_.receive(board, std::string_view(buffer, static_cast<std::size_t>(got)));
            continue;
        }
        if (got < 0 && errno == EINTR) {
            continue;
        }
        return;  // EAGAIN: nothing waiting
    }
}

void PtyCage::send_output(hal::BoardId board) {
    Console& console = consoles_[hal::index_of(board)];
    console.unsent += cage_.take_console_output(board);
    while (!console.unsent.empty()) {
        const ssize_t written =
            ::write(console.master, console.unsent.data(), console.unsent.size());
        if (written > 0) {
            console.unsent.erase(0, static_cast<std::size_t>(written));
            continue;
        }
        if (written < 0 && errno == EINTR) {
            continue;
        }
        break;  // EAGAIN: the slave's buffer is full until its reader takes some
    }
    if (console.unsent.size() > kMaxUnsent) {
        console.unsent.erase(0, console.unsent.size() - kMaxUnsent);
    }
}

}  // namespace mitpar::emulated
