#include "toolchain/boot_harness/boot_harness.hpp"

#include <unicorn/unicorn.h>

#include <stdexcept>
#include <string>

namespace mitpar::toolchain {
namespace {

constexpr std::uint32_t kMonitorRomSize = 0x1000;
constexpr std::uint32_t kDuartWindowSize = 0x1000;
constexpr unsigned kVectorCount = 256;
constexpr unsigned kTrapBase = 32;
constexpr unsigned kTrap15 = 47;
constexpr std::uint16_t kMonitorReturn = 0x0063;
constexpr std::uint16_t kOpcodeMovecToControl = 0x4E7B;
constexpr std::uint16_t kOpcodeStop = 0x4E72;
constexpr std::uint16_t kControlRegisterVbr = 0x801;
constexpr std::uint32_t kSupervisorBit = 0x2000;
constexpr std::uint32_t kTraceBits = 0xC000;

// MC68681 channel A, registers on odd bytes (board_table.hpp).
constexpr std::uint64_t kDuartStatusA = 2 * 1 + 1;
constexpr std::uint64_t kDuartDataA = 2 * 3 + 1;
constexpr std::uint8_t kDuartTxReadyAndEmpty = 0x0C;
constexpr std::uint8_t kDuartRxReady = 0x01;

void check(uc_err err, const char* what) {
    if (err != UC_ERR_OK) {
        throw std::runtime_error(std::string("boot harness: ") + what + ": " + uc_strerror(err));
    }
}

void code_hook(uc_engine*, std::uint64_t address, std::uint32_t, void* harness) {
    static_cast<BootHarness*>(harness)->on_code(address);
}

void interrupt_hook(uc_engine*, std::uint32_t vector, void* harness) {
    static_cast<BootHarness*>(harness)->on_interrupt(vector);
}

std::uint64_t duart_read(uc_engine*, std::uint64_t offset, unsigned, void* harness) {
    return static_cast<BootHarness*>(harness)->on_duart_read(offset);
}

void duart_write(uc_engine*, std::uint64_t offset, unsigned, std::uint64_t value, void* harness) {
    static_cast<BootHarness*>(harness)->on_duart_write(offset, value);
}

}  // namespace

BootHarness::BootHarness(BootHarnessLayout layout) : layout_(layout) {
    check(uc_open(UC_ARCH_M68K, UC_MODE_BIG_ENDIAN, &uc_), "uc_open");
    check(uc_ctl_set_cpu_model(uc_, UC_CPU_M68K_M68020), "CPU model MC68020");
    check(uc_mem_map(uc_, layout_.ram_base, layout_.ram_size, UC_PROT_ALL), "map RAM");
    check(uc_mem_map(uc_, layout_.monitor_rom, kMonitorRomSize, UC_PROT_READ | UC_PROT_EXEC),
          "map monitor ROM");
    check(
        uc_mmio_map(uc_, layout_.duart_base, kDuartWindowSize, duart_read, this, duart_write, this),
        "map DUART");
    // The stand-in monitor's handlers: every entry is a STOP; the interrupt hook sees
    // a vector bound for this ROM before the CPU gets there and ends the run.
    for (std::uint32_t offset = 0; offset < kMonitorRomSize; offset += 4) {
        write_u16(layout_.monitor_rom + offset, kOpcodeStop);
        write_u16(layout_.monitor_rom + offset + 2, 0x2700);
    }
    uc_hook hook;
    check(uc_hook_add(uc_, &hook, UC_HOOK_CODE, reinterpret_cast<void*>(code_hook), this, 1, 0),
          "code hook");
    check(
        uc_hook_add(uc_, &hook, UC_HOOK_INTR, reinterpret_cast<void*>(interrupt_hook), this, 1, 0),
        "interrupt hook");
}

BootHarness::~BootHarness() {
    uc_close(uc_);
}

void BootHarness::load(std::uint32_t address, std::span<const std::uint8_t> bytes) {
    const std::uint64_t end = std::uint64_t{address} + bytes.size();
    if (address < layout_.ram_base || end > std::uint64_t{layout_.ram_base} + layout_.ram_size) {
        throw std::out_of_range("boot harness: load at 0x" + std::to_string(address) + " of " +
                                std::to_string(bytes.size()) + " bytes is outside RAM");
    }
    check(uc_mem_write(uc_, address, bytes.data(), bytes.size()), "load");
}

void BootHarness::queue_console_input(const std::string& text) {
    console_input_.insert(console_input_.end(), text.begin(), text.end());
}

BootResult BootHarness::run(std::uint32_t entry, std::uint64_t instruction_limit) {
    result_ = {};
    finished_ = false;
    instruction_limit_ = instruction_limit;
    instructions_ = 0;
    vbr_ = layout_.ram_base;  // the monitor's vector table sits at the bottom of RAM
    for (unsigned vector = 0; vector < kVectorCount; ++vector) {
        write_u32(vbr_ + 4 * vector, layout_.monitor_rom + 4 * vector);
    }
    set_reg(UC_M68K_REG_SR, 0x2700);
    set_reg(UC_M68K_REG_A7, layout_.monitor_stack);
    const uc_err err = uc_emu_start(uc_, entry, 0xFFFFFFFFu, 0, 0);
    if (!finished_) {
        result_.pc = reg(UC_M68K_REG_PC);
        if (err != UC_ERR_OK) {
            result_.stop = BootStop::kEmulationError;
            result_.error = uc_strerror(err);
        } else {
            result_.stop = BootStop::kCpuStopped;
        }
    }
    return result_;
}

void BootHarness::on_code(std::uint64_t address) {
    if (finished_) {
        return;
    }
    if (++instructions_ > instruction_limit_) {
        finish(BootStop::kInstructionLimit);
        return;
    }
    const auto pc = static_cast<std::uint32_t>(address);
    const std::uint16_t opcode = read_u16(pc);
    if (opcode == kOpcodeMovecToControl) {
        const std::uint16_t extension = read_u16(pc + 2);
        if ((extension & 0x0FFF) == kControlRegisterVbr) {
            const unsigned number = (extension >> 12) & 7;
            const bool address_register = (extension & 0x8000) != 0;
            vbr_ = reg(
                static_cast<int>((address_register ? UC_M68K_REG_A0 : UC_M68K_REG_D0) + number));
        }
    } else if (opcode == kOpcodeStop) {
        finish(BootStop::kCpuStopped);
    }
}

void BootHarness::on_interrupt(std::uint32_t vector) {
    if (finished_) {
        return;
    }
    // Unicorn leaves PC on the instruction that raised the exception. For TRAP #n the
    // 68020 stacks the address of the next instruction (TRAP is one word).
    const bool is_trap = vector >= kTrapBase && vector <= kTrap15;
    const std::uint32_t pc = reg(UC_M68K_REG_PC) + (is_trap ? 2 : 0);
    const std::uint32_t handler = read_u32(vbr_ + 4 * vector);
    const bool monitor_owns =
        handler >= layout_.monitor_rom && handler < layout_.monitor_rom + kMonitorRomSize;
    if (!monitor_owns) {
        take_exception(vector, pc);
        return;
    }
    // A Bug-style TRAP #15 is followed by its function code word.
    if (vector == kTrap15 && read_u16(pc) == kMonitorReturn) {
        finish(BootStop::kReturnedToMonitor);
    } else {
        finish(BootStop::kMonitorCaughtVector, vector);
    }
}

void BootHarness::take_exception(std::uint32_t vector, std::uint32_t stacked_pc) {
    const std::uint32_t sr = reg(UC_M68K_REG_SR);
    if ((sr & kSupervisorBit) == 0) {
        result_.error = "exception from user mode: the harness models supervisor code only";
        finish(BootStop::kEmulationError, vector);
        return;
    }
    // Format $0 frame: SR, PC, format/vector offset (MC68020 UM §6.4).
    const std::uint32_t sp = reg(UC_M68K_REG_A7) - 8;
    write_u16(sp, static_cast<std::uint16_t>(sr));
    write_u32(sp + 2, stacked_pc);
    write_u16(sp + 6, static_cast<std::uint16_t>(vector * 4));
    set_reg(UC_M68K_REG_A7, sp);
    set_reg(UC_M68K_REG_SR, (sr | kSupervisorBit) & ~kTraceBits);
    set_reg(UC_M68K_REG_PC, read_u32(vbr_ + 4 * vector));
    ++result_.exceptions_taken;
}

void BootHarness::finish(BootStop stop, unsigned vector) {
    finished_ = true;
    result_.stop = stop;
    result_.vector = vector;
    result_.pc = reg(UC_M68K_REG_PC);
    uc_emu_stop(uc_);
}

std::uint64_t BootHarness::on_duart_read(std::uint64_t offset) {
    if (offset == kDuartStatusA) {
        return kDuartTxReadyAndEmpty | (console_input_.empty() ? 0 : kDuartRxReady);
    }
    if (offset == kDuartDataA && !console_input_.empty()) {
        const char c = console_input_.front();
        console_input_.pop_front();
        return static_cast<std::uint8_t>(c);
    }
    return 0;
}

void BootHarness::on_duart_write(std::uint64_t offset, std::uint64_t value) {
    if (offset == kDuartDataA) {
        result_.console.push_back(static_cast<char>(value & 0xFF));
    }
}

std::uint32_t BootHarness::read_u32(std::uint32_t address) {
    std::uint8_t b[4] = {};
    check(uc_mem_read(uc_, address, b, sizeof b), "read");
    return std::uint32_t{b[0]} << 24 | std::uint32_t{b[1]} << 16 | std::uint32_t{b[2]} << 8 | b[3];
}

std::uint16_t BootHarness::read_u16(std::uint32_t address) {
    std::uint8_t b[2] = {};
    check(uc_mem_read(uc_, address, b, sizeof b), "read");
    return static_cast<std::uint16_t>(b[0] << 8 | b[1]);
}

void BootHarness::write_u16(std::uint32_t address, std::uint16_t value) {
    const std::uint8_t b[2] = {static_cast<std::uint8_t>(value >> 8),
                               static_cast<std::uint8_t>(value)};
    check(uc_mem_write(uc_, address, b, sizeof b), "write");
}

void BootHarness::write_u32(std::uint32_t address, std::uint32_t value) {
    write_u16(address, static_cast<std::uint16_t>(value >> 16));
    write_u16(address + 2, static_cast<std::uint16_t>(value));
}

std::uint32_t BootHarness::reg(int id) {
    std::uint32_t value = 0;
    check(uc_reg_read(uc_, id, &value), "register read");
    return value;
}

void BootHarness::set_reg(int id, std::uint32_t value) {
    check(uc_reg_write(uc_, id, &value), "register write");
}

}  // namespace mitpar::toolchain
