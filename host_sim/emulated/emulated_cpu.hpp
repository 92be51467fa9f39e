// One IV-3201A's MC68020 + 68881 on Unicorn, on its board of an engine::CageModel, timed
// by the cycle model, with no per-instruction hook on the hot path.
//
// Memory (board/ironics_iv3201a/board_table.hpp, board/cage/cage_table.hpp): the board's
// RAM below its DPRAM window is this CPU's own host buffer; the DPRAM windows and the
// memory board are the CageMemory's, shared: the board's own window at its local address
// and every board's window at its VME A24 local address (peer_dpram_window), the memory
// board at kMemoryBoardWindow. The DUART, the mailbox's local registers and the A16
// window are MMIO pages whose every access goes to cage.bus(board), the models both
// engines use; an access no model answers (the bus's bus error), or one to an address
// nothing maps, stops this CPU with a fault naming it, the address and the PC.
//
// Exceptions, RTE, FSAVE/FRESTORE and the monitor are the ExceptionUnit's
// (toolchain/boot_harness/exception_unit.hpp). VBR: the MOVEC-to-VBR instructions are
// found in the code at load time and only they carry a code hook. Interrupts: at each
// block start the board's highest raised request (engine/interrupt_acknowledge.hpp) is
// offered; a block ends at the next branch, so the latency is a block.
//
// Time: each block is charged its cost from the BlockCostCache at its start (cache
// case, plus local DRAM wait states on its data accesses); a block that ends in a
// transfer is charged as taken, and credited back the difference when the next block
// starts right after it (it fell through). Device accesses add their wait states
// (memory_wait_states.hpp). run() stops at the first block start past the budget, so a
// run overshoots by at most a block, which the caller carries into the next.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "hal/board_id.hpp"
#include "host_sim/emulated/block_cost_cache.hpp"
#include "host_sim/emulated/cage_memory.hpp"
#include "host_sim/emulated/cycle_model.hpp"
#include "host_sim/emulated/interrupt_timing.hpp"
#include "host_sim/engine/cage_model.hpp"
#include "toolchain/boot_harness/exception_unit.hpp"

struct uc_struct;

namespace mitpar::srec {
class Image;
}

namespace mitpar::emulated {

enum class CpuState {
    kIdle,                 // loaded, not started
    kRunning,              // started; runs when given cycles
    kReturnedToMonitor,    // TRAP #15 .RETURN
    kMonitorCaughtVector,  // another vector the monitor owns, or its code reached
    kStopped,              // emulation ended without a monitor return (STOP)
    kFaulted,              // an access nothing answers, or something not modelled
};

const char* to_string(CpuState state);

struct CpuStats {
    std::uint64_t instructions = 0;
    std::uint64_t cycles = 0;  // the cache case: the clocks the CPU's time runs on
    // The same run at the manual's worst case (no cache hit, no overlap), for the report.
    std::uint64_t worst_case_cycles = 0;
    std::uint64_t blocks = 0;  // block starts seen
    std::uint64_t device_accesses = 0;
    std::uint64_t unknown_instructions = 0;  // run, with no rule in the cycle model
    toolchain::ExceptionCounts exceptions;
};

class EmulatedCpu {
  public:
    // The monitor's ROM and stack, as the boot harness places them.
    static constexpr std::uint32_t kMonitorRom = 0xFFF00000;
    static constexpr std::uint32_t kMonitorStack = 0x00008000;

    // Both must outlive the CPU.
    EmulatedCpu(hal::BoardId board, engine::CageModel& cage, CageMemory& memory);
    ~EmulatedCpu();
    EmulatedCpu(const EmulatedCpu&) = delete;
    EmulatedCpu& operator=(const EmulatedCpu&) = delete;

    // Copies bytes into the board's RAM or its DPRAM window; throws std::out_of_range
    // naming the board and the address outside them.
    void load(std::uint32_t address, std::span<const std::uint8_t> bytes);
    // Every chunk of the image, as the monitor's LO; returns its entry (throws
    // std::invalid_argument if it has none).
    std::uint32_t load(const srec::Image& image);
    // As the monitor's 'G': supervisor mode, interrupts masked, VBR at the monitor's
    // table, SP on the monitor's stack; then kRunning.
    void start(std::uint32_t entry);

    // Runs until `cycle_budget` clocks are spent (or the CPU leaves kRunning); returns
    // the clocks it used, which may pass the budget by a block.
    std::uint64_t run(std::uint64_t cycle_budget);

    hal::BoardId board() const { return board_; }
    CpuState state() const { return state_; }
    bool running() const { return state_ == CpuState::kRunning; }
    // For kFaulted (and kStopped): what happened, naming the CPU, the address and the PC.
    const std::string& fault() const { return fault_; }
    // For kMonitorCaughtVector.
    unsigned monitor_vector() const { return monitor_vector_; }
    std::uint32_t pc() const { return pc_; }
    std::uint32_t vbr() const { return exceptions_->vbr(); }
    std::uint32_t reg(int id);
    const CpuStats& stats();
    // Handler clocks, nesting and latency since the start (interrupt_timing.hpp).
    const InterruptTiming& interrupt_timing() const { return timing_; }
    // The deepest the image's supervisor stack has reached since start(): the stack
    // (board_table.hpp: IV3201A_STACK_SIZE below the DPRAM window) is painted at start
    // and the first byte changed, counted from its bottom, marks the high-water.
    std::uint32_t stack_high_water() const;
    static constexpr std::uint8_t kStackPaint = 0xA5;

    // Where the clocks go: per block start address, how often it ran and the clocks it was
    // charged (before a fall-through credit), while profiling is on (off by default: it
    // costs a map update per block).
    struct BlockProfile {
        std::uint64_t runs = 0;
        std::uint64_t cycles = 0;
    };
    void set_profiling(bool on) { profiling_ = on; }
    const std::map<std::uint32_t, BlockProfile>& profile() const { return profile_; }

    // A code hook on exactly `address` and nowhere else: `reached` runs each time the CPU
    // is about to execute the instruction there, with the block it is in already charged
    // (stats() counts that whole block). Code already translated at the address is
    // dropped, so the hook takes even there. `reached` must not throw (it is called from
    // inside the emulation).
    using Watch = std::function<void(EmulatedCpu&)>;
    void watch(std::uint32_t address, Watch reached);
    // A long word of the board's RAM or its DPRAM window, big-endian as the 68020 reads
    // it; throws std::out_of_range naming the board and an address outside them.
    std::uint32_t read_long(std::uint32_t address);

    // Called from the Unicorn hooks.
    void on_block(std::uint32_t address, std::uint32_t size);
    void on_interrupt(std::uint32_t vector);
    void on_movec(std::uint32_t address);
    std::uint32_t on_device_read(std::uint32_t address, unsigned size, std::uint32_t wait);
    void on_device_write(std::uint32_t address, unsigned size, std::uint32_t value,
                         std::uint32_t wait);
    void on_unmapped(std::uint32_t address, unsigned size, bool write, bool fetch);
    struct DeviceWindow {
        EmulatedCpu* cpu;
        std::uint32_t base;
        std::uint32_t wait_states;  // per access
    };
    struct WatchedAddress {
        EmulatedCpu* cpu;
        Watch reached;
    };

  private:
    // A block's cost as the hot path charges it.
    struct CachedBlock {
        std::uint32_t address = 0;
        std::uint32_t size = 0;  // 0: empty slot
        std::uint32_t instructions = 0;
        std::uint32_t taken = 0;        // clocks charged at the block's start
        std::int32_t fell_through = 0;  // credited if the next block starts at its end
        std::uint32_t taken_worst = 0;  // the same two at the worst case
        std::int32_t fell_through_worst = 0;
        std::uint32_t unknown = 0;
        bool uses_fpu = false;
    };

    const CachedBlock& block_at(std::uint32_t address, std::uint32_t size);
    std::span<const std::uint8_t> code_bytes(std::uint32_t address, std::uint32_t size);
    void settle(const toolchain::ExceptionEvent& event, unsigned level = 0);
    void note_requests();
    // After a device access: a bus error (no model answered) faults the CPU.
    void check_bus_error(std::uint32_t address, unsigned size, const char* access);
    void end(CpuState state, std::string fault = {});
    std::string where() const;  // "the servo CPU (PC 0x...)"
    void hook_movec_instructions(std::uint32_t address, std::span<const std::uint8_t> bytes);
    void map_device_window(std::uint32_t base, std::uint32_t size, std::uint32_t wait_states);

    hal::BoardId board_;
    engine::CageModel& cage_;
    CageMemory& memory_;
    engine::CpuBus& bus_;
    std::uint32_t routes_;  // this board's bits of raised_routes()
    HostPages ram_;         // the board's RAM below its DPRAM window
    uc_struct* uc_ = nullptr;
    std::unique_ptr<toolchain::ExceptionUnit> exceptions_;
    CycleModel model_;
    BlockCostCache costs_{model_};
    std::vector<CachedBlock> blocks_;  // direct mapped by address
    std::vector<std::uint8_t> scratch_;
    std::deque<DeviceWindow> windows_;  // stable addresses for Unicorn's callbacks
    std::vector<std::uint32_t> movec_hooked_;
    std::deque<WatchedAddress> watches_;  // stable addresses for Unicorn's callbacks

    CpuState state_ = CpuState::kIdle;
    std::string fault_;
    unsigned monitor_vector_ = 0;
    std::uint32_t pc_ = 0;
    std::uint32_t block_ = 0;  // where the block running now started
    std::uint64_t budget_end_ = 0;
    bool resume_ = false;  // stopped to take an interrupt: start again at once
    static constexpr std::uint32_t kNoStopPc = 0xFFFFFFFF;
    std::uint32_t stop_pc_ = kNoStopPc;  // where the block hook stopped the run
    std::uint32_t pending_end_ = 0;      // end of the last block, if it ended in a transfer
    std::int32_t pending_credit_ = 0;
    std::int32_t pending_credit_worst_ = 0;
    CpuStats stats_;
    InterruptTiming timing_;
    bool profiling_ = false;
    std::map<std::uint32_t, BlockProfile> profile_;
    std::uint32_t requests_ = 0;  // this board's raised routes at the last block start
};

}  // namespace mitpar::emulated
