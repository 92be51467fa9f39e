// A stand-in learner for the cell's own tests (the firmware images have their own): it
// formats the memory board as the learner does, answers `status` and `start N` at its
// console with the learner's prompt, and logs each assembly as kStarted and, 50 ms later,
// kInserted (`probe N`: each approach as a ProbeRecord kStarted and, 50 ms later,
// kReachedLimit).
#pragma once

#include <cstdio>
#include <cstring>
#include <memory>

#include "firmware/protocol/cell_channels.hpp"
#include "firmware/protocol/messages.hpp"
#include "hal/messaging/channel.hpp"
#include "hal/messaging/shared_block.hpp"
#include "hal/platform.hpp"
#include "host_sim/cell/cell_images.hpp"

namespace mitpar::cell::test {

class ScriptLearner {
  public:
    explicit ScriptLearner(hal::LearnerPlatform& p) : p_(p) {}

    hal::Status start() {
        if (!hal::messaging::format_block(p_.memory_board, hal::BoardId::kLearner,
                                          protocol::kMemoryBoard,
                                          protocol::count_of(protocol::kMemoryBoard))
                 .ok()) {
            return hal::Status::kCorrupt;
        }
        hal::messaging::SharedBlock block;
        hal::SharedWindow ring;
        if (!block.attach(p_.memory_board).ok() ||
            !block.channel(protocol::kAssemblyLog, hal::messaging::ChannelKind::kRing, ring).ok()) {
            return hal::Status::kCorrupt;
        }
        p_.console.write("learner> ", 9);
        return log_.attach(ring, nullptr, hal::BoardId::kLearner);
    }
    hal::Microseconds tick_period() const { return 0; }
    void on_tick() {}
    void on_doorbell() {}
    void run_background_once() {
        ++passes_;
        char c = 0;
        while (p_.console.read_char(c)) {
            if (c == '\r' || c == '\n') {
                line_[length_] = '\0';
                execute();
                length_ = 0;
            } else if (length_ + 1 < sizeof line_) {
                line_[length_++] = c;
            }
        }
        const hal::Microseconds now = p_.clock.now();
        if (in_assembly_ && now >= ends_at_) {
            send(protocol::AssemblyOutcome::kInserted, protocol::ProbeOutcome::kReachedLimit);
            in_assembly_ = false;
        }
        if (!in_assembly_ && remaining_ > 0) {
            --remaining_;
            ++number_;
            send(protocol::AssemblyOutcome::kStarted, protocol::ProbeOutcome::kStarted);
            in_assembly_ = true;
            ends_at_ = now + 50000;
        }
    }

  private:
    void execute() {
        unsigned n = 0;
        if (std::strcmp(line_, "status") == 0) {
            print("idle, ", number_, " assemblies\n");
        } else if (std::sscanf(line_, "start %u", &n) == 1) {
            remaining_ = n;
            probing_ = false;
            print("started ", n, "\n");
        } else if (std::sscanf(line_, "probe %u", &n) == 1) {
            remaining_ = n;
            probing_ = true;
            print("probing ", n, "\n");
        } else if (std::strcmp(line_, "mute") == 0) {
            return;  // never answers: the host must give up
        } else {
            p_.console.write("error: unknown command\n", 23);
        }
        p_.console.write("learner> ", 9);
    }
    void print(const char* before, unsigned value, const char* after) {
        char text[64];
        const int n = std::snprintf(text, sizeof text, "%s%u%s", before, value, after);
        p_.console.write(text, static_cast<std::size_t>(n));
    }
    void send(protocol::AssemblyOutcome outcome, protocol::ProbeOutcome probe) {
        hal::messaging::Message m;
        if (probing_) {
            protocol::ProbeRecord record;
            record.number = number_;
            record.outcome = probe;
            protocol::encode(record, m);
        } else {
            protocol::AssemblyRecord record;
            record.number = number_;
            record.outcome = outcome;
            protocol::encode(record, m);
        }
        log_.send(m);
    }

    hal::LearnerPlatform& p_;
    hal::messaging::Sender log_{};
    char line_[64] = {};
    std::size_t length_ = 0;
    unsigned remaining_ = 0;
    unsigned number_ = 0;
    bool in_assembly_ = false;
    bool probing_ = false;
    hal::Microseconds ends_at_ = 0;
    unsigned passes_ = 0;
};

struct ScriptImages final : CellImages {
    explicit ScriptImages(engine::CageModel& cage)
        : learner(cage.learner()),
          adapter(engine::make_runner("script", learner, cage.learner())) {}
    engine::ImageRunner* runner(hal::BoardId board) override {
        return board == hal::BoardId::kLearner ? &adapter : nullptr;
    }
    ScriptLearner learner;
    engine::ImageAdapter<ScriptLearner> adapter;
};

inline std::unique_ptr<CellImages> script_images(engine::CageModel& cage) {
    return std::make_unique<ScriptImages>(cage);
}

}  // namespace mitpar::cell::test
