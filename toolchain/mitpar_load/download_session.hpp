#pragma once

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <iosfwd>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "toolchain/mitpar_load/link.hpp"
#include "toolchain/mitpar_load/monitor_dialogue.hpp"
#include "toolchain/srec/reader.hpp"

namespace mitpar::load {

// A download that failed: no prompt, wrong prompt, a rejected record, a bad echo, a
// silent monitor. Record errors start with "file:line:".
class LoadError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct SessionOptions {
    // How long the monitor may stay silent while the loader waits for it.
    std::chrono::milliseconds timeout{2000};
    bool go = false;                     // start the image after a good download
    std::size_t max_reply_bytes = 4096;  // more unexpected text than this is an error
};

struct LoadSummary {
    std::size_t records = 0;
    std::size_t data_bytes = 0;
    std::optional<std::uint32_t> started_at;
};

// The host side of the monitor dialogue: prompt, load command, one record at a time
// (each checked against the monitor's echo / acknowledgement before the next is sent),
// the load-done reply, then optionally the go command. Works over any Link.
class DownloadSession {
  public:
    DownloadSession(Link& link, const MonitorDialogue& dialogue, const SessionOptions& options,
                    std::ostream& progress)
        : link_(link), dialogue_(dialogue), options_(options), progress_(progress) {}

    // Throws LoadError; nothing is sent after a record the monitor rejects.
    LoadSummary run(const srec::SrecFile& file);

  private:
    void wait_for_prompt();
    void send_command(const std::string& command);
    void send_record(const srec::SrecFile& file, std::size_t index);
    void expect_echo(std::string_view text, const std::string& where);
    void expect(std::string_view reply, const std::string& where, const char* what);
    void check_for_error(const std::string& where);
    bool receive_more(const std::string& where, const char* what);

    Link& link_;
    const MonitorDialogue& dialogue_;
    SessionOptions options_;
    std::ostream& progress_;
    std::string pending_;  // received, not yet matched
};

// "LO 0" -> "LO 0", "GO {entry}" -> "GO 4000".
std::string expand_command(const std::string& command, std::optional<std::uint32_t> entry);

}  // namespace mitpar::load
