#include "board/ironics_iv3201a/duart_console.hpp"

#include "board/ironics_iv3201a/board_table.hpp"

namespace mitpar::board::iv3201a {
namespace {

// MC68681 register indices (channel A) and the bits used here.
constexpr unsigned kModeA = 0;          // MR1A, then MR2A after a pointer access
constexpr unsigned kStatusA = 1;        // read: SRA; write: CSRA (clock select)
constexpr unsigned kCommandA = 2;       // write: CRA
constexpr unsigned kDataA = 3;          // read: RBA; write: TBA
constexpr unsigned kAuxControl = 4;     // write: ACR
constexpr unsigned kInterruptMask = 5;  // write: IMR

constexpr std::uint8_t kStatusRxReady = 0x01;
constexpr std::uint8_t kStatusTxReady = 0x04;

constexpr std::uint8_t kCommandResetModePointer = 0x10;
constexpr std::uint8_t kCommandResetReceiver = 0x20;
constexpr std::uint8_t kCommandResetTransmitter = 0x30;
constexpr std::uint8_t kCommandResetErrors = 0x40;
constexpr std::uint8_t kCommandEnableRxTx = 0x05;

constexpr std::uint8_t kMode1EightBitsNoParity = 0x13;
constexpr std::uint8_t kMode2OneStopBit = 0x07;
constexpr std::uint8_t kAuxBaudSet2 = 0x80;
constexpr std::uint8_t kClock9600Set2 = 0xBB;

}  // namespace

volatile std::uint8_t& DuartConsole::reg(unsigned index) const {
    return *reinterpret_cast<volatile std::uint8_t*>(base_ + index * kDuartRegisterStride +
                                                     kDuartRegisterOffset);
}

void DuartConsole::init() {
    static_assert(kConsoleBaud == 9600, "only the 9600 baud clock select is tabled");
    reg(kInterruptMask) = 0;  // polled: the console raises no interrupts
    reg(kCommandA) = kCommandResetReceiver;
    reg(kCommandA) = kCommandResetTransmitter;
    reg(kCommandA) = kCommandResetErrors;
    reg(kCommandA) = kCommandResetModePointer;
    reg(kModeA) = kMode1EightBitsNoParity;
    reg(kModeA) = kMode2OneStopBit;
    reg(kAuxControl) = kAuxBaudSet2;
    reg(kStatusA) = kClock9600Set2;
    reg(kCommandA) = kCommandEnableRxTx;
}

void DuartConsole::put(char c) {
    while ((reg(kStatusA) & kStatusTxReady) == 0) {
    }
    reg(kDataA) = static_cast<std::uint8_t>(c);
}

void DuartConsole::write(const char* text) {
    for (; *text != '\0'; ++text) {
        if (*text == '\n') {
            put('\r');
        }
        put(*text);
    }
}

bool DuartConsole::try_get(char& c) {
    if ((reg(kStatusA) & kStatusRxReady) == 0) {
        return false;
    }
    c = static_cast<char>(reg(kDataA));
    return true;
}

}  // namespace mitpar::board::iv3201a
