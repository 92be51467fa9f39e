#include "toolchain/boot_harness/boot_harness.hpp"

#include <unicorn/unicorn.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace mitpar::toolchain {
namespace {

constexpr std::uint32_t kDuartWindowSize = 0x1000;
constexpr std::uint16_t kOpcodeStop = 0x4E72;
constexpr std::uint32_t kPageSize = 0x1000;
constexpr const char* kWho = "boot harness";

// MC68681 channel A, registers on odd bytes (board_table.hpp).
constexpr std::uint64_t kDuartStatusA = 2 * 1 + 1;
constexpr std::uint64_t kDuartDataA = 2 * 3 + 1;
constexpr std::uint8_t kDuartTxReadyAndEmpty = 0x0C;
constexpr std::uint8_t kDuartRxReady = 0x01;

void check(uc_err err, const char* what) {
    check_unicorn(err, kWho, what);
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
    exceptions_ = std::make_unique<ExceptionUnit>(uc_, layout_.monitor_rom, kWho);
    check(
        uc_mmio_map(uc_, layout_.duart_base, kDuartWindowSize, duart_read, this, duart_write, this),
        "map DUART");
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
    exceptions_->reset(layout_.ram_base);  // the monitor's vector table: the bottom of RAM
    write_register(uc_, UC_M68K_REG_SR, 0x2700);
    write_register(uc_, UC_M68K_REG_A7, layout_.monitor_stack);
    const uc_err err = uc_emu_start(uc_, entry, 0xFFFFFFFFu, 0, 0);
    result_.instructions = instructions_;
    const ExceptionCounts& counts = exceptions_->counts();
    result_.exceptions_taken = counts.exceptions_taken;
    result_.interrupts_taken = counts.interrupts_taken;
    result_.fsaves = counts.fsaves;
    result_.frestores = counts.frestores;
    if (!finished_) {
        result_.pc = read_register(uc_, UC_M68K_REG_PC);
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
    if (exceptions_->in_monitor(pc)) {
        // Reached the monitor's handler by a jump (a chained vector), not an exception.
        finish(BootStop::kMonitorCaughtVector, exceptions_->monitor_vector(pc));
        return;
    }
    const std::uint16_t opcode = read_u16(uc_, pc);
    if (is_fpu_instruction(opcode)) {
        exceptions_->note_fpu_instruction();
    }
    if (opcode == kOpcodeStop) {
        finish(BootStop::kCpuStopped);
    } else if (opcode == kOpcodeMovecToControl) {
        exceptions_->on_movec_to_control(pc);
    }
}

// Interrupts are taken where a translation block starts: only there has QEMU stored
// what the condition codes are made from, so the entry stub's MOVE from SR reads them
// right. The latency is at most a block (up to the next branch), as a real interrupt
// waits for the end of an instruction.
void BootHarness::on_block(std::uint64_t address) {
    const auto pc = static_cast<std::uint32_t>(address);
    if (!finished_ && !exceptions_->in_stubs(pc)) {
        take_interrupt(pc);  // the block at pc runs after the handler's RTE
    }
}

void BootHarness::on_interrupt(std::uint32_t vector) {
    if (!finished_) {
        settle(exceptions_->on_interrupt_hook(vector));
    }
}

void BootHarness::take_interrupt(std::uint32_t pc) {
    if (devices_ == nullptr) {
        return;
    }
    const InterruptRequest request = devices_->poll(instructions_);
    ExceptionEvent event;
    if (exceptions_->offer_interrupt(request.level, request.vector, pc, event)) {
        settle(event);
    }
}

void BootHarness::settle(const ExceptionEvent& event) {
    switch (event.outcome) {
        case ExceptionOutcome::kContinue:
            return;
        case ExceptionOutcome::kReturnedToMonitor:
            finish(BootStop::kReturnedToMonitor);
            return;
        case ExceptionOutcome::kMonitorCaughtVector:
            finish(BootStop::kMonitorCaughtVector, event.vector);
            return;
        case ExceptionOutcome::kError:
            result_.error = event.error;
            finish(BootStop::kEmulationError, event.vector);
            return;
    }
}

void BootHarness::finish(BootStop stop, unsigned vector) {
    finished_ = true;
    result_.stop = stop;
    result_.vector = vector;
    result_.pc = read_register(uc_, UC_M68K_REG_PC);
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

}  // namespace mitpar::toolchain
