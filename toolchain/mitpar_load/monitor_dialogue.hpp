#pragma once

#include <string>
#include <vector>

namespace mitpar::load {

// Everything the loader assumes about a ROM monitor, in one replaceable table. The
// default is the Motorola Bug family (LO / G); the Ironics IV-3201A monitor's
// commands are unknown, so a lab engineer overrides this from a TOML file
// (see monitors/motorola_bug.toml) instead of recompiling.
struct MonitorDialogue {
    std::string name = "motorola-bug";
    std::string wake = "\r";  // sent to make the monitor print its prompt
    int wake_attempts = 3;
    std::string prompt = "Bug>";        // substring that means "ready for a command"
    std::string load_command = "LO 0";  // starts an S-record download
    std::string go_command = "G";       // "{entry}" is replaced by the entry address in hex
    std::string line_end = "\r";        // ends each command and each record
    bool command_echo = true;           // the monitor echoes command lines
    bool record_echo = true;            // the monitor echoes each record (paces the download)
    std::string record_ack;             // reply after each accepted record; empty: none
    std::string load_done = "Bug>";     // reply after the termination record; empty: none
    // Case-insensitive substrings that mean the monitor refused something.
    std::vector<std::string> error_replies = {"checksum", "error", "invalid", "non-hex"};

    bool operator==(const MonitorDialogue&) const = default;
};

// Reads a dialogue table from TOML. Keys not in the file keep the Motorola default;
// an unknown key or a wrong type throws std::runtime_error naming the file and key.
MonitorDialogue load_dialogue(const std::string& path);
MonitorDialogue parse_dialogue(const std::string& toml_text, const std::string& source);

}  // namespace mitpar::load
