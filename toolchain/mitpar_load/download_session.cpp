#include "toolchain/mitpar_load/download_session.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <ostream>

namespace mitpar::load {

namespace {

// Shows monitor text with control characters escaped, for error messages.
std::string quoted(std::string_view text) {
    std::string out = "\"";
    for (char c : text) {
        if (c == '\r')
            out += "\\r";
        else if (c == '\n')
            out += "\\n";
        else if (c == '"')
            out += "\\\"";
        else if (static_cast<unsigned char>(c) < 0x20 || static_cast<unsigned char>(c) >= 0x7f)
            out += fmt::format("\\x{:02X}", static_cast<unsigned char>(c));
        else
            out += c;
    }
    return out + "\"";
}

std::string lower(std::string_view text) {
    std::string out(text);
    std::transform(out.begin(), out.end(), out.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return out;
}

// Line ends, spaces and XON/XOFF between replies carry no meaning.
void drop_filler(std::string& text) {
    const std::size_t start = text.find_first_not_of(" \t\r\n\x11\x13");
    text.erase(0, start == std::string::npos ? text.size() : start);
}

std::size_t data_bytes(const srec::SrecFile& file) {
    std::size_t total = 0;
    for (const auto& numbered : file.records)
        if (srec::is_data(numbered.record.type))
            total += numbered.record.data.size();
    return total;
}

}  // namespace

std::string expand_command(const std::string& command, std::optional<std::uint32_t> entry) {
    static constexpr std::string_view kEntry = "{entry}";
    const std::size_t at = command.find(kEntry);
    if (at == std::string::npos)
        return command;
    if (!entry)
        throw LoadError(
            fmt::format("go command {} needs an entry address, the image has "
                        "none",
                        quoted(command)));
    std::string out = command;
    out.replace(at, kEntry.size(), fmt::format("{:X}", *entry));
    return out;
}

bool DownloadSession::receive_more(const std::string& where, const char* what) {
    if (pending_.size() > options_.max_reply_bytes)
        throw LoadError(fmt::format("{}: expected {}, the monitor sent {} bytes of other text: {}",
                                    where, what, pending_.size(), quoted(pending_)));
    const std::string got = link_.receive(options_.timeout);
    pending_ += got;
    return !got.empty();
}

void DownloadSession::check_for_error(const std::string& where) {
    const std::string text = lower(pending_);
    for (const std::string& reply : dialogue_.error_replies) {
        const std::size_t at = text.find(lower(reply));
        if (at == std::string::npos)
            continue;
        // Read the rest of the message (to its line end or the prompt) for the report.
        while (pending_.find_first_of("\r\n", at) == std::string::npos &&
               pending_.find(dialogue_.prompt, at) == std::string::npos &&
               pending_.size() <= options_.max_reply_bytes &&
               !link_.receive(options_.timeout).empty()) {
        }
        // Report the whole line the error word is on.
        const std::size_t before = pending_.find_last_of("\r\n", at);
        const std::size_t start = before == std::string::npos ? 0 : before + 1;
        std::string message = pending_.substr(start, pending_.find_first_of("\r\n", at) - start);
        throw LoadError(fmt::format("{}: the monitor replied {}", where, quoted(message)));
    }
}

void DownloadSession::wait_for_prompt() {
    for (int attempt = 1; attempt <= dialogue_.wake_attempts; ++attempt) {
        link_.send(dialogue_.wake);
        do {
            if (pending_.find(dialogue_.prompt) != std::string::npos) {
                pending_.clear();  // banners, earlier prompts: nothing to check
                return;
            }
        } while (receive_more("waiting for the prompt", "the prompt"));
    }
    if (pending_.empty())
        throw LoadError(fmt::format(
            "no prompt: the monitor sent nothing within {} ms of each of {} wake-ups (expected "
            "{}); check the port, cable, baud rate and that the board is in its monitor",
            options_.timeout.count(), dialogue_.wake_attempts, quoted(dialogue_.prompt)));
    throw LoadError(fmt::format(
        "wrong prompt: expected {}, the monitor sent {}; if this is the right board, set "
        "'prompt' in a --monitor file",
        quoted(dialogue_.prompt), quoted(pending_)));
}

void DownloadSession::expect_echo(std::string_view text, const std::string& where) {
    for (;;) {
        check_for_error(where);
        drop_filler(pending_);
        if (pending_.starts_with(text)) {
            pending_.erase(0, text.size());
            return;
        }
        const std::size_t common = std::min(pending_.size(), text.size());
        if (pending_.compare(0, common, text, 0, common) != 0) {
            // Let the rest of the garbled line arrive so the report shows all of it.
            while (pending_.find_first_of("\r\n") == std::string::npos &&
                   receive_more(where, "an echo")) {
            }
            throw LoadError(fmt::format(
                "{}: echo mismatch: sent {}, the monitor echoed {}", where, quoted(text),
                quoted(pending_.substr(0, pending_.find_first_of("\r\n")))));
        }
        if (!receive_more(where, "an echo"))
            throw LoadError(fmt::format("{}: no echo within {} ms (sent {}, received {})", where,
                                        options_.timeout.count(), quoted(text), quoted(pending_)));
    }
}

void DownloadSession::expect(std::string_view reply, const std::string& where, const char* what) {
    for (;;) {
        check_for_error(where);
        const std::size_t at = pending_.find(reply);
        if (at != std::string::npos) {
            pending_.erase(0, at + reply.size());
            return;
        }
        if (!receive_more(where, what))
            throw LoadError(fmt::format("{}: no {} ({}) within {} ms (received {})", where, what,
                                        quoted(reply), options_.timeout.count(), quoted(pending_)));
    }
}

void DownloadSession::send_command(const std::string& command) {
    const std::string where = fmt::format("command {}", quoted(command));
    link_.send(command + dialogue_.line_end);
    if (dialogue_.command_echo)
        expect_echo(command, where);
}

void DownloadSession::send_record(const srec::SrecFile& file, std::size_t index) {
    const auto& numbered = file.records[index];
    const std::string text = srec::format_record(numbered.record);
    const std::string where = fmt::format("{}:{}: record {} of {}", file.name, numbered.line,
                                          index + 1, file.records.size());
    // A rejection that arrived after the previous record's echo belongs to that record;
    // catch it before sending more.
    check_for_error(index == 0
                        ? where
                        : fmt::format("{}:{}: after record {} of {}", file.name,
                                      file.records[index - 1].line, index, file.records.size()));
    link_.send(text + dialogue_.line_end);
    if (dialogue_.record_echo)
        expect_echo(text, where);
    if (!dialogue_.record_ack.empty())
        expect(dialogue_.record_ack, where, "acknowledgement");
}

LoadSummary DownloadSession::run(const srec::SrecFile& file) {
    if (file.records.empty())
        throw LoadError(fmt::format("{}: no records to send", file.name));
    std::optional<std::uint32_t> entry;
    for (const auto& numbered : file.records)
        if (srec::is_entry(numbered.record.type))
            entry = numbered.record.address;
    const std::string go = options_.go ? expand_command(dialogue_.go_command, entry) : "";

    wait_for_prompt();
    send_command(dialogue_.load_command);

    LoadSummary summary;
    const std::size_t total_bytes = data_bytes(file);
    for (std::size_t i = 0; i < file.records.size(); ++i) {
        send_record(file, i);
        ++summary.records;
        if (srec::is_data(file.records[i].record.type))
            summary.data_bytes += file.records[i].record.data.size();
        progress_ << fmt::format("\rmitpar-load: {}/{} records, {}/{} bytes", summary.records,
                                 file.records.size(), summary.data_bytes, total_bytes)
                  << std::flush;
    }
    progress_ << "\n";
    if (!dialogue_.load_done.empty())
        expect(dialogue_.load_done,
               fmt::format("{}:{}: after the last record", file.name, file.records.back().line),
               "load-done reply");
    if (options_.go) {
        send_command(go);
        summary.started_at = entry;
        progress_ << fmt::format("mitpar-load: sent {}", quoted(go)) << "\n";
    }
    return summary;
}

}  // namespace mitpar::load
