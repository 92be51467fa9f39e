// Faults scheduled at simulated times, applied by the scheduler before anything else
// that happens at that time. Every random choice draws from a stream seeded by the
// cage's seed, so a run with faults is as repeatable as one without.
//   drop doorbells     the next N rings of a board's mailbox, or each with probability p
//   corrupt a message  after the next write into a word range of a shared window, one
//                      bit of the first changed word flips (seeded choice of bit)
//   stall an image     its background passes and interrupts stop (the CPU hangs)
//   freeze an encoder  the Whedco counter stops following the plant
//   saturate the JR3   a raw channel reads full scale with its saturation flag
//   disconnect the JR3 no more words reach the port
//   jam the peg        the peg wedges in the next N holes: the JR3 reads full scale
//                      while one is in place and Z moves (or even at rest), until it is
//                      taken away (cage_model.hpp)
// Each has its end (restore, resume, thaw, clear, reconnect), also scheduled.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "hal/board_id.hpp"
#include "hal/shared_window.hpp"
#include "host_sim/engine/sim_time.hpp"
#include "host_sim/plant/rng.hpp"

namespace mitpar::engine {

class CageModel;
class Trace;

enum class FaultKind : std::uint8_t {
    kDropDoorbells,
    kDropDoorbellsRandomly,
    kRestoreDoorbells,
    kCorruptNextWrite,
    kStallImage,
    kResumeImage,
    kFreezeEncoder,
    kThawEncoder,
    kSaturateJr3,
    kClearJr3Saturation,
    kDisconnectJr3,
    kReconnectJr3,
    kJamPeg,
};

const char* to_string(FaultKind kind);

struct Fault {
    SimTime at = 0;
    FaultKind kind = FaultKind::kStallImage;
    unsigned target = 0;  // board, axis or JR3 channel
    std::uint64_t count = 0;
    double probability = 0.0;
    hal::SharedWindow window{};
    std::size_t first_word = 0;
    std::size_t words = 0;
};

// What a corruption did: which word of the window, which bit.
struct Corruption {
    SimTime time;
    std::size_t word;
    unsigned bit;
};

class FaultInjector {
  public:
    explicit FaultInjector(std::uint64_t seed);

    void drop_doorbells(SimTime at, hal::BoardId board, std::uint64_t rings);
    void drop_doorbells_randomly(SimTime at, hal::BoardId board, double probability);
    void restore_doorbells(SimTime at, hal::BoardId board);
    // Throws std::out_of_range if the range is not inside the window.
    void corrupt_next_write(SimTime at, hal::SharedWindow window, std::size_t first_word,
                            std::size_t words);
    void stall_image(SimTime at, hal::BoardId board);
    void resume_image(SimTime at, hal::BoardId board);
    void freeze_encoder(SimTime at, unsigned axis);
    void thaw_encoder(SimTime at, unsigned axis);
    void saturate_jr3(SimTime at, unsigned channel);
    void clear_jr3_saturation(SimTime at);
    void disconnect_jr3(SimTime at);
    void reconnect_jr3(SimTime at);
    void jam_peg(SimTime at, std::uint32_t holes, bool even_at_rest = false);

    // For the scheduler.
    SimTime next_time() const { return next_at_; }  // asked at every instant: kept, not found
    // Applies the faults due at `now` to the cage; stalls are returned through the flags.
    void apply_due(SimTime now, CageModel& cage, bool (&stalled)[hal::kBoardCount], Trace& trace);
    // After any image code ran: fires an armed corruption whose range was written.
    void after_image_code(SimTime now, Trace& trace) {
        if (!watchers_.empty()) {
            check_watchers(now, trace);
        }
    }

    const std::vector<Corruption>& corruptions() const { return corruptions_; }
    std::size_t applied() const { return next_; }

  private:
    struct Watcher {
        hal::SharedWindow window;
        std::size_t first_word;
        std::vector<std::uint32_t> before;
        unsigned board;
    };

    void schedule(const Fault& fault);
    void arm(const Fault& fault);
    void check_watchers(SimTime now, Trace& trace);
    void update_next_at() { next_at_ = next_ < faults_.size() ? faults_[next_].at : kNever; }

    std::vector<Fault> faults_;  // sorted by time, stable
    std::size_t next_ = 0;
    SimTime next_at_ = kNever;  // faults_[next_].at, or kNever when all are applied
    std::vector<Watcher> watchers_;
    std::vector<Corruption> corruptions_;
    plant::Rng rng_;
    std::uint64_t seed_;
    std::uint64_t streams_ = 0;
    std::uint8_t jr3_saturation_ = 0;
};

}  // namespace mitpar::engine
