#pragma once

#include <cstdint>

#include "learner/assembly_record.hpp"
#include "learner/config.hpp"
#include "learner/random.hpp"
#include "learner/state_table.hpp"

namespace mitpar::learner {

// One settled measurement (§D: the driver runs once the forces have settled).
struct Measurement {
    double fx = 0.0;      // lb
    double fz = 0.0;      // lb
    double ftheta = 0.0;  // in·lb
    double x = 0.0;       // grip position, in
    double z = 0.0;       // in; the NAP runs towards smaller Z (z_grip -= INCREMENT_IN_Z)
    double theta = 0.0;   // rad
};

struct GripCommand {
    double x = 0.0;
    double z = 0.0;
    double theta = 0.0;
};

// Event bits of one step.
namespace event {
inline constexpr std::uint16_t kBranchPoint = 1u << 0;      // force limit hit, state recorded
inline constexpr std::uint16_t kBranchResolved = 1u << 1;   // under the limit again
inline constexpr std::uint16_t kBranchAbandoned = 1u << 2;  // forces rose: next branch, undo
inline constexpr std::uint16_t kBoldMove = 1u << 3;         // Test10 correction commanded
inline constexpr std::uint16_t kBestEffort = 1u << 4;       // Test4: lower limit not reached
inline constexpr std::uint16_t kRecordOverflow = 1u << 5;   // branch point not stored
inline constexpr std::uint16_t kSuccess = 1u << 6;
inline constexpr std::uint16_t kFailure = 1u << 7;
}  // namespace event

// Where the driver is in the search tree of Figure 2.6 (depth first, in this order).
enum class SearchBranch : std::uint8_t {
    kNone,      // moving along the NAP
    kBold,      // a bold move was made, its result not yet seen
    kX1,        // first X direction
    kX1ThetaA,  // Θ in theta_direction_first_x, each step with its coupled X
    kX1ThetaB,  // the other Θ direction
    kX2,        // the other X direction, from the branch point's position
    kX2ThetaA,
    kX2ThetaB,
};

struct StepResult {
    GripCommand command;
    std::uint16_t events = 0;
    Outcome outcome = Outcome::kInProgress;
    Reason reason = Reason::kNone;
    SearchBranch branch = SearchBranch::kNone;
};

// eq. 2.1: sqrt(Fx² + Fz² + (arm·Fθ)²).
double force_magnitude(double fx, double fz, double ftheta, double torque_arm);

// The logic-branching flow of Figure 2.3 as a state machine: a pure step function, one
// settled measurement in, the next grip command and events out. It reads the table
// (block 6) but never writes it: learning is backtrack() on record() after a success.
class MoveDriver {
  public:
    MoveDriver(const LearnerConfig& config, const StateTable& table, std::uint64_t seed);

    // Start a new assembly; the grip position of the first measurement is the start.
    // Returns the first bad configuration field (then every step fails).
    ConfigField begin_assembly();
    StepResult step(const Measurement& m);
    // Stop the assembly (e.g. sensor overload seen by the caller).
    void abort();

    const AssemblyRecord& record() const { return record_; }
    // The branch point being corrected (valid after a kBranchPoint event until resolved).
    const BranchPoint& current_branch_point() const { return open_; }
    bool done() const { return phase_ == Phase::kDone; }
    const LearnerConfig& config() const { return config_; }

  private:
    enum class Phase : std::uint8_t { kInvalid, kStart, kApproach, kSearch, kDone };

    struct Offsets {
        std::int32_t x = 0;  // X increments from the branch origin
        std::int32_t t = 0;  // Θ increments (each also moves X by the coupling)
    };

    struct Sample {
        double fx = 0.0, fz = 0.0, ftheta = 0.0, z = 0.0;
    };

    StepResult approach(const Measurement& m, double f);
    StepResult search(const Measurement& m, double f);
    void open_branch_point(const Measurement& m, double f, StepResult& out);
    void start_branch(SearchBranch branch, Offsets from, double from_force,
                      const Sample& from_sample);
    void advance_branch(double force, const Sample& sample, StepResult& out);
    void move_to(Offsets target);
    void resolve(Offsets at, const Sample& sample, StepResult& out);
    void fail(Reason reason, StepResult& out);
    void close_branch_point();
    void finish(Outcome outcome, Reason reason, StepResult& out);
    Offsets branch_step() const;
    GripCommand command() const;
    StepResult result(StepResult out);

    LearnerConfig config_;
    const StateTable* table_;
    Random random_;
    Phase phase_ = Phase::kInvalid;
    SearchBranch branch_ = SearchBranch::kNone;

    GripCommand origin_;  // branch origin: x/t_position_zero (after a bold move, its end)
    double z_ = 0.0;      // commanded Z
    Offsets at_;          // commanded offsets from origin_
    Offsets best_;        // the lowest-force point of the current branch
    double best_force_ = 0.0;
    Sample best_sample_;
    Offsets node_;  // end of the X branch: the parent of its two Θ branches
    double node_force_ = 0.0;
    Sample node_sample_;
    double origin_force_ = 0.0;
    Sample origin_sample_;
    std::uint32_t moves_here_ = 0;

    Sample previous_;  // last sample under the limit on the NAP (old_x_force, old_t_force)
    bool have_previous_ = false;

    BranchPoint open_;
    bool branch_open_ = false;
    std::uint16_t pending_events_ = 0;
    AssemblyRecord record_;
};

}  // namespace mitpar::learner
