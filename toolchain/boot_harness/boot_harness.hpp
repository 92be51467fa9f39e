// A minimal 68020 + 68881 machine on Unicorn for boot smoke tests of the IV-3201A
// images: 1 MB of RAM, the console DUART and a stand-in ROM monitor, nothing else.
// It proves start-up code, linker script and newlib on a real 68020 instruction
// stream; the full cage emulator is a separate, later piece.
//
// Unicorn reports exceptions without taking them, so the harness does the 68020's
// exception processing itself (format-0 frame, vector fetch through VBR), tracking VBR
// from MOVEC instructions because Unicorn does not expose it.
#pragma once

#include <cstdint>
#include <deque>
#include <span>
#include <string>

struct uc_struct;

namespace mitpar::toolchain {

struct BootHarnessLayout {
    std::uint32_t ram_base = 0x00000000;
    std::uint32_t ram_size = 0x00100000;
    std::uint32_t duart_base = 0xFFFE0000;   // board_table.hpp: IV3201A_DUART_BASE
    std::uint32_t monitor_rom = 0xFFF00000;  // where the stand-in monitor's handlers live
    std::uint32_t monitor_stack = 0x00008000;
};

enum class BootStop {
    kReturnedToMonitor,    // TRAP #15 .RETURN reached the monitor
    kMonitorCaughtVector,  // some other vector the monitor owns was taken
    kInstructionLimit,
    kCpuStopped,  // STOP, or emulation ended without a monitor return
    kEmulationError,
};

struct BootResult {
    BootStop stop = BootStop::kEmulationError;
    unsigned vector = 0;  // for kMonitorCaughtVector
    std::uint32_t pc = 0;
    std::string console;            // everything the image wrote to the console
    std::string error;              // for kEmulationError
    unsigned exceptions_taken = 0;  // vectored into the image's own table
};

class BootHarness {
  public:
    explicit BootHarness(BootHarnessLayout layout = {});
    ~BootHarness();
    BootHarness(const BootHarness&) = delete;
    BootHarness& operator=(const BootHarness&) = delete;

    // Copies bytes into RAM; throws std::out_of_range naming the address outside RAM.
    void load(std::uint32_t address, std::span<const std::uint8_t> bytes);
    void queue_console_input(const std::string& text);
    // Starts at entry as the monitor's 'G' would: supervisor mode, interrupts masked,
    // VBR at the monitor's table, SP on the monitor's stack.
    BootResult run(std::uint32_t entry, std::uint64_t instruction_limit);

    // Called from the Unicorn hooks.
    void on_code(std::uint64_t address);
    void on_interrupt(std::uint32_t vector);
    std::uint64_t on_duart_read(std::uint64_t offset);
    void on_duart_write(std::uint64_t offset, std::uint64_t value);

  private:
    std::uint32_t read_u32(std::uint32_t address);
    std::uint16_t read_u16(std::uint32_t address);
    void write_u16(std::uint32_t address, std::uint16_t value);
    void write_u32(std::uint32_t address, std::uint32_t value);
    std::uint32_t reg(int id);
    void set_reg(int id, std::uint32_t value);
    void take_exception(std::uint32_t vector, std::uint32_t stacked_pc);
    void finish(BootStop stop, unsigned vector = 0);

    BootHarnessLayout layout_;
    uc_struct* uc_ = nullptr;
    std::uint32_t vbr_ = 0;
    std::deque<char> console_input_;
    BootResult result_;
    bool finished_ = false;
    std::uint64_t instruction_limit_ = 0;
    std::uint64_t instructions_ = 0;
};

}  // namespace mitpar::toolchain
