#include "toolchain/boot_harness/boot_harness.hpp"

#include <unicorn/unicorn.h>

#include <stdexcept>
#include <string>
#include <vector>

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
constexpr std::uint32_t kIplMask = 0x0700;
constexpr unsigned kIplShift = 8;
constexpr unsigned kIllegalInstruction = 4;
// Unicorn hands RTE to the interrupt hook as QEMU's EXCP_RTE instead of doing it.
constexpr std::uint32_t kUnicornRte = 0x100;

// The harness's exception processing runs as 68020 code in two pages above the monitor's:
// Unicorn's SR register holds no condition codes (they live in QEMU's lazy flags), so
// only the CPU itself can stack them and take them back. Code page, then data page.
constexpr std::uint32_t kStubCode = kMonitorRomSize;
constexpr std::uint32_t kStubData = kMonitorRomSize + 0x1000;
constexpr std::uint32_t kStubBytes = 0x2000;
// Data page: what the entry stub stacks and where it goes.
constexpr std::uint32_t kSlotSr = 0x0;       // word: the interrupted SR, stored by the CPU
constexpr std::uint32_t kSlotFormat = 0x2;   // word: format 0 and the vector offset
constexpr std::uint32_t kSlotPc = 0x4;       // long: where to return
constexpr std::uint32_t kSlotNewSr = 0x8;    // word: supervisor, no trace, the new mask
constexpr std::uint32_t kSlotHandler = 0xC;  // long: the vector's handler
constexpr std::uint32_t kReturnStub = 0x40;  // in the code page

// Entry: move.w sr, (sr).l (MOVE from SR leaves the condition codes alone);
// move.w (format).l, -(sp); move.l (pc).l, -(sp); move.w (sr).l, -(sp); move.w
// (new sr).l, sr; move.l (handler).l, -(sp); rts.
std::vector<std::uint16_t> entry_stub(std::uint32_t data) {
    std::vector<std::uint16_t> code;
    const auto op = [&](std::uint16_t opcode, std::uint32_t slot) {
        code.insert(code.end(), {opcode, static_cast<std::uint16_t>((data + slot) >> 16),
                                 static_cast<std::uint16_t>(data + slot)});
    };
    op(0x40F9, kSlotSr);
    op(0x3F39, kSlotFormat);
    op(0x2F39, kSlotPc);
    op(0x3F39, kSlotSr);
    op(0x46F9, kSlotNewSr);
    op(0x2F39, kSlotHandler);
    code.push_back(0x4E75);
    return code;
}

// RTE of a format-0 frame: move.l 2(sp), 4(sp) (PC over the format word); move.w (sp),
// sr; addq.l #4, sp; rts (neither touches the condition codes; Unicorn has no RTR).
constexpr std::uint16_t kReturnCode[] = {0x2F6F, 0x0002, 0x0004, 0x46D7, 0x588F, 0x4E75};

// 68881 (coprocessor id 1) opcodes: every instruction with the top byte 0xF2, and the
// state-frame pair, whose effective address is in the low six bits.
constexpr std::uint16_t kFpuInstructionMask = 0xFF00;
constexpr std::uint16_t kFpuInstruction = 0xF200;
constexpr std::uint16_t kStateFrameMask = 0xFFC0;
constexpr std::uint16_t kFsave = 0xF300;
constexpr std::uint16_t kFrestore = 0xF340;
constexpr unsigned kModeIndirect = 2;                   // (An)
constexpr unsigned kModePostincrement = 3;              // (An)+
constexpr unsigned kModePredecrement = 4;               // -(An)
constexpr std::uint32_t kIdleFrameHeader = 0x1F180000;  // 68881 version, 0x18 bytes follow
constexpr std::uint32_t kIdleFrameLast = 0x70000000;
constexpr std::uint32_t kIdleFrameBytes = 28;
constexpr std::uint32_t kPageSize = 0x1000;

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

void block_hook(uc_engine*, std::uint64_t address, std::uint32_t, void* harness) {
    static_cast<BootHarness*>(harness)->on_block(address);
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

using Mapping = BootHarness::DeviceMapping;

std::uint64_t device_read(uc_engine*, std::uint64_t offset, unsigned size, void* mapping) {
    const auto& m = *static_cast<const Mapping*>(mapping);
    return m.harness->on_device_read(m.base + offset, size);
}

void device_write(uc_engine*, std::uint64_t offset, unsigned size, std::uint64_t value,
                  void* mapping) {
    const auto& m = *static_cast<const Mapping*>(mapping);
    m.harness->on_device_write(m.base + offset, size, value);
}

}  // namespace

BootHarness::BootHarness(BootHarnessLayout layout) : layout_(layout) {
    check(uc_open(UC_ARCH_M68K, UC_MODE_BIG_ENDIAN, &uc_), "uc_open");
    check(uc_ctl_set_cpu_model(uc_, UC_CPU_M68K_M68020), "CPU model MC68020");
    check(uc_mem_map(uc_, layout_.ram_base, layout_.ram_size, UC_PROT_ALL), "map RAM");
    check(uc_mem_map(uc_, layout_.monitor_rom, kMonitorRomSize, UC_PROT_READ | UC_PROT_EXEC),
          "map monitor ROM");
    check(uc_mem_map(uc_, layout_.monitor_rom + kStubCode, kStubBytes, UC_PROT_ALL),
          "map exception stubs");
    std::uint32_t at = layout_.monitor_rom + kStubCode;
    for (const std::uint16_t word : entry_stub(layout_.monitor_rom + kStubData)) {
        write_u16(at, word);
        at += 2;
    }
    at = layout_.monitor_rom + kStubCode + kReturnStub;
    for (const std::uint16_t word : kReturnCode) {
        write_u16(at, word);
        at += 2;
    }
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
    check(uc_hook_add(uc_, &hook, UC_HOOK_BLOCK, reinterpret_cast<void*>(block_hook), this, 1, 0),
          "block hook");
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

void BootHarness::queue_console_input(const std::string& text, std::uint64_t not_before) {
    for (const char c : text) {
        console_input_.push_back({c, not_before});
    }
}

bool BootHarness::console_input_ready() const {
    return !console_input_.empty() && console_input_.front().not_before <= instructions_;
}

void BootHarness::attach_devices(HarnessDevices& devices, std::span<const DeviceWindow> windows) {
    devices_ = &devices;
    for (const DeviceWindow& window : windows) {
        if (window.base % kPageSize != 0 || window.size % kPageSize != 0 || window.size == 0) {
            throw std::invalid_argument("boot harness: device window at 0x" +
                                        std::to_string(window.base) + " is not 4 KB aligned");
        }
        mappings_.push_back({this, window.base});
        check(uc_mmio_map(uc_, window.base, window.size, device_read, &mappings_.back(),
                          device_write, &mappings_.back()),
              "map devices");
    }
}

std::uint64_t BootHarness::on_device_read(std::uint64_t address, unsigned size) {
    return devices_->read(static_cast<std::uint32_t>(address), size);
}

void BootHarness::on_device_write(std::uint64_t address, unsigned size, std::uint64_t value) {
    devices_->write(static_cast<std::uint32_t>(address), size, static_cast<std::uint32_t>(value));
}

BootResult BootHarness::run(std::uint32_t entry, std::uint64_t instruction_limit) {
    result_ = {};
    finished_ = false;
    instruction_limit_ = instruction_limit;
    instructions_ = 0;
    fpu_null_ = true;
    vbr_ = layout_.ram_base;  // the monitor's vector table sits at the bottom of RAM
    for (unsigned vector = 0; vector < kVectorCount; ++vector) {
        write_u32(vbr_ + 4 * vector, layout_.monitor_rom + 4 * vector);
    }
    set_reg(UC_M68K_REG_SR, 0x2700);
    set_reg(UC_M68K_REG_A7, layout_.monitor_stack);
    const uc_err err = uc_emu_start(uc_, entry, 0xFFFFFFFFu, 0, 0);
    result_.instructions = instructions_;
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
    if (pc >= layout_.monitor_rom && pc < layout_.monitor_rom + kMonitorRomSize) {
        // Reached the monitor's handler by a jump (a chained vector), not an exception.
        finish(BootStop::kMonitorCaughtVector, (pc - layout_.monitor_rom) / 4);
        return;
    }
    const std::uint16_t opcode = read_u16(pc);
    if ((opcode & kFpuInstructionMask) == kFpuInstruction) {
        fpu_null_ = false;
    }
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

// Interrupts are taken where a translation block starts: only there has QEMU stored
// what the condition codes are made from, so the entry stub's MOVE from SR reads them
// right. The latency is at most a block (up to the next branch), as a real interrupt
// waits for the end of an instruction.
void BootHarness::on_block(std::uint64_t address) {
    const auto pc = static_cast<std::uint32_t>(address);
    const bool in_stubs =
        pc >= layout_.monitor_rom + kStubCode && pc < layout_.monitor_rom + kStubData;
    if (!finished_ && !in_stubs) {
        take_interrupt(pc);  // the block at pc runs after the handler's RTE
    }
}

void BootHarness::on_interrupt(std::uint32_t vector) {
    if (finished_) {
        return;
    }
    if (vector == kUnicornRte) {
        return_from_exception();
        return;
    }
    // Unicorn leaves PC on the instruction that raised the exception. For TRAP #n the
    // 68020 stacks the address of the next instruction (TRAP is one word).
    const bool is_trap = vector >= kTrapBase && vector <= kTrap15;
    const std::uint32_t pc = reg(UC_M68K_REG_PC) + (is_trap ? 2 : 0);
    if (vector == kIllegalInstruction && emulate_fpu_state_frame(pc)) {
        return;
    }
    const std::uint32_t handler = read_u32(vbr_ + 4 * vector);
    const bool monitor_owns =
        handler >= layout_.monitor_rom && handler < layout_.monitor_rom + kMonitorRomSize;
    if (!monitor_owns) {
        if (take_exception(vector, pc)) {
            ++result_.exceptions_taken;
        }
        return;
    }
    // A Bug-style TRAP #15 is followed by its function code word.
    if (vector == kTrap15 && read_u16(pc) == kMonitorReturn) {
        finish(BootStop::kReturnedToMonitor);
    } else {
        finish(BootStop::kMonitorCaughtVector, vector);
    }
}

// The harness stacks only format-0 frames, so that is all an RTE here returns through.
void BootHarness::return_from_exception() {
    const unsigned format = read_u16(reg(UC_M68K_REG_A7) + 6) >> 12;
    if (format != 0) {
        result_.error = "RTE through a format " + std::to_string(format) +
                        " frame, which the harness does not model";
        finish(BootStop::kEmulationError);
        return;
    }
    set_reg(UC_M68K_REG_PC, layout_.monitor_rom + kStubCode + kReturnStub);
}

bool BootHarness::take_interrupt(std::uint32_t pc) {
    if (devices_ == nullptr) {
        return false;
    }
    const InterruptRequest request = devices_->poll(instructions_);
    const std::uint32_t sr = reg(UC_M68K_REG_SR);
    if (request.level == 0 || request.level <= ((sr & kIplMask) >> kIplShift)) {
        return false;
    }
    if (take_exception(request.vector, pc, request.level)) {
        ++result_.interrupts_taken;
    }
    return true;
}

// FSAVE/FRESTORE with the address modes an interrupt entry uses; anything else stays
// the illegal instruction Unicorn made of it.
bool BootHarness::emulate_fpu_state_frame(std::uint32_t pc) {
    const std::uint16_t opcode = read_u16(pc);
    const std::uint16_t kind = opcode & kStateFrameMask;
    const unsigned mode = (opcode >> 3) & 7;
    const int an = UC_M68K_REG_A0 + (opcode & 7);
    if (kind == kFsave && (mode == kModePredecrement || mode == kModeIndirect)) {
        const std::uint32_t bytes = fpu_null_ ? 4 : kIdleFrameBytes;
        std::uint32_t at = reg(an);
        if (mode == kModePredecrement) {
            at -= bytes;
            set_reg(an, at);
        }
        for (std::uint32_t offset = 0; offset < bytes; offset += 4) {
            write_u32(at + offset, 0);
        }
        if (!fpu_null_) {
            write_u32(at, kIdleFrameHeader);
            write_u32(at + bytes - 4, kIdleFrameLast);
        }
        ++result_.fsaves;
    } else if (kind == kFrestore && (mode == kModePostincrement || mode == kModeIndirect)) {
        const std::uint32_t at = reg(an);
        const std::uint32_t header = read_u32(at);
        fpu_null_ = (header >> 24) == 0;
        if (mode == kModePostincrement) {
            set_reg(an, at + 4 + (fpu_null_ ? 0 : (header >> 16) & 0xFF));
        }
        ++result_.frestores;
    } else {
        return false;
    }
    set_reg(UC_M68K_REG_PC, pc + 2);
    return true;
}

bool BootHarness::take_exception(std::uint32_t vector, std::uint32_t stacked_pc, unsigned level) {
    const std::uint32_t sr = reg(UC_M68K_REG_SR);  // the system byte only: no condition codes
    if ((sr & kSupervisorBit) == 0) {
        result_.error = "exception from user mode: the harness models supervisor code only";
        finish(BootStop::kEmulationError, vector);
        return false;
    }
    // The entry stub stacks a format-0 frame: SR, PC, format/vector offset (MC68020 UM
    // §6.4), and goes to the handler with the new SR.
    std::uint32_t new_sr = (sr | kSupervisorBit) & ~kTraceBits;
    if (level != 0) {
        new_sr = (new_sr & ~kIplMask) | (level << kIplShift);
    }
    const std::uint32_t data = layout_.monitor_rom + kStubData;
    write_u16(data + kSlotFormat, static_cast<std::uint16_t>(vector * 4));
    write_u32(data + kSlotPc, stacked_pc);
    write_u16(data + kSlotNewSr, static_cast<std::uint16_t>(new_sr));
    write_u32(data + kSlotHandler, read_u32(vbr_ + 4 * vector));
    set_reg(UC_M68K_REG_PC, layout_.monitor_rom + kStubCode);
    return true;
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
        return kDuartTxReadyAndEmpty | (console_input_ready() ? kDuartRxReady : 0);
    }
    if (offset == kDuartDataA && console_input_ready()) {
        const char c = console_input_.front().c;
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
