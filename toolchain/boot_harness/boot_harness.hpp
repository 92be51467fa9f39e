// A minimal 68020 + 68881 machine on Unicorn for boot smoke tests of the IV-3201A
// images: 1 MB of RAM, the console DUART and a stand-in ROM monitor, and whatever
// devices a test attaches (HarnessDevices: the host simulation's models, say). It
// proves start-up code, linker script, newlib, interrupt entries and the images' own
// loops on a real 68020 instruction stream.
//
// The 68020's exception processing, the 68881's FSAVE/FRESTORE and the monitor are the
// ExceptionUnit's (exception_unit.hpp). The harness looks at every instruction (its
// limit, MOVEC to VBR, the first 68881 instruction, STOP) and, where each translation
// block starts, asks the devices for their request and offers it to the unit.
#pragma once

#include <cstdint>
#include <deque>
#include <memory>
#include <span>
#include <string>

#include "toolchain/boot_harness/exception_unit.hpp"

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
    kMonitorCaughtVector,  // some other vector the monitor owns was taken, or its code reached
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
    unsigned interrupts_taken = 0;  // device interrupts, likewise
    unsigned fsaves = 0;            // FSAVE / FRESTORE the harness stood in for
    unsigned frestores = 0;
    std::uint64_t instructions = 0;
};

// What the interrupt acknowledge of the highest pending request returns.
struct InterruptRequest {
    unsigned level = 0;  // 1-7; 0: nothing pending
    std::uint8_t vector = 0;
};

// Devices beyond RAM, the console and the monitor, in the windows they are attached at.
class HarnessDevices {
  public:
    virtual ~HarnessDevices() = default;
    // size: 1, 2 or 4 bytes; the address is the CPU's.
    virtual std::uint32_t read(std::uint32_t address, unsigned size) = 0;
    virtual void write(std::uint32_t address, unsigned size, std::uint32_t value) = 0;
    // Between instructions (where a translation block starts), with the count of
    // instructions so far (the devices' time base: the test says what one is worth):
    // the highest request pending.
    virtual InterruptRequest poll(std::uint64_t instructions) = 0;
};

struct DeviceWindow {
    std::uint32_t base;  // 4 KB aligned, as Unicorn maps
    std::uint32_t size;
};

class BootHarness {
  public:
    explicit BootHarness(BootHarnessLayout layout = {});
    ~BootHarness();
    BootHarness(const BootHarness&) = delete;
    BootHarness& operator=(const BootHarness&) = delete;

    // Copies bytes into RAM; throws std::out_of_range naming the address outside RAM.
    void load(std::uint32_t address, std::span<const std::uint8_t> bytes);
    // What the program has written to the console so far (during a run, for devices).
    const std::string& console() const { return result_.console; }
    // A big-endian long word of memory, after a run (what a program left there).
    std::uint32_t peek32(std::uint32_t address) { return read_u32(uc_, address); }
    // The text becomes readable once `not_before` instructions have run.
    void queue_console_input(const std::string& text, std::uint64_t not_before = 0);
    // Answers every access in the windows (which must miss RAM, the console and the
    // monitor) and asks it for interrupts; it must outlive the harness's runs.
    void attach_devices(HarnessDevices& devices, std::span<const DeviceWindow> windows);
    // Starts at entry as the monitor's 'G' would: supervisor mode, interrupts masked,
    // VBR at the monitor's table, SP on the monitor's stack.
    BootResult run(std::uint32_t entry, std::uint64_t instruction_limit);

    // Called from the Unicorn hooks.
    void on_code(std::uint64_t address);
    void on_block(std::uint64_t address);
    void on_interrupt(std::uint32_t vector);
    std::uint64_t on_duart_read(std::uint64_t offset);
    void on_duart_write(std::uint64_t offset, std::uint64_t value);
    std::uint64_t on_device_read(std::uint64_t address, unsigned size);
    void on_device_write(std::uint64_t address, unsigned size, std::uint64_t value);
    // What a device window's callbacks are given.
    struct DeviceMapping {
        BootHarness* harness;
        std::uint32_t base;
    };

  private:
    struct InputChar {
        char c;
        std::uint64_t not_before;
    };

    bool console_input_ready() const;
    void take_interrupt(std::uint32_t pc);
    // Ends the run if the unit's event says so.
    void settle(const ExceptionEvent& event);
    void finish(BootStop stop, unsigned vector = 0);

    BootHarnessLayout layout_;
    uc_struct* uc_ = nullptr;
    std::unique_ptr<ExceptionUnit> exceptions_;
    std::deque<InputChar> console_input_;
    HarnessDevices* devices_ = nullptr;
    std::deque<DeviceMapping> mappings_;  // stable addresses for Unicorn's callbacks
    BootResult result_;
    bool finished_ = false;
    std::uint64_t instruction_limit_ = 0;
    std::uint64_t instructions_ = 0;
};

}  // namespace mitpar::toolchain
