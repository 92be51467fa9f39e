#include "tests/toolchain/mitpar_load/fake_monitor.hpp"

#include <poll.h>
#include <unistd.h>

#include <stdexcept>

#include "toolchain/srec/record.hpp"
#include "toolchain/srec/srec_error.hpp"

namespace mitpar::load {

void FakeMonitor::pump() {
    char buffer[512];
    for (;;) {
        pollfd entry{fd_, POLLIN, 0};
        if (::poll(&entry, 1, 0) != 1 || (entry.revents & POLLIN) == 0)
            return;
        const ssize_t got = ::read(fd_, buffer, sizeof buffer);
        if (got <= 0)
            return;
        for (ssize_t i = 0; i < got; ++i) {
            const char c = buffer[i];
            if (c == '\n')
                continue;
            if (c != '\r') {
                partial_ += c;
                continue;
            }
            const std::string line = std::move(partial_);
            partial_.clear();
            on_line(line);
        }
    }
}

void FakeMonitor::say(const std::string& text) {
    if (script_.silent)
        return;
    if (::write(fd_, text.data(), text.size()) != static_cast<ssize_t>(text.size()))
        throw std::runtime_error("fake monitor: short write to the pty");
}

void FakeMonitor::on_line(const std::string& line) {
    if (state_ == State::kRejected) {
        after_rejection_.push_back(line);
        return;
    }
    if (state_ == State::kLoading) {
        on_record(line);
        return;
    }
    if (line.empty()) {
        ++wake_ups_;
        say("\r\n" + script_.prompt);
        return;
    }
    say(line + "\r\n");
    if (line == script_.load_command)
        state_ = State::kLoading;
    else if (line[0] == 'G')
        go_command_ = line;
    else
        say("What?\r\n" + script_.prompt);
}

void FakeMonitor::on_record(const std::string& line) {
    ++records_;
    std::string echo;
    if (script_.echo) {
        echo = line;
        if (script_.garble_echo == records_)
            echo[echo.size() / 2] ^= 0x01;
        echo += "\r\n";
    }
    srec::Record record;
    try {
        record = srec::parse_record(line, "serial", records_);
    } catch (const srec::SrecError&) {
        script_.reject_record = records_;
    }
    if (script_.reject_record == records_) {
        // One write, as a monitor's serial output runs on from the echo into the error: two
        // writes could reach the loader's side of the pty apart (the kernel pushes them
        // later), and the loader would send the next record meanwhile.
        say(echo + "S-Record Checksum Error\r\n" + script_.prompt);
        state_ = State::kRejected;
        return;
    }
    say(echo);
    say(script_.record_ack);
    if (srec::is_data(record.type))
        memory_.add(record.address, record.data);
    if (srec::is_entry(record.type)) {
        memory_.set_entry(record.address);
        say(script_.prompt);
        state_ = State::kCommand;
    }
}

bool PumpingWaiter::wait(int fd, short events, std::chrono::milliseconds) {
    monitor_.pump();
    pollfd entry{fd, events, 0};
    if (::poll(&entry, 1, 0) == 1)
        return true;
    ++timeouts_;
    return false;
}

}  // namespace mitpar::load
