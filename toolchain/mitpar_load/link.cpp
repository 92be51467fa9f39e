#include "toolchain/mitpar_load/link.hpp"

#include <fmt/format.h>
#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

namespace mitpar::load {

bool PollWaiter::wait(int fd, short events, std::chrono::milliseconds timeout) {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
        const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
            deadline - std::chrono::steady_clock::now());
        pollfd entry{fd, events, 0};
        const int ready = ::poll(&entry, 1, static_cast<int>(std::max<long>(left.count(), 0)));
        if (ready > 0)
            return true;
        if (ready == 0)
            return false;
        if (errno != EINTR)
            throw LinkError(fmt::format("poll: {}", std::strerror(errno)));
    }
}

void Link::send(std::string_view bytes) {
    while (!bytes.empty()) {
        const ssize_t written = ::write(fd_, bytes.data(), bytes.size());
        if (written > 0) {
            bytes.remove_prefix(static_cast<std::size_t>(written));
            continue;
        }
        if (written < 0 && errno != EAGAIN && errno != EINTR)
            throw LinkError(fmt::format("write to the serial port: {}", std::strerror(errno)));
        if (written < 0 && errno == EAGAIN && !waiter_.wait(fd_, POLLOUT, write_timeout_))
            throw LinkError(fmt::format(
                "the serial port accepted nothing for {} ms (flow control holding us off?)",
                write_timeout_.count()));
    }
}

std::string Link::receive(std::chrono::milliseconds idle) {
    if (!waiter_.wait(fd_, POLLIN, idle))
        return {};
    char buffer[512];
    for (;;) {
        const ssize_t got = ::read(fd_, buffer, sizeof buffer);
        if (got > 0)
            return std::string(buffer, static_cast<std::size_t>(got));
        if (got == 0)
            throw LinkError("the serial port hung up");
        if (errno == EAGAIN)
            return {};
        if (errno != EINTR)
            throw LinkError(fmt::format("read from the serial port: {}", std::strerror(errno)));
    }
}

}  // namespace mitpar::load
