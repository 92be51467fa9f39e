// A processor board's ROM monitor as the emulated cage models it: what the board does at
// its console before an image runs, in the dialogue mitpar-load speaks
// (toolchain/mitpar_load/monitor_dialogue.hpp; the Motorola Bug family's by default): it
// prompts, takes S-records after the load command and starts the image with the go
// command. Characters are echoed as they come, as a terminal user expects and as the
// loader's echo check reads them.
//
// A download is held aside until its termination record and only then written to RAM,
// whole: a record that does not parse (non-hex, length, checksum), data outside the RAM
// an image may use, or a go with nothing loaded gets the monitor's error and its prompt;
// the board stays in the monitor and RAM is as it was. The rest of a refused download
// (a file sent by hand runs on) is passed over up to its termination record.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "toolchain/mitpar_load/monitor_dialogue.hpp"
#include "toolchain/srec/image.hpp"

namespace mitpar::emulated {

class RomMonitor {
  public:
    // Where an image may load: the board's RAM above what the monitor keeps for itself.
    struct LoadableRam {
        std::uint32_t base;
        std::uint32_t size;
    };
    using RamWriter = std::function<void(std::uint32_t address, std::span<const std::uint8_t>)>;

    RomMonitor(load::MonitorDialogue dialogue, LoadableRam ram, RamWriter write_ram);

    // What the terminal sent, in order; the monitor's replies queue for take_output().
    void receive(std::string_view bytes);
    std::string take_output();

    // The entry address of the go that started the image, once: the board has left the
    // monitor and its CPU runs from there.
    std::optional<std::uint32_t> take_start();
    bool in_monitor() const { return in_monitor_; }
    // The image came back (its exit through the monitor's return call): the prompt again.
    void reenter();

    std::size_t images_loaded() const { return images_loaded_; }
    const std::string& last_error() const { return last_error_; }

  private:
    // kDiscarding: the rest of a refused download is passed over, quietly, up to its
    // termination record.
    enum class State { kCommand, kLoading, kDiscarding };

    void on_char(char c);
    void on_line(const std::string& line);
    void on_command(const std::string& line);
    void on_record(const std::string& line);
    void go(const std::string& argument);
    void fail(const std::string& message);
    void refuse_download(const std::string& message);
    bool echoes() const;
    void say(std::string_view text) { output_ += text; }
    void prompt();

    load::MonitorDialogue dialogue_;
    LoadableRam ram_;
    RamWriter write_ram_;
    std::string load_word_;  // the first word of the dialogue's commands, upper case
    std::string go_word_;

    State state_ = State::kCommand;
    bool in_monitor_ = true;
    std::string line_;
    std::string output_;
    srec::Image pending_;     // the download under way
    std::size_t record_ = 0;  // records of the download so far
    std::optional<std::uint32_t> loaded_entry_;
    std::optional<std::uint32_t> start_;
    std::size_t images_loaded_ = 0;
    std::string last_error_;
};

}  // namespace mitpar::emulated
