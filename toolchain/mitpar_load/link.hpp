#pragma once

#include <chrono>
#include <stdexcept>
#include <string>
#include <string_view>

namespace mitpar::load {

// The one place the loader meets time: wait until fd is ready for `events` (POLLIN or
// POLLOUT) or `timeout` passes. Tests inject a waiter that runs a fake monitor and
// treats "nothing pending" as the timeout, so no test depends on the wall clock.
class Waiter {
  public:
    virtual ~Waiter() = default;
    virtual bool wait(int fd, short events, std::chrono::milliseconds timeout) = 0;
};

// poll(2) with a real timeout, for real serial ports.
class PollWaiter : public Waiter {
  public:
    bool wait(int fd, short events, std::chrono::milliseconds timeout) override;
};

class LinkError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

// Byte stream to the monitor over a non-blocking fd.
class Link {
  public:
    Link(int fd, Waiter& waiter, std::chrono::milliseconds write_timeout)
        : fd_(fd), waiter_(waiter), write_timeout_(write_timeout) {}

    // Writes everything; throws LinkError if the port stays blocked (flow control held
    // off) for longer than the write timeout, or on an I/O error.
    void send(std::string_view bytes);
    // Whatever arrives within `idle`; empty if the monitor stayed silent that long.
    // Throws LinkError on an I/O error or hang-up.
    std::string receive(std::chrono::milliseconds idle);

  private:
    int fd_;
    Waiter& waiter_;
    std::chrono::milliseconds write_timeout_;
};

}  // namespace mitpar::load
