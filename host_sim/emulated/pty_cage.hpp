// The emulated cage with each board's console on a pseudo-terminal, as a lab's boards sit
// on serial lines: every board waits in its ROM monitor, and any terminal program or
// mitpar-load opens slave_path(board) as that board's serial port.
//
// pump() is one step of the cage: the bytes waiting on each board's master go to its
// console (the monitor, or the DUART's receiver once an image runs), the cage runs one
// quantum, and what each console sent goes out on its master. Nothing in it reads the
// clock: the same bytes, pumped the same way, give the same run; pacing against wall time
// is the caller's.
//
// Each slave is opened once, put in raw mode (so the kernel's line discipline adds no
// echo and no CR/LF mapping) and kept open, so the pty never hangs up between the
// programs that open it. Output a slave's reader has not taken waits in the kernel's
// buffer, then here, up to kMaxUnsent bytes a board; beyond that the oldest is dropped.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>

#include "hal/board_id.hpp"
#include "host_sim/emulated/emulated_cage.hpp"
#include "host_sim/plant/plant.hpp"

namespace mitpar::emulated {

class PtyCage {
  public:
    static constexpr std::size_t kMaxUnsent = 1 << 20;

    // Throws std::runtime_error naming what failed if a pseudo-terminal cannot be made.
    PtyCage(const plant::PlantConfig& plant, std::uint64_t seed);
    ~PtyCage();
    PtyCage(const PtyCage&) = delete;
    PtyCage& operator=(const PtyCage&) = delete;

    const std::string& slave_path(hal::BoardId board) const {
        return consoles_[hal::index_of(board)].slave_path;
    }
    void pump();

    EmulatedCage& cage() { return cage_; }

  private:
    struct Console {
        int master = -1;
        int slave = -1;  // kept open: the pty stays up with no program on it
        std::string slave_path;
        std::string unsent;
    };

    void close_all();
    void take_input(hal::BoardId board);
    void send_output(hal::BoardId board);

    EmulatedCage cage_;
    std::array<Console, hal::kBoardCount> consoles_;
};

}  // namespace mitpar::emulated
