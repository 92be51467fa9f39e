// One IV-3201A's MC68020 + 68881 on Unicorn, on its board of an engine::CageModel, timed
// by the cycle model, with no per-instruction hook on the hot path.
//
// Memory (board/ironics_iv3201a/board_table.hpp, board/cage/cage_table.hpp): the board's
// RAM below its DPRAM window is this CPU's own host buffer; the DPRAM windows and the
// memory board are the CageMemory's, shared. Only the board's own DRAM, its RAM and its
// window at their local addresses, is mapped directly, with no callback per access. The
// rest are MMIO pages: the A24 window reaches every board's DPRAM window
// (peer_dpram_window) and the memory board (kMemoryBoardWindow) in the CageMemory, and
// the bus elsewhere; the A16 window, the DUART and the mailbox's local registers go to
// cage.bus(board), the models both engines use.
//
// A VMEbus cycle no board answers: with the IV-3273's bus time-out on (its model latches
// the cycle), a bus error (vector 2); with it off, the bus hangs, and since a 68020 would
// wait for DTACK for ever, the CPU stops with a fault naming the address and the PC. A
// local access nothing decodes, or one to an address nothing maps, stops the CPU too.
// Unicorn cannot abandon an access from an MMIO callback, so the faulted cycle finishes
// on the open bus (a read gives all ones, a write is lost) and the exception is taken at
// the next point the emulation can stop at exactly: the instruction that makes the next
// data access (which is refused, with Unicorn's TLB switched to refuse every data access
// until then, so it has not run; it may be the faulted instruction itself) or the next
// block start, whichever comes first. At most the rest of the faulted instruction and the
// register-only ones after it have run; the 68020's own stacked PC is, likewise, that of
// the instruction in execution when the fault is detected (MC68020 User's Manual 6.1.2).
// The frame and RTE are the ExceptionUnit's (take_bus_error).
//
// Exceptions, RTE, FSAVE/FRESTORE and the monitor are the ExceptionUnit's
// (toolchain/boot_harness/exception_unit.hpp). VBR: the MOVEC-to-VBR instructions are
// found in the code at load time and only they carry a code hook. Interrupts: at each
// block start the board's highest raised request (engine/interrupt_acknowledge.hpp) is
// offered; a block ends at the next branch, so the latency is a block. STOP sets SR and
// the CPU waits: a run while no request above the new mask is up passes at once, its
// clocks counted as idle, and the first run that finds one takes it.
//
// Time: each block is charged its cost from the BlockCostCache at its start (cache
// case, plus local DRAM wait states on its data accesses); a block that ends in a
// transfer is charged as taken, and credited back the difference when the next block
// starts right after it (it fell through). A device access adds its wait states, a VME
// memory access what its board costs over the local DRAM the block paid for it
// (memory_wait_states.hpp), a timed-out cycle the IV-3273's time-out. run() stops at the
// first block start past the budget, so a run overshoots by at most a block, which the
// caller carries into the next.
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
    kRunning,              // started; runs when given cycles (also while in STOP)
    kReturnedToMonitor,    // TRAP #15 .RETURN
    kMonitorCaughtVector,  // another vector the monitor owns, or its code reached
    kFaulted,              // an access nothing answers, a hung bus, or something not modelled
};

const char* to_string(CpuState state);

struct CpuStats {
    std::uint64_t instructions = 0;
    std::uint64_t cycles = 0;  // the cache case: the clocks the CPU's time runs on
    // The same run at the manual's worst case (no cache hit, no overlap), for the report.
    std::uint64_t worst_case_cycles = 0;
    std::uint64_t blocks = 0;               // block starts seen
    std::uint64_t device_accesses = 0;      // to the device models
    std::uint64_t vme_memory_accesses = 0;  // to DPRAM windows and the memory board over VME
    // Of `cycles`: what the MMIO pages' accesses added (wait states over the local DRAM's
    // the blocks pay, time-outs), and the clocks spent in STOP.
    std::uint64_t wait_cycles = 0;
    std::uint64_t idle_cycles = 0;
    std::uint64_t bus_timeouts = 0;          // VMEbus cycles the IV-3273 ended
    std::uint64_t unknown_instructions = 0;  // run, with no rule in the cycle model
    toolchain::ExceptionCounts exceptions;
};

class EmulatedCpu {
  public:
    static constexpr std::uint64_t kClockHz = 16'000'000;  // the IV-3201A's 68020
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
    // In STOP, until an interrupt above its mask is requested.
    bool waiting_for_interrupt() const { return stopped_; }
    // For kFaulted, and for kMonitorCaughtVector after a bus error the monitor took: what
    // happened, naming the CPU, the address and the PC.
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
    struct DeviceWindow {
        EmulatedCpu* cpu;
        std::uint32_t base;
        std::uint32_t wait_states;  // per access
        bool vme;                   // a cycle no board answers is the IV-3273's to end
    };
    struct WatchedAddress {
        EmulatedCpu* cpu;
        Watch reached;
    };
    std::uint32_t on_device_read(const DeviceWindow& window, std::uint32_t address, unsigned size);
    void on_device_write(const DeviceWindow& window, std::uint32_t address, unsigned size,
                         std::uint32_t value);
    std::uint32_t on_a24_read(std::uint32_t address, unsigned size);
    void on_a24_write(std::uint32_t address, unsigned size, std::uint32_t value);
    void on_unmapped(std::uint32_t address, unsigned size, bool write, bool fetch);
    bool refuses_data_accesses() const { return fault_pending_; }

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

    // Memory on VMEbus the CPU reaches through its A24 window: a DPRAM window or the
    // memory board, in the CageMemory.
    struct VmeMemory {
        std::uint32_t base = 0;  // local address
        std::uint32_t size = 0;
        std::uint8_t* bytes = nullptr;
        std::uint32_t extra_wait = 0;  // per access, over the local DRAM's the block pays
    };

    const CachedBlock& block_at(std::uint32_t address, std::uint32_t size);
    // Until the CPU leaves kRunning, stops in STOP, or uses the budget.
    void emulate();
    bool interrupt_above_mask();
    void idle_until(std::uint64_t cycles);
    bool stopped_at(std::uint32_t pc);  // pc follows a STOP #imm
    void charge_wait(std::uint32_t clocks);
    VmeMemory* vme_memory_at(std::uint32_t address);
    // A VMEbus cycle no board answered: the IV-3273 ends it with a bus error, or the bus
    // hangs.
    void vme_cycle_failed(std::uint32_t address, unsigned size, bool write, std::uint32_t data,
                          std::uint32_t wait);
    void take_bus_error(std::uint32_t stacked_pc);
    void refuse_data_accesses(bool refuse);
    std::span<const std::uint8_t> code_bytes(std::uint32_t address, std::uint32_t size);
    void settle(const toolchain::ExceptionEvent& event, unsigned level = 0);
    void note_requests();
    // After a device access: no model answered.
    void check_bus_error(const DeviceWindow& window, std::uint32_t address, unsigned size,
                         bool write, std::uint32_t data);
    void end(CpuState state, std::string fault = {});
    std::string where() const;  // "the servo CPU (PC 0x...)"
    void hook_movec_instructions(std::uint32_t address, std::span<const std::uint8_t> bytes);
    void map_device_window(std::uint32_t base, std::uint32_t size, std::uint32_t wait_states,
                           bool vme);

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
    DeviceWindow a24_hole_;             // the A24 window where no VME memory is
    std::vector<VmeMemory> vme_memory_;
    std::vector<std::uint32_t> movec_hooked_;
    std::deque<WatchedAddress> watches_;  // stable addresses for Unicorn's callbacks

    CpuState state_ = CpuState::kIdle;
    std::string fault_;
    unsigned monitor_vector_ = 0;
    std::uint32_t pc_ = 0;
    std::uint32_t block_ = 0;  // where the block running now started
    std::uint64_t budget_end_ = 0;
    bool resume_ = false;   // stopped to take an interrupt: start again at once
    bool stopped_ = false;  // in STOP
    bool fault_pending_ = false;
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
    toolchain::BusFault pending_fault_;
    std::string bus_fault_;  // the last bus error, described
};

}  // namespace mitpar::emulated
