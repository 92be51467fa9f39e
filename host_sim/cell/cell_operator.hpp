// The operator at the simulated cell's terminals, as `mitpar-sim run` (cell_series_runner)
// and `mitpar-sim probe` (cell_probe) use it: typing lines the learner must accept, setting
// its keys, waiting for it to go idle, and looking at the cage while something runs.
#pragma once

#include <string>

#include "firmware/learner/config_keys.hpp"
#include "hal/board_id.hpp"
#include "host_sim/cell/cell.hpp"

namespace mitpar::cell {

// Types `line` at the learner; throws CellError if it answers "error: ...".
std::string type(Cell& cell, const std::string& line);

// Types `set` for every key whose value in `want` differs from what `held` says the learner
// holds (every key if `all`), and notes it in `held`.
void configure(Cell& cell, const firmware::learner::Parameters& want,
               firmware::learner::Parameters& held, bool all = false);

// The lines of a board's `status` that start with `prefix`, joined.
std::string status_lines(Cell& cell, hal::BoardId board, const std::string& prefix);

bool learner_idle(Cell& cell);

// Why a run did not finish.
struct Stop {
    bool cell_stopped = false;  // the scheduler stopped: the consoles are gone with it
    std::string message;
};

// A series or probe ends when its last withdraw settled: waits (at most `limit`) for that
// before the next `start` or `probe`.
// `idle_status` (if given) receives the learner's `status` that said it was idle.
bool await_idle(Cell& cell, engine::SimTime limit, Stop& stop, std::string* idle_status = nullptr);

// The operator's look at the cage: an overload tripped the servo and the learner waits to
// withdraw. They acknowledge force_io's latched abort and reset the servo, as at the cage
// once the peg is seen to be free (the amplifiers were off: the contact backdrove the axes).
// Returns false if the learner has stopped its run between two assemblies (a refused or
// unanswered withdraw: its status says "stopped:").
// *reset (when given) says whether it reset the servo.
bool attend_to_cell(Cell& cell, bool* reset = nullptr);

// Whether the learner's `status` says it stopped its series between assemblies because
// the peg stayed wedged through its withdraws (every one overloaded): what a person at the
// cage can fix.
bool peg_wedged(const std::string& learner_status);

// What a person at the cage does with a wedged peg, the amplifiers off: takes the part out
// with the peg freed by hand (the hole goes; the part changer presents a new one at the
// next start), acknowledges force_io's latched abort and resets the servo's trip.
void free_wedged_peg(Cell& cell);

// Why run_attended returned before `done`, the deadline or a scheduler stop.
enum class Attention {
    kNone,
    kLearnerStopped,  // the learner stopped its run between two assemblies
    // The learner still waited to withdraw after kResetsForAStuckPeg resets in a row: the
    // peg, wedged, overloads the sensor even held still, so no withdraw can start. (A
    // withdraw that overloads takes a reset too: the learner itself stops after its 30th,
    // long before this many.)
    kPegStuck,
};
inline constexpr unsigned kResetsForAStuckPeg = 90;

// Runs the cell until `done` holds (kCondition), `deadline` (kTimeLimit) or a scheduler
// stop, looking at the cage every couple of simulated seconds meanwhile (a withdraw can
// overload too, and ends nothing to be told about). If the learner needs more than a
// reset (Attention) it returns at once with *attention set (when given).
engine::RunResult run_attended(Cell& cell, engine::SimTime deadline, const Cell::Done& done,
                               Attention* attention = nullptr);

}  // namespace mitpar::cell
