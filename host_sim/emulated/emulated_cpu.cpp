#include "host_sim/emulated/emulated_cpu.hpp"

#include <unicorn/unicorn.h>

#include <algorithm>
#include <bit>
#include <cstdio>
#include <stdexcept>
#include <utility>

#include "board/cage/cage_table.hpp"
#include "board/common/vme.hpp"
#include "board/ironics_iv3201a/board_table.hpp"
#include "host_sim/emulated/memory_wait_states.hpp"
#include "host_sim/engine/interrupt_acknowledge.hpp"
#include "toolchain/srec/image.hpp"

namespace mitpar::emulated {

namespace iv = board::iv3201a;
namespace cage = board::cage;
using toolchain::ExceptionEvent;
using toolchain::ExceptionOutcome;

namespace {

constexpr std::uint32_t kPage = 0x1000;
constexpr std::uint32_t kRamBytes = iv::kDpramWindowBase - iv::kRamBase;
constexpr std::size_t kBlockSlots = 1u << 14;  // direct mapped by half-word address
constexpr std::uint32_t kNoExit = 0xFFFFFFFF;
constexpr std::uint16_t kOpcodeStop = 0x4E72;
constexpr std::uint32_t kStopBytes = 4;  // STOP #imm: the opcode and the new SR
constexpr std::uint32_t kIplMask = 0x0700;
constexpr unsigned kIplShift = 8;
constexpr std::uint64_t kClocksPerMicrosecond = EmulatedCpu::kClockHz / 1'000'000;
static_assert(kClocksPerMicrosecond * 1'000'000 == EmulatedCpu::kClockHz);

std::string hex(std::uint32_t value) {
    char text[16];
    std::snprintf(text, sizeof text, "0x%08X", static_cast<unsigned>(value));
    return text;
}

void check(uc_err err, const char* what) {
    toolchain::check_unicorn(err, "emulated CPU", what);
}

void block_hook(uc_engine*, std::uint64_t address, std::uint32_t size, void* cpu) {
    static_cast<EmulatedCpu*>(cpu)->on_block(static_cast<std::uint32_t>(address), size);
}

void interrupt_hook(uc_engine*, std::uint32_t vector, void* cpu) {
    static_cast<EmulatedCpu*>(cpu)->on_interrupt(vector);
}

void movec_hook(uc_engine*, std::uint64_t address, std::uint32_t, void* cpu) {
    static_cast<EmulatedCpu*>(cpu)->on_movec(static_cast<std::uint32_t>(address));
}

bool unmapped_hook(uc_engine*, uc_mem_type type, std::uint64_t address, int size, std::int64_t,
                   void* cpu) {
    const bool write = type == UC_MEM_WRITE_UNMAPPED;
    const bool fetch = type == UC_MEM_FETCH_UNMAPPED;
    static_cast<EmulatedCpu*>(cpu)->on_unmapped(static_cast<std::uint32_t>(address),
                                                static_cast<unsigned>(size), write, fetch);
    return false;
}

void watch_hook(uc_engine*, std::uint64_t, std::uint32_t, void* watched) {
    auto& w = *static_cast<EmulatedCpu::WatchedAddress*>(watched);
    w.reached(*w.cpu);
}

// While a bus error waits to be taken, every data access is refused, so the instruction
// that makes the next one stops before it has run, its PC exact; code is still fetched.
bool tlb_fill_hook(uc_engine*, std::uint64_t address, uc_mem_type type, uc_tlb_entry* entry,
                   void* cpu) {
    if (type != UC_MEM_FETCH && static_cast<EmulatedCpu*>(cpu)->refuses_data_accesses()) {
        return false;
    }
    entry->paddr = address;
    entry->perms = type == UC_MEM_FETCH ? UC_PROT_EXEC : UC_PROT_ALL;
    return true;
}

using Window = EmulatedCpu::DeviceWindow;

std::uint64_t device_read(uc_engine*, std::uint64_t offset, unsigned size, void* window) {
    const auto& w = *static_cast<const Window*>(window);
    return w.cpu->on_device_read(w, w.base + static_cast<std::uint32_t>(offset), size);
}

void device_write(uc_engine*, std::uint64_t offset, unsigned size, std::uint64_t value,
                  void* window) {
    const auto& w = *static_cast<const Window*>(window);
    w.cpu->on_device_write(w, w.base + static_cast<std::uint32_t>(offset), size,
                           static_cast<std::uint32_t>(value));
}

std::uint64_t a24_read(uc_engine*, std::uint64_t offset, unsigned size, void* cpu) {
    return static_cast<EmulatedCpu*>(cpu)->on_a24_read(
        iv::kVmeA24LocalBase + static_cast<std::uint32_t>(offset), size);
}

void a24_write(uc_engine*, std::uint64_t offset, unsigned size, std::uint64_t value, void* cpu) {
    static_cast<EmulatedCpu*>(cpu)->on_a24_write(
        iv::kVmeA24LocalBase + static_cast<std::uint32_t>(offset), size,
        static_cast<std::uint32_t>(value));
}

// Unicorn's MMIO accesses are aligned, of 1, 2 or 4 bytes (it splits any other).
std::uint32_t load_be(const std::uint8_t* bytes, unsigned size) {
    std::uint32_t value = 0;
    for (unsigned i = 0; i < size; ++i) {
        value = value << 8 | bytes[i];
    }
    return value;
}

void store_be(std::uint8_t* bytes, unsigned size, std::uint32_t value) {
    for (unsigned i = size; i-- > 0;) {
        bytes[i] = static_cast<std::uint8_t>(value);
        value >>= 8;
    }
}

std::uint32_t open_bus(unsigned size) {
    return size >= 4 ? devices::kOpenBus : devices::kOpenBus >> (32 - 8 * size);
}

}  // namespace

const char* to_string(CpuState state) {
    switch (state) {
        case CpuState::kIdle:
            return "idle";
        case CpuState::kRunning:
            return "running";
        case CpuState::kReturnedToMonitor:
            return "returned to the monitor";
        case CpuState::kMonitorCaughtVector:
            return "caught by the monitor";
        case CpuState::kFaulted:
            return "faulted";
    }
    return "?";
}

EmulatedCpu::EmulatedCpu(hal::BoardId board, engine::CageModel& cage, CageMemory& memory)
    : board_(board),
      cage_(cage),
      memory_(memory),
      bus_(cage.bus(board)),
      routes_(engine::routes_of(board)),
      ram_(kRamBytes),
      blocks_(kBlockSlots) {
    check(uc_open(UC_ARCH_M68K, UC_MODE_BIG_ENDIAN, &uc_), "uc_open");
    check(uc_ctl_set_cpu_model(uc_, UC_CPU_M68K_M68020), "CPU model MC68020");
    check(uc_mem_map_ptr(uc_, iv::kRamBase, ram_.size(), UC_PROT_ALL, ram_.bytes().data()),
          "map RAM");
    HostPages& own = memory_.dpram(board);
    check(uc_mem_map_ptr(uc_, iv::kDpramWindowBase, own.size(), UC_PROT_ALL, own.bytes().data()),
          "map the board's DPRAM window");
    for (unsigned b = 0; b < hal::kBoardCount; ++b) {
        const auto peer = static_cast<hal::BoardId>(b);
        vme_memory_.push_back({cage::peer_dpram_window(peer).base, iv::kDpramWindowSize,
                               memory_.dpram(peer).bytes().data(),
                               wait_states::kVmeDpram - wait_states::kLocalDram});
    }
    vme_memory_.push_back({cage::kMemoryBoardWindow.base, cage::kMemoryBoardWindow.size,
                           memory_.memory_board().bytes().data(),
                           wait_states::kVmeMemoryBoard - wait_states::kLocalDram});
    a24_hole_ = {this, iv::kVmeA24LocalBase, wait_states::kVmeA24Device, true};
    check(uc_mmio_map(uc_, iv::kVmeA24LocalBase, board::vme::kA24Size, a24_read, this, a24_write,
                      this),
          "map the A24 window");
    exceptions_ = std::make_unique<toolchain::ExceptionUnit>(uc_, kMonitorRom, "emulated CPU");
    map_device_window(iv::kDuartBase, kPage, wait_states::kLocalDuart, false);
    map_device_window(iv::mailbox::kLocalBase, kPage, 0, false);
    map_device_window(iv::kVmeA16LocalBase, board::vme::kA16Size, wait_states::kVmeA16Device, true);
    uc_hook hook;
    check(uc_hook_add(uc_, &hook, UC_HOOK_BLOCK, reinterpret_cast<void*>(block_hook), this, 1, 0),
          "block hook");
    check(
        uc_hook_add(uc_, &hook, UC_HOOK_INTR, reinterpret_cast<void*>(interrupt_hook), this, 1, 0),
        "interrupt hook");
    check(uc_hook_add(uc_, &hook, UC_HOOK_MEM_UNMAPPED, reinterpret_cast<void*>(unmapped_hook),
                      this, 1, 0),
          "unmapped-access hook");
    // Consulted only while the TLB is Unicorn's virtual one (refuse_data_accesses).
    check(uc_hook_add(uc_, &hook, UC_HOOK_TLB_FILL, reinterpret_cast<void*>(tlb_fill_hook), this, 1,
                      0),
          "TLB fill hook");
}

EmulatedCpu::~EmulatedCpu() {
    uc_close(uc_);
}

void EmulatedCpu::map_device_window(std::uint32_t base, std::uint32_t size,
                                    std::uint32_t wait_states, bool vme) {
    windows_.push_back({this, base, wait_states, vme});
    check(
        uc_mmio_map(uc_, base, size, device_read, &windows_.back(), device_write, &windows_.back()),
        "map a device window");
}

void EmulatedCpu::load(std::uint32_t address, std::span<const std::uint8_t> bytes) {
    const std::uint64_t end = std::uint64_t{address} + bytes.size();
    if (address < iv::kRamBase || end > std::uint64_t{iv::kRamBase} + iv::kRamSize) {
        throw std::out_of_range(std::string("emulated ") + hal::to_string(board_) +
                                " CPU: load at " + hex(address) + " of " +
                                std::to_string(bytes.size()) + " bytes is outside the board's RAM");
    }
    check(uc_mem_write(uc_, address, bytes.data(), bytes.size()), "load");
    // Code loaded again (an image booted a second time) must not run from stale
    // translations or be charged stale costs.
    check(uc_ctl_remove_cache(uc_, address, end), "drop translated blocks");
    costs_.invalidate(address, static_cast<std::uint32_t>(bytes.size()));
    std::fill(blocks_.begin(), blocks_.end(), CachedBlock{});
    hook_movec_instructions(address, bytes);
}

// Unicorn emits a code hook's call when it translates the instruction: a block translated
// before the hook was added would run without it.
void EmulatedCpu::watch(std::uint32_t address, Watch reached) {
    watches_.push_back({this, std::move(reached)});
    uc_hook hook;
    check(uc_hook_add(uc_, &hook, UC_HOOK_CODE, reinterpret_cast<void*>(watch_hook),
                      &watches_.back(), address, address),
          "watch hook");
    check(uc_ctl_remove_cache(uc_, address, std::uint64_t{address} + 1), "drop translated blocks");
}

std::uint32_t EmulatedCpu::read_long(std::uint32_t address) {
    if (address < iv::kRamBase ||
        std::uint64_t{address} + 4 > std::uint64_t{iv::kRamBase} + iv::kRamSize) {
        throw std::out_of_range(std::string("emulated ") + hal::to_string(board_) +
                                " CPU: read at " + hex(address) + " is outside the board's RAM");
    }
    std::uint8_t bytes[4];
    check(uc_mem_read(uc_, address, bytes, sizeof bytes), "read memory");
    return std::uint32_t{bytes[0]} << 24 | std::uint32_t{bytes[1]} << 16 |
           std::uint32_t{bytes[2]} << 8 | bytes[3];
}

std::uint32_t EmulatedCpu::load(const srec::Image& image) {
    if (!image.entry()) {
        throw std::invalid_argument(std::string("emulated ") + hal::to_string(board_) +
                                    " CPU: the image has no entry address");
    }
    image.for_each_chunk(
        [&](std::uint32_t address, std::span<const std::uint8_t> bytes) { load(address, bytes); });
    return *image.entry();
}

// MOVEC Rn, VBR is rare (start-up sets VBR once): a code hook on exactly those
// addresses costs nothing anywhere else. A match inside data or another instruction's
// extension words is never executed as an instruction there, so its hook never runs.
void EmulatedCpu::hook_movec_instructions(std::uint32_t address,
                                          std::span<const std::uint8_t> bytes) {
    for (std::size_t i = (address & 1); i + 4 <= bytes.size(); i += 2) {
        const auto opcode = static_cast<std::uint16_t>(bytes[i] << 8 | bytes[i + 1]);
        const auto extension = static_cast<std::uint16_t>(bytes[i + 2] << 8 | bytes[i + 3]);
        if (!toolchain::is_movec_to_vbr(opcode, extension)) {
            continue;
        }
        const auto at = address + static_cast<std::uint32_t>(i);
        if (std::find(movec_hooked_.begin(), movec_hooked_.end(), at) != movec_hooked_.end()) {
            continue;
        }
        uc_hook hook;
        check(uc_hook_add(uc_, &hook, UC_HOOK_CODE, reinterpret_cast<void*>(movec_hook), this, at,
                          at),
              "MOVEC-to-VBR hook");
        movec_hooked_.push_back(at);
    }
}

void EmulatedCpu::start(std::uint32_t entry) {
    const std::span<std::uint8_t> stack =
        ram_.bytes().subspan(iv::kDpramWindowBase - iv::kStackSize, iv::kStackSize);
    std::fill(stack.begin(), stack.end(), kStackPaint);
    timing_ = {};
    requests_ = 0;
    exceptions_->reset(iv::kRamBase);  // the monitor's vector table: the bottom of RAM
    toolchain::write_register(uc_, UC_M68K_REG_SR, 0x2700);
    toolchain::write_register(uc_, UC_M68K_REG_A7, kMonitorStack);
    pc_ = entry;
    pending_end_ = 0;
    pending_credit_ = 0;
    pending_credit_worst_ = 0;
    stopped_ = false;
    if (fault_pending_) {
        refuse_data_accesses(false);
    }
    fault_.clear();
    bus_fault_.clear();
    state_ = CpuState::kRunning;
}

std::uint64_t EmulatedCpu::run(std::uint64_t cycle_budget) {
    if (!running() || cycle_budget == 0) {
        return 0;
    }
    const std::uint64_t start = stats_.cycles;
    budget_end_ = start + cycle_budget;
    while (running() && stats_.cycles < budget_end_) {
        if (stopped_) {
            if (!interrupt_above_mask()) {
                idle_until(budget_end_);
                break;
            }
            stopped_ = false;  // the block at pc_ takes the request
        }
        emulate();
        if (!stopped_) {
            break;
        }
    }
    return stats_.cycles - start;
}

void EmulatedCpu::emulate() {
    uc_err err = UC_ERR_OK;
    do {
        resume_ = false;
        stop_pc_ = kNoStopPc;
        err = uc_emu_start(uc_, pc_, kNoExit, 0, 0);
        pc_ = stop_pc_ != kNoStopPc ? stop_pc_ : toolchain::read_register(uc_, UC_M68K_REG_PC);
        if (!running()) {
            return;
        }
        // Neither a hook's stop nor the run's end: a refused access (its instruction's
        // PC restored), or a STOP.
        const bool ended_itself = stop_pc_ == kNoStopPc;
        if (fault_pending_ && ended_itself && (err == UC_ERR_EXCEPTION || err == UC_ERR_OK)) {
            take_bus_error(err == UC_ERR_OK && stopped_at(pc_) ? pc_ - kStopBytes : pc_);
            pc_ = toolchain::read_register(uc_, UC_M68K_REG_PC);
            resume_ = running();
            err = UC_ERR_OK;
        } else if (err == UC_ERR_OK && ended_itself) {
            if (stopped_at(pc_)) {
                stopped_ = true;
                return;
            }
            end(CpuState::kFaulted,
                where() + ": emulation ended at " + hex(pc_) + " without a STOP or the monitor");
        }
    } while (resume_ && err == UC_ERR_OK && running());
    if (running() && err != UC_ERR_OK) {
        end(CpuState::kFaulted, std::string("emulation error: ") + uc_strerror(err));
    }
}

// QEMU leaves PC past STOP #imm when it halts there.
bool EmulatedCpu::stopped_at(std::uint32_t pc) {
    std::uint8_t opcode[2] = {};
    return uc_mem_read(uc_, pc - kStopBytes, opcode, sizeof opcode) == UC_ERR_OK &&
           (opcode[0] << 8 | opcode[1]) == kOpcodeStop;
}

bool EmulatedCpu::interrupt_above_mask() {
    if ((cage_.raised_routes() & routes_) != requests_) {
        note_requests();
    }
    if (requests_ == 0) {
        return false;
    }
    const unsigned mask = (toolchain::read_register(uc_, UC_M68K_REG_SR) & kIplMask) >> kIplShift;
    return engine::pending_interrupt(cage_, board_).level > mask;
}

// Time passes in STOP at both cases alike; no instruction runs.
void EmulatedCpu::idle_until(std::uint64_t cycles) {
    if (stats_.cycles >= cycles) {
        return;
    }
    const std::uint64_t idle = cycles - stats_.cycles;
    stats_.cycles += idle;
    stats_.worst_case_cycles += idle;
    stats_.idle_cycles += idle;
}

std::uint32_t EmulatedCpu::reg(int id) {
    return toolchain::read_register(uc_, id);
}

const CpuStats& EmulatedCpu::stats() {
    stats_.exceptions = exceptions_->counts();
    return stats_;
}

// Unicorn calls the block hook before the block's first instruction and checks for a
// stop right after it, so a block the hook stops does not run and is not charged. A new
// PC written there does not take effect until the block has run, so an interrupt is
// taken by stopping there and starting again from the entry stub. After such a stop the
// PC register may still hold the start of an earlier block of a chain of translated
// blocks (QEMU writes it only where a chain is left), so run() starts again from the
// address the hook noted.
void EmulatedCpu::on_block(std::uint32_t address, std::uint32_t size) {
    if (!running()) {
        uc_emu_stop(uc_);
        return;
    }
    if (pending_end_ != 0 && address == pending_end_) {
        stats_.cycles -= pending_credit_;  // the last block's branch was not taken
        stats_.worst_case_cycles -= pending_credit_worst_;
    }
    pending_end_ = 0;
    if (fault_pending_) {
        take_bus_error(address);
        if (running()) {
            resume_ = true;  // at the bus fault entry, which run() starts again from
            stop_pc_ = toolchain::read_register(uc_, UC_M68K_REG_PC);
        }
        uc_emu_stop(uc_);
        return;
    }
    if (stats_.cycles >= budget_end_) {
        stop_pc_ = address;
        uc_emu_stop(uc_);
        return;
    }
    if (exceptions_->in_monitor(address)) {
        pc_ = address;
        monitor_vector_ = exceptions_->monitor_vector(address);
        end(CpuState::kMonitorCaughtVector,
            monitor_vector_ == iv::vector::kBusError ? bus_fault_ : std::string());
        return;
    }
    if ((cage_.raised_routes() & routes_) != requests_) {
        note_requests();
    }
    if (requests_ != 0 && !exceptions_->in_stubs(address)) {
        const engine::PendingInterrupt request = engine::pending_interrupt(cage_, board_);
        ExceptionEvent event;
        if (exceptions_->offer_interrupt(request.level, request.vector, address, event)) {
            if (event.outcome == ExceptionOutcome::kContinue) {
                resume_ = true;  // at the entry stub, which run() starts again from
                stop_pc_ = toolchain::read_register(uc_, UC_M68K_REG_PC);
                uc_emu_stop(uc_);
            }
            settle(event, request.level);
            return;
        }
    }
    block_ = address;
    const CachedBlock& block = block_at(address, size);
    stats_.cycles += block.taken;
    stats_.worst_case_cycles += block.taken_worst;
    stats_.instructions += block.instructions;
    if (profiling_) {
        BlockProfile& p = profile_[address];
        ++p.runs;
        p.cycles += block.taken;
    }
    stats_.unknown_instructions += block.unknown;
    ++stats_.blocks;
    if (block.uses_fpu) {
        exceptions_->note_fpu_instruction();
    }
    if (block.fell_through != 0 || block.fell_through_worst != 0) {
        pending_end_ = address + block.size;
        pending_credit_ = block.fell_through;
        pending_credit_worst_ = block.fell_through_worst;
    }
}

const EmulatedCpu::CachedBlock& EmulatedCpu::block_at(std::uint32_t address, std::uint32_t size) {
    CachedBlock& slot = blocks_[(address >> 1) % kBlockSlots];
    if (slot.size == size && slot.address == address && size != 0) {
        return slot;
    }
    const BlockCost cost = costs_.block(address, code_bytes(address, size));
    const std::uint32_t waits = wait_states::kLocalDram * (cost.reads + cost.writes);
    const Cycles& charged = cost.ends_in_transfer ? cost.taken : cost.fallthrough;
    slot.address = address;
    slot.size = size;
    slot.instructions = cost.instructions;
    slot.taken = charged.cache + waits;
    slot.fell_through = cost.ends_in_transfer
                            ? static_cast<std::int32_t>(cost.taken.cache) -
                                  static_cast<std::int32_t>(cost.fallthrough.cache)
                            : 0;
    slot.taken_worst = charged.worst + waits;
    slot.fell_through_worst = cost.ends_in_transfer
                                  ? static_cast<std::int32_t>(cost.taken.worst) -
                                        static_cast<std::int32_t>(cost.fallthrough.worst)
                                  : 0;
    slot.unknown = cost.unknown;
    slot.uses_fpu = cost.fpu_instructions != 0;
    return slot;
}

std::span<const std::uint8_t> EmulatedCpu::code_bytes(std::uint32_t address, std::uint32_t size) {
    if (std::uint64_t{address} + size <= ram_.size()) {
        return ram_.bytes().subspan(address, size);
    }
    scratch_.resize(size);
    if (uc_mem_read(uc_, address, scratch_.data(), size) != UC_ERR_OK) {
        scratch_.clear();
    }
    return scratch_;
}

// Unicorn leaves PC on the instruction that raised the exception: with a bus error
// pending, that instruction runs again after it.
void EmulatedCpu::on_interrupt(std::uint32_t vector) {
    if (!running()) {
        return;
    }
    if (fault_pending_) {
        take_bus_error(toolchain::read_register(uc_, UC_M68K_REG_PC));
        return;
    }
    settle(exceptions_->on_interrupt_hook(vector));
}

void EmulatedCpu::on_movec(std::uint32_t address) {
    exceptions_->on_movec_to_control(address);
}

// The requests that came up or went down since the last block start, for the latency.
void EmulatedCpu::note_requests() {
    const std::uint32_t now = cage_.raised_routes() & routes_;
    for (std::uint32_t changed = now ^ requests_; changed != 0; changed &= changed - 1) {
        const unsigned route = static_cast<unsigned>(std::countr_zero(changed));
        const unsigned level = board::cage::kIrqRoutes[route].level;
        if ((now >> route) & 1U) {
            timing_.request_raised(level, stats_.cycles);
        } else {
            timing_.request_lowered(level);
        }
    }
    requests_ = now;
}

std::uint32_t EmulatedCpu::stack_high_water() const {
    const std::span<const std::uint8_t> stack =
        ram_.bytes().subspan(iv::kDpramWindowBase - iv::kStackSize, iv::kStackSize);
    const auto first_used =
        std::find_if(stack.begin(), stack.end(), [](std::uint8_t b) { return b != kStackPaint; });
    return static_cast<std::uint32_t>(stack.end() - first_used);
}

void EmulatedCpu::settle(const ExceptionEvent& event, unsigned level) {
    switch (event.transition) {
        case toolchain::HandlerTransition::kNone:
            break;
        case toolchain::HandlerTransition::kEntered:
            timing_.entered(event.vector, level, {stats_.cycles, stats_.worst_case_cycles},
                            stats_.instructions);
            break;
        case toolchain::HandlerTransition::kReturned:
            timing_.returned({stats_.cycles, stats_.worst_case_cycles}, stats_.instructions);
            break;
    }
    switch (event.outcome) {
        case ExceptionOutcome::kContinue:
            return;
        case ExceptionOutcome::kReturnedToMonitor:
            end(CpuState::kReturnedToMonitor);
            return;
        case ExceptionOutcome::kMonitorCaughtVector:
            monitor_vector_ = event.vector;
            end(CpuState::kMonitorCaughtVector,
                event.vector == iv::vector::kBusError ? bus_fault_ : std::string());
            return;
        case ExceptionOutcome::kError:
            end(CpuState::kFaulted, where() + ": " + event.error);
            return;
    }
}

void EmulatedCpu::end(CpuState state, std::string fault) {
    state_ = state;
    fault_ = std::move(fault);
    uc_emu_stop(uc_);
}

std::string EmulatedCpu::where() const {
    // Unicorn brings PC up to date at block starts and exceptions, not at every access.
    return std::string("the ") + hal::to_string(board_) + " CPU (PC " +
           hex(toolchain::read_register(uc_, UC_M68K_REG_PC)) + ", in the block at " + hex(block_) +
           ")";
}

void EmulatedCpu::charge_wait(std::uint32_t clocks) {
    stats_.cycles += clocks;
    stats_.worst_case_cycles += clocks;
    stats_.wait_cycles += clocks;
}

std::uint32_t EmulatedCpu::on_device_read(const DeviceWindow& window, std::uint32_t address,
                                          unsigned size) {
    ++stats_.device_accesses;
    charge_wait(window.wait_states);
    // Unicorn's MMIO accesses are 1, 2 or 4 bytes, the AccessSize values.
    const std::uint32_t value = bus_.read(address, static_cast<devices::AccessSize>(size));
    check_bus_error(window, address, size, false, open_bus(size));
    return value;
}

void EmulatedCpu::on_device_write(const DeviceWindow& window, std::uint32_t address, unsigned size,
                                  std::uint32_t value) {
    ++stats_.device_accesses;
    charge_wait(window.wait_states);
    bus_.write(address, static_cast<devices::AccessSize>(size), value);
    check_bus_error(window, address, size, true, value);
}

EmulatedCpu::VmeMemory* EmulatedCpu::vme_memory_at(std::uint32_t address) {
    for (VmeMemory& memory : vme_memory_) {
        if (address - memory.base < memory.size) {
            return &memory;
        }
    }
    return nullptr;
}

std::uint32_t EmulatedCpu::on_a24_read(std::uint32_t address, unsigned size) {
    VmeMemory* memory = vme_memory_at(address);
    if (memory == nullptr) {
        return on_device_read(a24_hole_, address, size);
    }
    ++stats_.vme_memory_accesses;
    charge_wait(memory->extra_wait);
    return load_be(memory->bytes + (address - memory->base), size);
}

void EmulatedCpu::on_a24_write(std::uint32_t address, unsigned size, std::uint32_t value) {
    VmeMemory* memory = vme_memory_at(address);
    if (memory == nullptr) {
        on_device_write(a24_hole_, address, size, value);
        return;
    }
    ++stats_.vme_memory_accesses;
    charge_wait(memory->extra_wait);
    store_be(memory->bytes + (address - memory->base), size, value);
}

void EmulatedCpu::check_bus_error(const DeviceWindow& window, std::uint32_t address, unsigned size,
                                  bool write, std::uint32_t data) {
    if (!bus_.take_bus_error()) {
        return;
    }
    if (window.vme) {
        vme_cycle_failed(address, size, write, data, window.wait_states);
        return;
    }
    end(CpuState::kFaulted, "bus error: " + where() + " " + (write ? "wrote " : "read ") +
                                std::to_string(size) + " bytes at " + hex(address) +
                                ", a local address no device decodes");
}

void EmulatedCpu::vme_cycle_failed(std::uint32_t address, unsigned size, bool write,
                                   std::uint32_t data, std::uint32_t wait) {
    const std::string cycle = std::string(write ? "wrote " : "read ") + std::to_string(size) +
                              " bytes at " + hex(address) + ", which no VME board answers";
    const devices::Iv3273Model& controller = cage_.system_controller();
    if (!controller.timer_enabled()) {
        end(CpuState::kFaulted,
            "the VMEbus hangs: " + where() + " " + cycle +
                ", and the IV-3273 bus time-out is off, so no bus error ends the cycle (a "
                "68020 waits for DTACK for ever)");
        return;
    }
    // The cycle lasted until the time-out, not the answering slave's wait already charged.
    const std::uint64_t timeout = controller.timeout_period_us() * kClocksPerMicrosecond;
    charge_wait(static_cast<std::uint32_t>(timeout > wait ? timeout - wait : 0));
    ++stats_.bus_timeouts;
    if (fault_pending_) {
        return;  // a later cycle of the same instruction: the frame names the first
    }
    pending_fault_ = {address, size, write, data};
    bus_fault_ = "bus error: " + where() + " " + cycle + " (the IV-3273 timed the cycle out)";
    refuse_data_accesses(true);
}

// Unicorn's virtual TLB asks tlb_fill_hook for every page it has no entry for; switching
// to it and flushing makes the next data access ask, and Unicorn restores the PC of the
// instruction it refuses. The CPU's own TLB is back once the bus error is taken.
void EmulatedCpu::refuse_data_accesses(bool refuse) {
    fault_pending_ = refuse;
    check(uc_ctl_tlb_mode(uc_, refuse ? UC_TLB_VIRTUAL : UC_TLB_CPU), "switch the TLB");
    check(uc_ctl_flush_tlb(uc_), "flush the TLB");
}

void EmulatedCpu::take_bus_error(std::uint32_t stacked_pc) {
    refuse_data_accesses(false);
    settle(exceptions_->take_bus_error(pending_fault_, stacked_pc));
}

void EmulatedCpu::on_unmapped(std::uint32_t address, unsigned size, bool write, bool fetch) {
    const char* what = fetch ? "fetched code" : write ? "wrote" : "read";
    end(CpuState::kFaulted, "unmapped access: " + where() + " " + what + " " +
                                std::to_string(size) + " bytes at " + hex(address) +
                                ", where nothing is mapped");
}

}  // namespace mitpar::emulated
