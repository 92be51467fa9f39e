#include "host_sim/emulated/rom_monitor.hpp"

#include <cctype>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "toolchain/srec/record.hpp"
#include "toolchain/srec/srec_error.hpp"

namespace mitpar::emulated {
namespace {

std::string upper(std::string_view text) {
    std::string out(text);
    for (char& c : out) {
        c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    }
    return out;
}

std::string first_word(std::string_view text) {
    const std::size_t start = text.find_first_not_of(' ');
    if (start == std::string_view::npos) {
        return {};
    }
    const std::size_t end = text.find(' ', start);
    return upper(text.substr(start, end == std::string_view::npos ? end : end - start));
}

std::string rest_after_first_word(std::string_view text) {
    const std::size_t start = text.find_first_not_of(' ');
    const std::size_t end = start == std::string_view::npos ? start : text.find(' ', start);
    if (end == std::string_view::npos) {
        return {};
    }
    const std::size_t argument = text.find_first_not_of(' ', end);
    return argument == std::string_view::npos ? std::string() : std::string(text.substr(argument));
}

std::string hex(std::uint64_t value) {
    char text[24];
    std::snprintf(text, sizeof text, "0x%08llX", static_cast<unsigned long long>(value));
    return text;
}

}  // namespace

RomMonitor::RomMonitor(load::MonitorDialogue dialogue, LoadableRam ram, RamWriter write_ram)
    : dialogue_(std::move(dialogue)),
      ram_(ram),
      write_ram_(std::move(write_ram)),
      load_word_(first_word(dialogue_.load_command)),
      go_word_(first_word(dialogue_.go_command)) {
    if (load_word_.empty() || go_word_.empty() || dialogue_.line_end.empty()) {
        throw std::invalid_argument("ROM monitor: the dialogue '" + dialogue_.name +
                                    "' needs a load command, a go command and a line end");
    }
}

void RomMonitor::receive(std::string_view bytes) {
    for (const char c : bytes) {
        if (in_monitor_) {
            on_char(c);
        }
    }
}

std::string RomMonitor::take_output() {
    return std::exchange(output_, {});
}

std::optional<std::uint32_t> RomMonitor::take_start() {
    return std::exchange(start_, std::nullopt);
}

void RomMonitor::reenter() {
    in_monitor_ = true;
    state_ = State::kCommand;
    line_.clear();
    say("\r\n");
    prompt();
}

void RomMonitor::prompt() {
    say(dialogue_.prompt);
}

void RomMonitor::on_char(char c) {
    // A line ends with the dialogue's line end (a CR); a LF after it is the terminal's.
    if (c == '\n') {
        return;
    }
    if (c == dialogue_.line_end.back()) {
        const bool echo =
            state_ == State::kLoading ? dialogue_.record_echo : dialogue_.command_echo;
        if (echo) {
            say("\r\n");
        }
        on_line(std::exchange(line_, {}));
        return;
    }
    if ((c == '\b' || c == 0x7F) && !line_.empty()) {
        line_.pop_back();
        say("\b \b");
        return;
    }
    line_ += c;
    if (echoes()) {
        output_ += c;
    }
}

void RomMonitor::on_line(const std::string& line) {
    if (state_ == State::kDiscarding) {
        const bool record = line.size() >= 2 && (line[0] == 'S' || line[0] == 's') &&
                            std::isdigit(static_cast<unsigned char>(line[1]));
        if (record) {
            if (line[1] >= '7') {
                state_ = State::kCommand;
                prompt();
            }
            return;
        }
        state_ = State::kCommand;
    }
    if (state_ == State::kLoading) {
        on_record(line);
    } else {
        on_command(line);
    }
}

void RomMonitor::on_command(const std::string& line) {
    const std::string word = first_word(line);
    if (word.empty()) {
        prompt();
    } else if (word == load_word_) {
        pending_ = {};
        record_ = 0;
        state_ = State::kLoading;
    } else if (word == go_word_) {
        go(rest_after_first_word(line));
    } else {
        fail("invalid command '" + word + "' (" + load_word_ + " loads S-records, " + go_word_ +
             " starts the image)");
    }
}

void RomMonitor::on_record(const std::string& line) {
    ++record_;
    srec::Record record;
    try {
        record = srec::parse_record(line, "console", record_);
    } catch (const srec::SrecError& error) {
        refuse_download(std::string("S-record error, nothing loaded: ") + error.what());
        return;
    }
    if (srec::is_data(record.type)) {
        const std::uint64_t end = std::uint64_t{record.address} + record.data.size();
        if (record.address < ram_.base || end > std::uint64_t{ram_.base} + ram_.size) {
            refuse_download("error in record " + std::to_string(record_) + ": " +
                            hex(record.address) + "-" + hex(end - 1) +
                            " is outside the RAM an image may use (" + hex(ram_.base) + "-" +
                            hex(std::uint64_t{ram_.base} + ram_.size - 1) + "), nothing loaded");
            return;
        }
        try {
            pending_.add(record.address, record.data);
        } catch (const std::invalid_argument&) {
            refuse_download("error in record " + std::to_string(record_) + ": " +
                            hex(record.address) + " is loaded twice, nothing loaded");
            return;
        }
    }
    if (!dialogue_.record_ack.empty()) {
        say(dialogue_.record_ack);
    }
    if (srec::is_entry(record.type)) {
        pending_.for_each_chunk([&](std::uint32_t address, std::span<const std::uint8_t> bytes) {
            write_ram_(address, bytes);
        });
        loaded_entry_ = record.address;
        ++images_loaded_;
        state_ = State::kCommand;
        say(dialogue_.load_done.empty() ? dialogue_.prompt : dialogue_.load_done);
    }
}

void RomMonitor::go(const std::string& argument) {
    std::optional<std::uint32_t> entry = loaded_entry_;
    if (!argument.empty()) {
        std::size_t used = 0;
        unsigned long value = 0;
        try {
            value = std::stoul(argument, &used, 16);
        } catch (const std::exception&) {
            used = 0;
        }
        if (used != argument.size() || value > 0xFFFFFFFFul) {
            fail("invalid address '" + argument + "' (hexadecimal)");
            return;
        }
        entry = static_cast<std::uint32_t>(value);
    }
    if (!entry) {
        fail("error: nothing loaded to start (" + load_word_ + " first)");
        return;
    }
    if (*entry < ram_.base || *entry >= ram_.base + ram_.size) {
        fail("error: start address " + hex(*entry) + " is outside the loaded RAM");
        return;
    }
    start_ = entry;
    in_monitor_ = false;
}

bool RomMonitor::echoes() const {
    switch (state_) {
        case State::kCommand:
            return dialogue_.command_echo;
        case State::kLoading:
            return dialogue_.record_echo;
        case State::kDiscarding:
            break;
    }
    return false;
}

void RomMonitor::refuse_download(const std::string& message) {
    fail(message);
    state_ = State::kDiscarding;
}

void RomMonitor::fail(const std::string& message) {
    last_error_ = message;
    state_ = State::kCommand;
    pending_ = {};
    say(message + "\r\n");
    prompt();
}

}  // namespace mitpar::emulated
