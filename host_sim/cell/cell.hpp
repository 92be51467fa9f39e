// The whole cell in software: an engine running one image per board on the cage of device
// models (cell_engine.hpp: the native or the emulated one), the operator at each board's
// terminal (command), and the host's side between the engine's steps: the assembly log
// and the part changes (cell_host.hpp).
#pragma once

#include <array>
#include <cstdint>
#include <functional>
#include <memory>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

#include "hal/board_id.hpp"
#include "host_sim/cell/cell_engine.hpp"
#include "host_sim/cell/cell_host.hpp"
#include "host_sim/engine/scheduler.hpp"
#include "host_sim/plant/plant_config.hpp"

namespace mitpar::cell {

// The prompt each board's console prints when it is ready for a line.
inline const std::array<std::string, hal::kBoardCount> kDefaultPrompts = {"servo> ", "force_io> ",
                                                                          "learner> "};

struct CellConfig {
    plant::PlantConfig plant;
    std::uint64_t seed = 1;
    // How long a board may take to answer a console line (simulated time).
    engine::SimTime command_timeout = 10 * engine::kSecond;
    engine::SimTime boot_timeout = engine::kSecond;
    std::array<std::string, hal::kBoardCount> prompts = kDefaultPrompts;
    EngineFactory engine;  // required: native_engine() or emulated_engine()
};

// A board that does not answer, or a cell that stops (watchdog, storm) under a command.
class CellError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

class Cell final {
  public:
    // Boots the cell: runs it until every image is ready (CellEngine::ready), at most
    // boot_timeout. Throws std::invalid_argument without an engine, CellError naming a
    // board that did not come up; the engine's errors pass on.
    explicit Cell(CellConfig config);
    Cell(const Cell&) = delete;
    Cell& operator=(const Cell&) = delete;
    ~Cell();

    // Types `line` into the board's console and runs the cell until the board prints its
    // prompt again; returns what it printed before the prompt. Throws CellError naming the
    // board if no prompt comes within command_timeout, or naming the stalled image.
    std::string command(hal::BoardId board, const std::string& line);
    // The same, for a line after which the board prints another prompt (`table load`).
    std::string command(hal::BoardId board, const std::string& line, const std::string& prompt);

    // Runs until done() holds after the host looked at the cell (done is asked whenever a
    // log message or console output arrived, and first), `limit` (absolute), or a
    // scheduler stop.
    using Done = std::function<bool()>;
    engine::RunResult run_until(engine::SimTime limit, const Done& done = {});

    // Takes what the boards print, in order, once command() has read it: a cell with a
    // sink keeps of each console only what it still reads (from the last prompt on), so
    // a long series holds no transcript. Without one every console keeps all it printed.
    using ConsoleSink = std::function<void(hal::BoardId, std::string_view)>;
    void set_console_sink(ConsoleSink sink) { console_sink_ = std::move(sink); }

    // Receives every assembly log message (after the cell's own part change on kStarted).
    void set_log_listener(AssemblyLogListener* listener) { host_.set_log_listener(listener); }
    // The hole each probe approach's kStarted presents (PartChanger::begin_probe).
    void set_probe_hole(const plant::InitialErrors& errors) { host_.set_probe_hole(errors); }

    CellEngine& engine() { return *engine_; }
    engine::CageModel& cage() { return engine_->cage(); }
    engine::SimTime now() const { return engine_->cage().now(); }
    const AssemblyLogReader& log() const { return host_.log(); }
    const PartChanger& parts() const { return host_.parts(); }
    const CellConfig& config() const { return config_; }

  private:
    void boot();
    static bool after_instant(void* self);
    bool serve();
    // Runs until the board's output after `from` ends with `prompt`; throws CellError.
    void await_prompt(hal::BoardId board, std::size_t from, const std::string& prompt,
                      const std::string& line);

    CellConfig config_;
    std::unique_ptr<CellEngine> engine_;
    CellHost host_;
    ConsoleSink console_sink_;

    const Done* done_ = nullptr;
    const devices::Mc68681Model* watched_ = nullptr;
    std::size_t watched_size_ = 0;
    std::size_t prompt_start_[hal::kBoardCount] = {};  // where each board's last prompt began
    std::string last_prompt_[hal::kBoardCount];
};

}  // namespace mitpar::cell
