// The learner's operator terminal, like the original pseudo-terminals: one command per
// line, every reply ends with the prompt, so a host program (mitpar-sim) drives it exactly
// as a user at the board's terminal does. Characters are not echoed (the terminal does).
//
//   status              series state, assembly, branch, table, last outcome, PI1/PI2
//   start N             run N assemblies (1..10000)
//   stop                end the running assembly (aborted, operator) and the series, or
//                       the running probe approach and the probe
//   probe N             the §4.1 state-resolution probe: N approaches (1..100) down the
//                       NAP to the force limit, each started like an assembly and
//                       withdrawn after it; each approach's records go to the assembly log
//   probe results       the running (or last) probe's results, one line per approach:
//                       approach, outcome, step, Z, Fx Fz Fθ, ΔFx/ΔZ ΔFz/ΔZ ΔFθ/ΔZ
//   set                 list every key with its value and allowed range
//   set KEY VALUE       change one key (config_keys.hpp); refused while a series runs
//                       unless the key is live
//   table dump          the table as Figure 2.5 rows, then a line `end`
//   table load          Figure 2.5 rows up to a line `end` (prompt "table> "); the table
//                       is replaced only if every row is good, and saved
//   exit                leave the image for the ROM monitor (on the board:
//                       firmware/common/board_image.hpp); refused while a series runs
//   help                the list above
//
// Every refusal starts with "error: " and leaves the learner's state as it was.
//
// Nothing here waits for the transmitter (hal/console.hpp). A reply of a few lines is
// written at once: a line is read only while the console has kReplyRoom free. The long
// replies (status, help, set, table dump, probe results) are written a piece (one line)
// at a time as the console frees room, kPiecesPerPass a pass: the reply in
// progress keeps its cursor (and status its snapshot), no new line is read until it
// ends with the prompt, so a table of 4,096 states goes out whole while the background
// keeps its pace. A table dump taken while a series runs may show rows of a table that
// grew between them.
#pragma once

#include <cstddef>

#include "firmware/common/line_reader.hpp"
#include "firmware/learner/learner_service.hpp"
#include "firmware/learner/table_loader.hpp"
#include "hal/console.hpp"
#include "learner/state_table.hpp"

namespace mitpar::firmware::learner {

inline constexpr const char* kPrompt = "learner> ";
inline constexpr const char* kTablePrompt = "table> ";

class LearnerConsole {
  public:
    // staging: where `table load` collects rows (the learned table's capacity or more).
    LearnerConsole(hal::Console& console, LearnerService& service,
                   mitpar::learner::StateTable& staging);

    // The first prompt.
    void begin();
    // The most one piece of a reply writes (print()'s buffer).
    static constexpr std::size_t kPieceRoom = 256;
    // The most a short reply writes (two pieces) with its prompt.
    static constexpr std::size_t kReplyRoom = 2 * kPieceRoom + 32;
    // Pieces of a long reply written in one poll: one, so the console's share of a pass
    // stays at one line's formatting (up to 2 ms on the 68020); the background passes
    // far more often than a 9600 baud line takes a line, so no reply goes out slower.
    static constexpr std::size_t kPiecesPerPass = 1;

    // Drains the console, goes on with the reply in progress, then reads up to `budget`
    // waiting characters and answers every line they complete.
    void poll(std::size_t budget = 256);
    // A long reply is still being written (its prompt not yet out).
    bool replying() const { return reply_ != Reply::kNone; }
    // `exit` was accepted.
    bool exit_requested() const { return exit_requested_; }

  private:
    struct Token {
        const char* text = nullptr;
        std::size_t length = 0;
    };
    static constexpr std::size_t kMaxTokens = 4;
    enum class Reply : unsigned char { kNone, kStatus, kHelp, kKeys, kDump, kProbeResults };

    void on_line(const char* text, std::size_t length);
    void on_overlong();
    void execute(const Token* tokens, std::size_t count);
    void begin_reply(Reply reply);
    // Writes pieces of the reply in progress while there is room; its prompt at its end.
    void continue_reply();
    // Writes piece `index` of `reply`; false once the reply has no more pieces.
    bool write_piece(Reply reply, std::size_t index);
    bool status_piece(std::size_t index);
    bool help_piece(std::size_t index);
    bool key_piece(std::size_t index);
    bool dump_piece(std::size_t index);
    bool probe_result_piece(std::size_t index);
    void start(const Token* tokens, std::size_t count);
    void stop();
    void exit();
    void probe(const Token* tokens, std::size_t count);
    // The refusal for a command that needs the learner idle; false if it is.
    bool refuse_while_running();
    // `VERB N` with N in 1..most and the learner idle: N, or false once it said what is not.
    bool take_count(const Token* tokens, std::size_t count, const char* what, std::uint32_t most,
                    std::uint32_t* n);
    void set(const Token* tokens, std::size_t count);
    void begin_load();
    void load_line(const char* text, std::size_t length);
    void finish_load();
    void prompt();

    __attribute__((format(printf, 2, 3))) void print(const char* format, ...);

    hal::Console& console_;
    LearnerService& service_;
    mitpar::learner::StateTable& staging_;
    LineReader reader_{};
    TableLoader loader_{};
    Reply reply_ = Reply::kNone;
    std::size_t reply_next_ = 0;  // the piece of reply_ to write next
    LearnerStatus status_{};      // what the status reply in progress shows
    bool loading_ = false;
    bool exit_requested_ = false;
};

}  // namespace mitpar::firmware::learner
