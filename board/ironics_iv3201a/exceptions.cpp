// The default exception handler and the fatal stop: print what happened on the
// console with nothing but polled register writes (stdio may be what failed), reach
// the image's safe state, return to the monitor.
#include <cstdint>

#include "board/ironics_iv3201a/board_table.hpp"
#include "board/ironics_iv3201a/runtime.hpp"

namespace mitpar::board::iv3201a {
namespace {

// The 68020's stacked exception frame, common to every format (big-endian, packed).
struct [[gnu::packed]] ExceptionFrame {
    std::uint16_t status_register;
    std::uint32_t program_counter;
    std::uint16_t format_vector;
};

constinit MmioBus board_bus;
constinit BoardConsole board_console{board_bus, kDuartBase};
constinit SafeStateHook safe_state_hook = nullptr;
// Once: the hook may itself fault (a dead board's bus error), and the fault's handler
// comes back here; the second time it goes straight on to the report.
constinit volatile bool safe_state_entered = false;

void write_hex(std::uint32_t value, unsigned digits) {
    char text[9] = {};
    for (unsigned i = 0; i < digits; ++i) {
        const unsigned nibble = (value >> (4 * (digits - 1 - i))) & 0xF;
        text[i] = static_cast<char>(nibble < 10 ? '0' + nibble : 'A' + nibble - 10);
    }
    board_console.write_now("0x");
    board_console.write_now(text);
}

void write_decimal(unsigned value) {
    char text[12] = {};
    int i = 10;
    do {
        text[i--] = static_cast<char>('0' + value % 10);
        value /= 10;
    } while (value != 0 && i >= 0);
    board_console.write_now(&text[i + 1]);
}

const char* vector_name(unsigned number) {
    switch (number) {
        case vector::kBusError:
            return "bus error";
        case vector::kAddressError:
            return "address error";
        case vector::kIllegalInstruction:
            return "illegal instruction";
        case 5:
            return "zero divide";
        case 8:
            return "privilege violation";
        case 10:
            return "line-A";
        case vector::kLineF:
            return "line-F";
        case 14:
            return "format error";
        case 15:
            return "uninitialised interrupt";
        case vector::kSpurious:
            return "spurious interrupt";
        default:
            break;
    }
    if (number > vector::kAutovectorBase && number < vector::kTrapBase) {
        return "autovector interrupt";
    }
    if (number >= vector::kTrapBase && number <= vector::kTrap15) {
        return "TRAP";
    }
    if (number >= 48 && number <= 54) {
        return "floating-point exception";
    }
    return "user vector";
}

}  // namespace

BoardConsole& console() {
    return board_console;
}

void set_safe_state_hook(SafeStateHook hook) {
    safe_state_hook = hook;
}

void enter_safe_state() {
    if (safe_state_entered) {
        return;
    }
    safe_state_entered = true;
    if (safe_state_hook != nullptr) {
        safe_state_hook();
    }
}

void fatal_stop(const char* what) {
    enter_safe_state();
    board_console.write_now("\n*** ");
    board_console.write_now(what);
    board_console.write_now("\n*** stopped: returning to the monitor\n");
    board_return_to_monitor();
}

}  // namespace mitpar::board::iv3201a

extern "C" [[noreturn]] void board_unhandled_exception(const void* frame_address) {
    using namespace mitpar::board::iv3201a;
    const auto& frame = *static_cast<const ExceptionFrame*>(frame_address);
    const unsigned number = (frame.format_vector & 0x0FFF) / 4;
    enter_safe_state();
    board_console.write_now("\n*** unhandled exception: vector ");
    write_decimal(number);
    board_console.write_now(" (");
    board_console.write_now(vector_name(number));
    board_console.write_now(") PC ");
    write_hex(frame.program_counter, 8);
    board_console.write_now(" SR ");
    write_hex(frame.status_register, 4);
    board_console.write_now(" format ");
    write_hex(frame.format_vector >> 12, 1);
    board_console.write_now("\n*** stopped: returning to the monitor\n");
    board_return_to_monitor();
}
