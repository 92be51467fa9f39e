#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "toolchain/mitpar_load/link.hpp"
#include "toolchain/srec/image.hpp"

namespace mitpar::load {

// What the fake ROM monitor does; the defaults behave like a Motorola Bug.
struct FakeMonitorScript {
    std::string prompt = "147-Bug>";
    std::string load_command = "LO 0";
    bool silent = false;                       // never says anything
    bool echo = true;                          // echo each line it receives
    std::string record_ack;                    // sent after each good record
    std::optional<std::size_t> reject_record;  // 1-based record index to fail with a checksum
    std::optional<std::size_t> garble_echo;    // 1-based record index whose echo is corrupted
};

// An in-process ROM monitor on the master side of a pseudo-terminal. It runs only when
// pump() is called, so a test drives it in lockstep with the loader and no thread or
// clock is involved.
class FakeMonitor {
  public:
    FakeMonitor(int master_fd, FakeMonitorScript script)
        : fd_(master_fd), script_(std::move(script)) {}

    // Reads everything the loader has written and answers it.
    void pump();

    int wake_ups() const { return wake_ups_; }
    std::size_t records_received() const { return records_; }
    // Lines the loader sent after the monitor rejected a record (must stay empty).
    const std::vector<std::string>& lines_after_rejection() const { return after_rejection_; }
    const std::optional<std::string>& go_command() const { return go_command_; }
    const srec::Image& memory() const { return memory_; }

  private:
    enum class State { kCommand, kLoading, kRejected };

    void on_line(const std::string& line);
    void on_record(const std::string& line);
    void say(const std::string& text);

    int fd_;
    FakeMonitorScript script_;
    State state_ = State::kCommand;
    std::string partial_;
    int wake_ups_ = 0;
    std::size_t records_ = 0;
    std::vector<std::string> after_rejection_;
    std::optional<std::string> go_command_;
    srec::Image memory_;
};

// The loader's waiter in tests: lets the fake monitor answer, then reports whether an
// answer is waiting. "Nothing waiting" stands for the timeout passing, at once.
class PumpingWaiter : public Waiter {
  public:
    explicit PumpingWaiter(FakeMonitor& monitor) : monitor_(monitor) {}
    bool wait(int fd, short events, std::chrono::milliseconds timeout) override;
    int timeouts() const { return timeouts_; }

  private:
    FakeMonitor& monitor_;
    int timeouts_ = 0;
};

}  // namespace mitpar::load
