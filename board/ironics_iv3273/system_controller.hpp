// The IV-3273 as the servo image uses it: the VMEbus time-out (so a dead slave gives
// a bus error instead of a hung CPU) and the bus-error status that names the cycle,
// and so the board, that stalled.
#pragma once

#include <cstdint>

#include "board/common/bus.hpp"
#include "board/common/byte_registers.hpp"
#include "board/ironics_iv3273/board_table.hpp"

namespace mitpar::board::iv3273 {

struct BusErrorReport {
    bool timed_out = false;      // a cycle timed out since the last clear
    bool more_than_one = false;  // further ones came after the first
    std::uint32_t address = 0;   // of the first one
    bool write = false;
};

template <Bus B>
class SystemController {
  public:
    explicit SystemController(B& bus, const Config& config) : bus_(bus), regs_(bus, config.base) {}

    // Enables the time-out with the shortest tabled period of at least min_period_us.
    hal::Status enable_bus_timeout(std::uint32_t min_period_us, std::uint32_t& chosen_us) {
        for (unsigned code = 0; code < sizeof kTimeoutPeriodUs / sizeof kTimeoutPeriodUs[0];
             ++code) {
            if (kTimeoutPeriodUs[code] >= min_period_us) {
                regs_.set(reg::kTimerControl, static_cast<std::uint8_t>(kTimerEnable | code));
                chosen_us = kTimeoutPeriodUs[code];
                return bus_status(bus_);
            }
        }
        return hal::Status::kInvalidArgument;
    }

    hal::Status disable_bus_timeout() {
        regs_.set(reg::kTimerControl, 0);
        return bus_status(bus_);
    }

    hal::Status read_bus_error(BusErrorReport& report) {
        const std::uint8_t status = regs_.get(reg::kErrorStatus);
        report = {};
        report.timed_out = (status & kStatusTimedOut) != 0;
        report.more_than_one = (status & kStatusAnother) != 0;
        if (report.timed_out) {
            for (unsigned i = 0; i < kErrorAddressBytes; ++i) {
                report.address = report.address << 8 | regs_.get(reg::kErrorAddress + i);
            }
            report.write = (regs_.get(reg::kErrorCycle) & kCycleWrite) != 0;
        }
        return bus_status(bus_);
    }

    hal::Status clear_bus_error() {
        regs_.set(reg::kErrorStatus, kStatusTimedOut | kStatusAnother);
        return bus_status(bus_);
    }

  private:
    B& bus_;
    ByteRegisters<B, kLane> regs_;
};

}  // namespace mitpar::board::iv3273
