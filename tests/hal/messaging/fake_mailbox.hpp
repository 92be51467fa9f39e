// Test double for hal::Mailbox: one port per board on a shared "backplane". A ring is
// delivered at once (as an interrupt would be), unless the test asked to drop it (lost
// doorbell, silently) or fail it (the VME write itself failed).
#pragma once

#include <array>
#include <random>

#include "hal/board_id.hpp"
#include "hal/mailbox.hpp"

namespace mitpar::hal::messaging::test {

class FakeMailboxBus {
  public:
    class Port final : public hal::Mailbox {
      public:
        Port() = default;
        Status ring(BoardId board) override { return bus_->ring(board); }
        void on_doorbell(DoorbellHandler handler, void* context) override {
            bus_->handlers_[index_of(self_)] = {handler, context};
        }

      private:
        friend class FakeMailboxBus;
        FakeMailboxBus* bus_ = nullptr;
        BoardId self_ = BoardId::kServo;
    };

    FakeMailboxBus() {
        for (unsigned i = 0; i < kBoardCount; ++i) {
            ports_[i].bus_ = this;
            ports_[i].self_ = static_cast<BoardId>(i);
        }
    }
    FakeMailboxBus(const FakeMailboxBus&) = delete;
    FakeMailboxBus& operator=(const FakeMailboxBus&) = delete;

    Port& port(BoardId board) { return ports_[index_of(board)]; }
    // Each ring is lost with probability `p`, drawn from a generator seeded by `seed`.
    void drop_randomly(double p, std::uint32_t seed) {
        drop_probability_ = p;
        rng_.seed(seed);
    }
    void fail_next(unsigned count) { fail_next_ = count; }

    unsigned rung() const { return rung_; }
    unsigned dropped() const { return dropped_; }
    bool last_dropped() const { return last_dropped_; }

  private:
    struct Registration {
        DoorbellHandler handler = nullptr;
        void* context = nullptr;
    };

    Status ring(BoardId board) {
        ++rung_;
        last_dropped_ = false;
        if (fail_next_ > 0) {
            --fail_next_;
            return Status::kBusError;
        }
        if (drop_probability_ > 0 && std::bernoulli_distribution(drop_probability_)(rng_)) {
            ++dropped_;
            last_dropped_ = true;
            return Status::kOk;  // the sender cannot tell
        }
        const Registration& r = handlers_[index_of(board)];
        if (r.handler != nullptr) {
            r.handler(r.context);
        }
        return Status::kOk;
    }

    std::array<Port, kBoardCount> ports_{};
    std::array<Registration, kBoardCount> handlers_{};
    std::mt19937 rng_{0};
    double drop_probability_ = 0;
    unsigned fail_next_ = 0;
    unsigned rung_ = 0;
    unsigned dropped_ = 0;
    bool last_dropped_ = false;
};

}  // namespace mitpar::hal::messaging::test
