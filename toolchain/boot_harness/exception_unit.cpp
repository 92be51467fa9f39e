#include "toolchain/boot_harness/exception_unit.hpp"

#include <unicorn/unicorn.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace mitpar::toolchain {
namespace {

constexpr unsigned kVectorCount = 256;
constexpr unsigned kTrapBase = 32;
constexpr unsigned kTrap15 = 47;
constexpr std::uint16_t kMonitorReturn = 0x0063;
constexpr std::uint16_t kControlRegisterVbr = 0x801;
constexpr std::uint16_t kOpcodeStop = 0x4E72;
constexpr std::uint32_t kSupervisorBit = 0x2000;
constexpr std::uint32_t kTraceBits = 0xC000;
constexpr std::uint32_t kIplMask = 0x0700;
constexpr unsigned kIplShift = 8;
constexpr unsigned kIllegalInstruction = 4;
constexpr unsigned kBusErrorVector = 2;
constexpr std::uint32_t kPage = 0x1000;
constexpr unsigned kFormatShift = 12;
constexpr std::uint16_t kVectorOffsetMask = 0x0FFF;
constexpr std::uint32_t kFormatZeroBytes = 8;

// The stubs sit in two pages above the monitor's ROM: code page, then data page.
// Data page: what the entry stub stacks and where it goes.
constexpr std::uint32_t kSlotSr = 0x0;          // word: the interrupted SR, stored by the CPU
constexpr std::uint32_t kSlotFormat = 0x2;      // word: format 0 and the vector offset
constexpr std::uint32_t kSlotPc = 0x4;          // long: where to return
constexpr std::uint32_t kSlotNewSr = 0x8;       // word: supervisor, no trace, the new mask
constexpr std::uint32_t kSlotHandler = 0xC;     // long: the vector's handler
constexpr std::uint32_t kSlotFrameRest = 0x10;  // long: a longer frame's bytes past 8
constexpr std::uint32_t kReturnStub = 0x40;     // in the code page
constexpr std::uint32_t kBusFaultStub = 0x80;   // in the code page

// Entry: move.w sr, (sr).l (MOVE from SR leaves the condition codes alone);
// move.w (format).l, -(sp); move.l (pc).l, -(sp); move.w (sr).l, -(sp); move.w
// (new sr).l, sr; move.l (handler).l, -(sp); rts.
// The bus fault entry is the same after suba.l (frame rest).l, sp (SUBA leaves the
// condition codes alone), which steps over the rest of the frame, written beforehand.
std::vector<std::uint16_t> entry_stub(std::uint32_t data, bool longer_frame) {
    std::vector<std::uint16_t> code;
    const auto op = [&](std::uint16_t opcode, std::uint32_t slot) {
        code.push_back(opcode);
        code.push_back(static_cast<std::uint16_t>((data + slot) >> 16));
        code.push_back(static_cast<std::uint16_t>(data + slot));
    };
    op(0x40F9, kSlotSr);
    if (longer_frame) {
        op(0x9FF9, kSlotFrameRest);
    }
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

}  // namespace

void check_unicorn(int err, const char* who, const char* what) {
    if (err != UC_ERR_OK) {
        throw std::runtime_error(std::string(who) + ": " + what + ": " +
                                 uc_strerror(static_cast<uc_err>(err)));
    }
}

std::uint16_t read_u16(uc_struct* uc, std::uint32_t address) {
    std::uint8_t b[2] = {};
    check_unicorn(uc_mem_read(uc, address, b, sizeof b), "68020", "read");
    return static_cast<std::uint16_t>(b[0] << 8 | b[1]);
}

std::uint32_t read_u32(uc_struct* uc, std::uint32_t address) {
    return std::uint32_t{read_u16(uc, address)} << 16 | read_u16(uc, address + 2);
}

void write_u16(uc_struct* uc, std::uint32_t address, std::uint16_t value) {
    const std::uint8_t b[2] = {static_cast<std::uint8_t>(value >> 8),
                               static_cast<std::uint8_t>(value)};
    check_unicorn(uc_mem_write(uc, address, b, sizeof b), "68020", "write");
}

void write_u32(uc_struct* uc, std::uint32_t address, std::uint32_t value) {
    write_u16(uc, address, static_cast<std::uint16_t>(value >> 16));
    write_u16(uc, address + 2, static_cast<std::uint16_t>(value));
}

std::uint32_t read_register(uc_struct* uc, int id) {
    std::uint32_t value = 0;
    check_unicorn(uc_reg_read(uc, id, &value), "68020", "register read");
    return value;
}

void write_register(uc_struct* uc, int id, std::uint32_t value) {
    check_unicorn(uc_reg_write(uc, id, &value), "68020", "register write");
}

bool is_movec_to_vbr(std::uint16_t opcode, std::uint16_t extension) {
    return opcode == kOpcodeMovecToControl && (extension & 0x0FFF) == kControlRegisterVbr;
}

bool is_fpu_instruction(std::uint16_t opcode) {
    return (opcode & kFpuInstructionMask) == kFpuInstruction;
}

ExceptionUnit::ExceptionUnit(uc_struct* uc, std::uint32_t monitor_rom, const char* who)
    : uc_(uc),
      monitor_rom_(monitor_rom),
      stub_code_(monitor_rom + kPage),
      stub_data_(monitor_rom + 2 * kPage) {
    check_unicorn(uc_mem_map(uc_, monitor_rom_, kMonitorRomSize, UC_PROT_READ | UC_PROT_EXEC), who,
                  "map monitor ROM");
    check_unicorn(uc_mem_map(uc_, stub_code_, 2 * kPage, UC_PROT_ALL), who, "map exception stubs");
    std::uint32_t at = stub_code_;
    for (const std::uint16_t word : entry_stub(stub_data_, false)) {
        write_u16(uc_, at, word);
        at += 2;
    }
    at = stub_code_ + kBusFaultStub;
    for (const std::uint16_t word : entry_stub(stub_data_, true)) {
        write_u16(uc_, at, word);
        at += 2;
    }
    at = stub_code_ + kReturnStub;
    for (const std::uint16_t word : kReturnCode) {
        write_u16(uc_, at, word);
        at += 2;
    }
    // The stand-in monitor's handlers: every entry is a STOP; the interrupt hook sees
    // a vector bound for this ROM before the CPU gets there and ends the run.
    for (std::uint32_t offset = 0; offset < kMonitorRomSize; offset += 4) {
        write_u16(uc_, monitor_rom_ + offset, kOpcodeStop);
        write_u16(uc_, monitor_rom_ + offset + 2, 0x2700);
    }
}

void ExceptionUnit::reset(std::uint32_t table_base) {
    vbr_ = table_base;
    fpu_null_ = true;
    counts_ = {};
    for (unsigned vector = 0; vector < kVectorCount; ++vector) {
        write_u32(uc_, vbr_ + 4 * vector, monitor_rom_ + 4 * vector);
    }
}

void ExceptionUnit::on_movec_to_control(std::uint32_t pc) {
    const std::uint16_t extension = read_u16(uc_, pc + 2);
    if (is_movec_to_vbr(read_u16(uc_, pc), extension)) {
        const unsigned number = (extension >> 12) & 7;
        const bool address_register = (extension & 0x8000) != 0;
        vbr_ = reg(static_cast<int>((address_register ? UC_M68K_REG_A0 : UC_M68K_REG_D0) + number));
    }
}

ExceptionEvent ExceptionUnit::on_interrupt_hook(std::uint32_t vector) {
    if (vector == kUnicornRte) {
        return return_from_exception();
    }
    // Unicorn leaves PC on the instruction that raised the exception. For TRAP #n the
    // 68020 stacks the address of the next instruction (TRAP is one word).
    const bool is_trap = vector >= kTrapBase && vector <= kTrap15;
    const std::uint32_t pc = reg(UC_M68K_REG_PC) + (is_trap ? 2 : 0);
    if (vector == kIllegalInstruction && emulate_fpu_state_frame(pc)) {
        return {};
    }
    const std::uint32_t handler = read_u32(uc_, vbr_ + 4 * vector);
    ExceptionEvent event;
    if (!in_monitor(handler)) {
        if (take(vector, pc, 0, event, stub_code_)) {
            ++counts_.exceptions_taken;
        }
        return event;
    }
    // A Bug-style TRAP #15 is followed by its function code word.
    event.vector = vector;
    event.outcome = vector == kTrap15 && read_u16(uc_, pc) == kMonitorReturn
                        ? ExceptionOutcome::kReturnedToMonitor
                        : ExceptionOutcome::kMonitorCaughtVector;
    return event;
}

// The unit stacks format-0 frames and the bus cycle fault frames; RTE through a bus
// fault frame continues at its PC (take_bus_error), so the frame's top is rewritten as a
// format-0 frame with the same SR and PC, which the return stub then takes.
ExceptionEvent ExceptionUnit::return_from_exception() {
    const std::uint32_t sp = reg(UC_M68K_REG_A7);
    const std::uint16_t format_word = read_u16(uc_, sp + 6);
    const unsigned format = format_word >> kFormatShift;
    std::uint32_t frame_bytes = kFormatZeroBytes;
    if (format == bus_fault_frame::kShortFormat) {
        frame_bytes = bus_fault_frame::kShortBytes;
    } else if (format == bus_fault_frame::kLongFormat) {
        frame_bytes = bus_fault_frame::kLongBytes;
    } else if (format != 0) {
        return {ExceptionOutcome::kError, 0,
                "RTE through a format " + std::to_string(format) +
                    " frame, which the emulation does not model"};
    }
    if (frame_bytes != kFormatZeroBytes) {
        const std::uint16_t sr = read_u16(uc_, sp);
        const std::uint32_t pc = read_u32(uc_, sp + 2);
        const std::uint32_t top = sp + frame_bytes - kFormatZeroBytes;
        write_u16(uc_, top, sr);
        write_u32(uc_, top + 2, pc);
        write_u16(uc_, top + 6, format_word & kVectorOffsetMask);
        set_reg(UC_M68K_REG_A7, top);
    }
    set_reg(UC_M68K_REG_PC, stub_code_ + kReturnStub);
    ExceptionEvent event;
    event.transition = HandlerTransition::kReturned;
    return event;
}

bool ExceptionUnit::offer_interrupt(unsigned level, std::uint8_t vector, std::uint32_t pc,
                                    ExceptionEvent& event) {
    const std::uint32_t sr = reg(UC_M68K_REG_SR);
    if (level == 0 || level <= ((sr & kIplMask) >> kIplShift)) {
        return false;
    }
    if (take(vector, pc, level, event, stub_code_)) {
        ++counts_.interrupts_taken;
    }
    return true;
}

ExceptionEvent ExceptionUnit::take_bus_error(const BusFault& fault, std::uint32_t stacked_pc) {
    namespace frame = bus_fault_frame;
    ExceptionEvent event;
    event.vector = kBusErrorVector;
    if (in_monitor(read_u32(uc_, vbr_ + 4 * kBusErrorVector))) {
        event.outcome = ExceptionOutcome::kMonitorCaughtVector;
        return event;
    }
    // Everything past the first 8 bytes, written below the stack pointer for the stub to
    // step over; the internal registers and pipe stages are not modelled and stay zero.
    const bool long_frame = !fault.write;
    const std::uint32_t bytes = long_frame ? frame::kLongBytes : frame::kShortBytes;
    const std::uint32_t frame_base = reg(UC_M68K_REG_A7) - bytes;
    std::vector<std::uint8_t> zeros(bytes - kFormatZeroBytes, 0);
    check_unicorn(uc_mem_write(uc_, frame_base + kFormatZeroBytes, zeros.data(), zeros.size()),
                  "68020", "bus fault frame");
    const std::uint16_t size = fault.size == 1   ? frame::kSizeByte
                               : fault.size == 2 ? frame::kSizeWord
                                                 : frame::kSizeLong;
    const auto status =
        static_cast<std::uint16_t>(frame::kDataFault | (fault.write ? 0 : frame::kRead) |
                                   size << frame::kSizeShift | frame::kSupervisorData);
    write_u16(uc_, frame_base + frame::kSpecialStatusWord, status);
    write_u32(uc_, frame_base + frame::kFaultAddress, fault.address);
    if (fault.write) {
        write_u32(uc_, frame_base + frame::kDataOutputBuffer, fault.data);
    } else {
        write_u32(uc_, frame_base + frame::kDataInputBuffer, fault.data);
    }
    write_u32(uc_, stub_data_ + kSlotFrameRest, bytes - kFormatZeroBytes);
    if (take(kBusErrorVector, stacked_pc, 0, event, stub_code_ + kBusFaultStub)) {
        const unsigned format = long_frame ? frame::kLongFormat : frame::kShortFormat;
        write_u16(uc_, stub_data_ + kSlotFormat,
                  static_cast<std::uint16_t>(format << kFormatShift | kBusErrorVector * 4));
        ++counts_.exceptions_taken;
        ++counts_.bus_errors;
    }
    return event;
}

// FSAVE/FRESTORE with the address modes an interrupt entry uses; anything else stays
// the illegal instruction Unicorn made of it.
bool ExceptionUnit::emulate_fpu_state_frame(std::uint32_t pc) {
    const std::uint16_t opcode = read_u16(uc_, pc);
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
            write_u32(uc_, at + offset, 0);
        }
        if (!fpu_null_) {
            write_u32(uc_, at, kIdleFrameHeader);
            write_u32(uc_, at + bytes - 4, kIdleFrameLast);
        }
        ++counts_.fsaves;
    } else if (kind == kFrestore && (mode == kModePostincrement || mode == kModeIndirect)) {
        const std::uint32_t at = reg(an);
        const std::uint32_t header = read_u32(uc_, at);
        fpu_null_ = (header >> 24) == 0;
        if (mode == kModePostincrement) {
            set_reg(an, at + 4 + (fpu_null_ ? 0 : (header >> 16) & 0xFF));
        }
        ++counts_.frestores;
    } else {
        return false;
    }
    set_reg(UC_M68K_REG_PC, pc + 2);
    return true;
}

bool ExceptionUnit::take(std::uint32_t vector, std::uint32_t stacked_pc, unsigned level,
                         ExceptionEvent& event, std::uint32_t entry) {
    const std::uint32_t sr = reg(UC_M68K_REG_SR);  // the system byte only: no condition codes
    if ((sr & kSupervisorBit) == 0) {
        event = {ExceptionOutcome::kError, vector,
                 "exception from user mode: the emulation models supervisor code only"};
        return false;
    }
    // The entry stub stacks a format-0 frame: SR, PC, format/vector offset (MC68020 UM
    // §6.4), and goes to the handler with the new SR.
    std::uint32_t new_sr = (sr | kSupervisorBit) & ~kTraceBits;
    if (level != 0) {
        new_sr = (new_sr & ~kIplMask) | (level << kIplShift);
    }
    write_u16(uc_, stub_data_ + kSlotFormat, static_cast<std::uint16_t>(vector * 4));
    write_u32(uc_, stub_data_ + kSlotPc, stacked_pc);
    write_u16(uc_, stub_data_ + kSlotNewSr, static_cast<std::uint16_t>(new_sr));
    write_u32(uc_, stub_data_ + kSlotHandler, read_u32(uc_, vbr_ + 4 * vector));
    set_reg(UC_M68K_REG_PC, entry);
    event.vector = vector;
    event.transition = HandlerTransition::kEntered;
    return true;
}

}  // namespace mitpar::toolchain
