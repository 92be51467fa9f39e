// Any characters typed at a servo or force_io terminal, read a budget at a time (the
// first byte picks it, 1..64): the command console hands the handler exactly the lines a
// plain reading of the text gives ('\r', '\n' or "\r\n" ends one; no line end inside;
// at most LineReader::kCapacity characters, a longer one refused once, whole), skips empty
// ones, and prompts once at the start and once after every line.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "firmware/common/command_console.hpp"
#include "firmware/common/line_reader.hpp"
#include "tests/fuzz/firmware/scripted_console.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace fw = mitpar::firmware;

namespace {

constexpr const char* kPrompt = "fuzz> ";
constexpr const char* kTooLong = "error: line too long\n";

struct Expected {
    std::vector<std::string> lines;  // the handler's lines, empty ones left out
    std::size_t prompts = 1;
    std::size_t overlong = 0;
};

// The lines as the console's contract reads the text, independently of LineReader.
Expected plain_reading(std::string_view typed) {
    Expected out;
    std::string line;
    bool after_cr = false;
    for (const char c : typed) {
        if (c == '\n' && after_cr) {
            after_cr = false;
            continue;
        }
        after_cr = c == '\r';
        if (c != '\r' && c != '\n') {
            line += c;
            continue;
        }
        if (line.size() > fw::LineReader::kCapacity) {
            ++out.overlong;
        } else if (!line.empty()) {
            out.lines.push_back(line);
        }
        ++out.prompts;
        line.clear();
    }
    return out;
}

struct Handled {
    std::vector<std::string> lines;
};

void on_line(void* context, const char* line, std::size_t length) {
    MITPAR_FUZZ_CHECK(length >= 1 && length <= fw::LineReader::kCapacity);
    MITPAR_FUZZ_CHECK(line[length] == '\0');
    static_cast<Handled*>(context)->lines.emplace_back(line, length);
}

std::size_t count(const std::string& text, std::string_view word) {
    std::size_t n = 0;
    for (std::size_t at = text.find(word); at != std::string::npos; at = text.find(word, at + 1))
        ++n;
    return n;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0 || size > 4096)
        return 0;
    const std::size_t budget = 1 + data[0] % 64;
    const std::string_view typed = mitpar::fuzz::as_text(data + 1, size - 1);
    // Typed text holding the prompt's or the refusal's words would blur the counts.
    if (typed.find("fuzz>") != std::string_view::npos ||
        typed.find("error:") != std::string_view::npos)
        return 0;

    mitpar::fuzz::ScriptedConsole terminal(typed);
    Handled handled;
    fw::CommandConsole console(terminal, kPrompt, on_line, &handled);
    console.begin();
    while (!terminal.typed_all())
        console.poll(budget);
    console.poll(budget);  // nothing waiting: nothing happens

    const Expected expected = plain_reading(typed);
    MITPAR_FUZZ_CHECK(handled.lines == expected.lines);
    MITPAR_FUZZ_CHECK(count(terminal.output(), kPrompt) == expected.prompts);
    MITPAR_FUZZ_CHECK(count(terminal.output(), kTooLong) == expected.overlong);
    for (const std::string& line : handled.lines)
        MITPAR_FUZZ_CHECK(fw::CommandConsole::is(line.data(), line.size(), line.c_str()) ==
                          (line.find('\0') == std::string::npos));
    return 0;
}
