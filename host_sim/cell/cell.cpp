#include "host_sim/cell/cell.hpp"

#include <cstdio>
#include <utility>

namespace mitpar::cell {

using engine::RunResult;
using engine::SimTime;
using engine::StopReason;

namespace {

using hal::kBoards;

std::unique_ptr<CellEngine> build_engine(const CellConfig& config) {
    if (!config.engine) {
        throw std::invalid_argument("cell: no engine to run it on (CellConfig::engine is empty)");
    }
    std::unique_ptr<CellEngine> built = config.engine(config.plant, config.seed);
    if (!built) {
        throw std::invalid_argument("cell: the engine factory built nothing");
    }
    return built;
}

std::string seconds(SimTime t) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3f s", static_cast<double>(t) / engine::kSecond);
    return text;
}

// The last few lines of a console, for an error message.
std::string tail_of(const std::string& text) {
    constexpr std::size_t kTail = 200;
    return text.size() <= kTail ? text : "..." + text.substr(text.size() - kTail);
}

bool ends_with(const std::string& text, std::size_t from, const std::string& suffix) {
    return text.size() >= from + suffix.size() &&
           text.compare(text.size() - suffix.size(), suffix.size(), suffix) == 0;
}

}  // namespace

Cell::Cell(CellConfig config)
    : config_(std::move(config)),
      engine_(build_engine(config_)),
      host_(engine_->host_view_of_memory_board(), engine_->cage().plant(), config_.seed) {
    boot();
}

void Cell::boot() {
    const auto all_ready = [&] {
        for (const hal::BoardId board : kBoards) {
            if (!engine_->ready(board)) {
                return false;
            }
        }
        return true;
    };
    // Readiness is no host event: look after every instant.
    const RunResult result = engine_->run_until(
        config_.boot_timeout,
        [](void* ready) { return (*static_cast<decltype(all_ready)*>(ready))(); },
        const_cast<void*>(static_cast<const void*>(&all_ready)));
    if (result.reason == StopReason::kCondition || all_ready()) {
        return;
    }
    std::string late;
    for (const hal::BoardId board : kBoards) {
        if (!engine_->ready(board)) {
            late += std::string(late.empty() ? "" : ", ") + hal::to_string(board);
        }
    }
    throw CellError("cell: the " + late + " board(s) did not come up within " +
                    seconds(config_.boot_timeout) + " of simulated time" +
                    (result.message.empty() ? "" : ": " + result.message));
}

Cell::~Cell() = default;

bool Cell::after_instant(void* self) {
    return static_cast<Cell*>(self)->serve();
}

bool Cell::serve() {
    bool news = host_.serve();
    if (watched_ != nullptr && watched_->transmitted().size() != watched_size_) {
        watched_size_ = watched_->transmitted().size();
        news = true;
    }
    return news && done_ != nullptr && *done_ && (*done_)();
}

RunResult Cell::run_until(SimTime limit, const Done& done) {
    if (done && done()) {
        return {StopReason::kCondition, now(), hal::BoardId::kServo, {}};
    }
    done_ = &done;
    RunResult result = engine_->run_until(limit, &Cell::after_instant, this);
    done_ = nullptr;
    return result;
}

void Cell::await_prompt(hal::BoardId board, std::size_t from, const std::string& prompt,
                        const std::string& line) {
    devices::Mc68681Model& console = engine_->cage().console(board);
    if (ends_with(console.transmitted(), from, prompt)) {
        return;
    }
    watched_ = &console;
    watched_size_ = console.transmitted().size();
    const Done prompted = [&] { return ends_with(console.transmitted(), from, prompt); };
    const RunResult result = run_until(now() + config_.command_timeout, prompted);
    watched_ = nullptr;
    if (result.reason == StopReason::kCondition) {
        return;
    }
    const std::string name = hal::to_string(board);
    const std::string what =
        line.empty() ? "show its prompt" : "answer `" + line + "` with its prompt";
    if (result.reason == StopReason::kTimeLimit) {
        throw CellError("cell: the " + name + " board did not " + what + " \"" + prompt +
                        "\" within " + seconds(config_.command_timeout) +
                        " of simulated time; it printed: \"" +
                        tail_of(console.transmitted().substr(from)) + "\"");
    }
    throw CellError("cell: the cell stopped while waiting for the " + name + " board to " + what +
                    ": " + result.message);
}

std::string Cell::command(hal::BoardId board, const std::string& line) {
    return command(board, line, config_.prompts[hal::index_of(board)]);
}

std::string Cell::command(hal::BoardId board, const std::string& line, const std::string& prompt) {
    const unsigned b = hal::index_of(board);
    devices::Mc68681Model& console = engine_->cage().console(board);
    // As at a terminal: wait for the prompt, type, wait for the (next) prompt.
    await_prompt(board, prompt_start_[b],
                 last_prompt_[b].empty() ? config_.prompts[b] : last_prompt_[b], {});
    const std::size_t mark = console.transmitted().size();
    console.push_input(line + "\r");
    await_prompt(board, mark, prompt, line);
    const std::string& out = console.transmitted();
    const std::size_t end = out.size() - prompt.size();
    prompt_start_[b] = end;
    last_prompt_[b] = prompt;
    std::string answer;
    answer.reserve(end - mark);
    for (std::size_t i = mark; i < end; ++i) {
        if (out[i] != '\r') {  // the terminal's line ends are the user's '\n'
            answer += out[i];
        }
    }
    if (console_sink_) {
        console_sink_(board, std::string_view(out).substr(0, end));
        console.discard_transmitted(end);
        prompt_start_[b] = 0;
    }
    return answer;
}

}  // namespace mitpar::cell
