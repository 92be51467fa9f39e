// The 68020's exception processing for a Unicorn MC68020 + 68881, as the boot harness
// and the emulated engine (host_sim/emulated) both need it, with a stand-in ROM monitor.
//
// Unicorn reports exceptions without taking them, so this unit does the 68020's part
// (format-0 frame, vector fetch through VBR), tracking VBR from MOVEC instructions
// because Unicorn does not expose it (the caller says where a MOVEC runs), and RTE,
// which Unicorn hands to its interrupt hook too. Unicorn's SR register has no condition
// codes (QEMU keeps them as lazy flags), so both run as 68020 code in a stub page of the
// unit's own: only the CPU can stack the condition codes and take them back. An
// interrupt is taken only where a translation block starts (QEMU has the condition
// codes' makings stored only there; a block ends at the next branch): the caller's
// block hook offers it, and it is taken when its level is above the SR mask (format-0
// frame, the mask raised to the level). Level 7's edge is not modelled.
//
// Bus errors: the caller says which data cycle failed and where execution is to go on
// (take_bus_error); the unit stacks the bus cycle fault frame the 68020 stacks for it
// (MC68020 User's Manual section 6.4): the long frame (format $B) for a read, which the
// 68020 takes inside the instruction, the short one (format $A) for a write. RTE through
// either continues at the stacked PC (see take_bus_error).
//
// Unicorn's 68020 has no FSAVE/FRESTORE (QEMU implements them for the 68040 only): the
// unit stands in for the 68881's through the illegal-instruction vector. FSAVE -(An)/(An)
// writes a null frame until the 68881 has run an instruction (the caller notes it), then
// its 28-byte idle frame (0x1F180000, 20 zero bytes, 0x70000000, as MAME's 68881 model
// writes it); FRESTORE (An)+/(An) takes a frame by its size byte, a null one putting the
// 68881 back to null. The registers themselves are Unicorn's (FMOVEM works), so what an
// interrupt entry saves and restores is real.
//
// The stand-in monitor: one ROM page whose every vector entry is a STOP; a vector bound
// for it ends the run (TRAP #15 .RETURN as the monitor return), and so does code reaching
// it by a jump, which the caller checks with in_monitor().
#pragma once

#include <cstdint>
#include <string>

struct uc_struct;

namespace mitpar::toolchain {

// Throws std::runtime_error "<who>: <what>: <Unicorn's reason>" unless err is UC_ERR_OK.
void check_unicorn(int err, const char* who, const char* what);

// Big-endian memory and registers of a Unicorn CPU; throw as check_unicorn does.
std::uint16_t read_u16(uc_struct* uc, std::uint32_t address);
std::uint32_t read_u32(uc_struct* uc, std::uint32_t address);
void write_u16(uc_struct* uc, std::uint32_t address, std::uint16_t value);
void write_u32(uc_struct* uc, std::uint32_t address, std::uint32_t value);
std::uint32_t read_register(uc_struct* uc, int id);
void write_register(uc_struct* uc, int id, std::uint32_t value);

// MOVEC Rn, Rc (to a control register), which the extension word names.
inline constexpr std::uint16_t kOpcodeMovecToControl = 0x4E7B;
// MOVEC Rn, VBR: opcode 0x4E7B, control register 0x801 in the extension's low 12 bits.
bool is_movec_to_vbr(std::uint16_t opcode, std::uint16_t extension);
// A 68881 (coprocessor 1) instruction's opcode.
bool is_fpu_instruction(std::uint16_t opcode);

enum class ExceptionOutcome {
    kContinue,             // taken, or stood in for: the CPU goes on
    kReturnedToMonitor,    // TRAP #15 .RETURN
    kMonitorCaughtVector,  // another vector the monitor owns
    kError,                // something the unit does not model (the message says what)
};

// What an event did to the handler nesting: a handler entered (the vector's), or left
// through RTE.
enum class HandlerTransition { kNone, kEntered, kReturned };

struct ExceptionEvent {
    ExceptionOutcome outcome = ExceptionOutcome::kContinue;
    unsigned vector = 0;
    std::string error;
    HandlerTransition transition = HandlerTransition::kNone;
};

struct ExceptionCounts {
    unsigned exceptions_taken = 0;  // vectored into the image's own table
    unsigned interrupts_taken = 0;  // device interrupts, likewise
    unsigned bus_errors = 0;        // bus cycle fault frames stacked for the image
    unsigned fsaves = 0;            // FSAVE / FRESTORE stood in for
    unsigned frestores = 0;
};

// A data cycle that ended in a bus error, as the bus fault frame describes it.
struct BusFault {
    std::uint32_t address = 0;  // the data cycle fault address
    unsigned size = 4;          // bytes: 1, 2 or 4
    bool write = false;
    std::uint32_t data = 0;  // a write's data (the data output buffer); a read's, as it came
};

// The bus cycle fault frames (MC68020 User's Manual section 6.4, Table 6-5): the format
// word's high nibble, the frame's size and the fields the unit fills.
namespace bus_fault_frame {
inline constexpr unsigned kShortFormat = 0xA;
inline constexpr unsigned kLongFormat = 0xB;
inline constexpr std::uint32_t kShortBytes = 32;  // 16 words
inline constexpr std::uint32_t kLongBytes = 92;   // 46 words
inline constexpr std::uint32_t kSpecialStatusWord = 0x0A;
inline constexpr std::uint32_t kFaultAddress = 0x10;
inline constexpr std::uint32_t kDataOutputBuffer = 0x18;
inline constexpr std::uint32_t kDataInputBuffer = 0x2C;  // long frame only
// Special status word: DF (a data cycle faulted; rerun it), RW (it was a read), the
// cycle's size (SIZ1-SIZ0 as the bus carries them: long 00, byte 01, word 10) and its
// function code.
inline constexpr std::uint16_t kDataFault = 0x0100;
inline constexpr std::uint16_t kRead = 0x0040;
inline constexpr unsigned kSizeShift = 4;
inline constexpr std::uint16_t kSizeByte = 1;
inline constexpr std::uint16_t kSizeWord = 2;
inline constexpr std::uint16_t kSizeLong = 0;
inline constexpr std::uint16_t kSupervisorData = 5;  // FC2-FC0
}  // namespace bus_fault_frame

class ExceptionUnit {
  public:
    static constexpr std::uint32_t kMonitorRomSize = 0x1000;
    static constexpr std::uint32_t kUnicornRte = 0x100;  // QEMU's EXCP_RTE

    // Maps the monitor's ROM page and the stub pages from monitor_rom on (three pages)
    // in uc, which must outlive the unit. `who` prefixes its errors.
    ExceptionUnit(uc_struct* uc, std::uint32_t monitor_rom, const char* who);

    // As the monitor's 'G' leaves things: its vector table at table_base (every entry
    // into its ROM), VBR there, the 68881 null, the counts zero.
    void reset(std::uint32_t table_base);

    std::uint32_t vbr() const { return vbr_; }
    // At a MOVEC to a control register (opcode at pc, before it runs): VBR takes the
    // source register when the instruction names VBR.
    void on_movec_to_control(std::uint32_t pc);
    void note_fpu_instruction() { fpu_null_ = false; }

    bool in_monitor(std::uint32_t pc) const { return pc - monitor_rom_ < kMonitorRomSize; }
    bool in_stubs(std::uint32_t pc) const { return pc - stub_code_ < kPageSize; }
    // The vector of the monitor's entry a pc in its ROM is at.
    unsigned monitor_vector(std::uint32_t pc) const { return (pc - monitor_rom_) / 4; }

    // Unicorn's interrupt hook: RTE, FSAVE/FRESTORE, the image's own exceptions and the
    // monitor's vectors.
    ExceptionEvent on_interrupt_hook(std::uint32_t vector);
    // A device interrupt offered where the block at pc starts: taken (true) when level is
    // above the SR mask; `event` says if that ended the run.
    bool offer_interrupt(unsigned level, std::uint8_t vector, std::uint32_t pc,
                         ExceptionEvent& event);
    // A bus error on `fault`, taken where the instruction at stacked_pc is next to run:
    // the bus cycle fault frame with that PC, then the image's vector 2 handler (or the
    // monitor's, which ends the run). The caller takes it at an instruction boundary, with
    // the faulted cycle already finished (a read with the data the caller names); so RTE
    // through the frame continues at the stacked PC, with DF set or not, as the 68020
    // goes on when a handler has finished the cycle itself. A handler that returns without
    // changing the PC runs that instruction again, faulted one included.
    ExceptionEvent take_bus_error(const BusFault& fault, std::uint32_t stacked_pc);

    const ExceptionCounts& counts() const { return counts_; }

  private:
    static constexpr std::uint32_t kPageSize = 0x1000;

    bool take(std::uint32_t vector, std::uint32_t stacked_pc, unsigned level, ExceptionEvent& event,
              std::uint32_t entry);
    ExceptionEvent return_from_exception();
    bool emulate_fpu_state_frame(std::uint32_t pc);
    std::uint32_t reg(int id) { return read_register(uc_, id); }
    void set_reg(int id, std::uint32_t value) { write_register(uc_, id, value); }

    uc_struct* uc_;
    std::uint32_t monitor_rom_;
    std::uint32_t stub_code_;
    std::uint32_t stub_data_;
    std::uint32_t vbr_ = 0;
    bool fpu_null_ = true;
    ExceptionCounts counts_;
};

}  // namespace mitpar::toolchain
