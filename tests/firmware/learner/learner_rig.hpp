// A learner service wired to a scripted force_io and servo: a toy peg and hole (the one
// tests/learner/learning_series_test.cpp uses) answers every set point with the Settled
// message force_io would send, every offset request with success. The host simulation's
// part is played too: each kStarted record presents a new hole with a new X error (a
// probe's kStarted changes nothing unless a test says so: on_probe_started).
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "firmware/learner/learner_service.hpp"
#include "firmware/learner/table_store.hpp"
#include "firmware/learner/word_store.hpp"
#include "learner/random.hpp"
#include "learner/table_text_format.hpp"

namespace mitpar::firmware::learner::fixture {

namespace lrn = mitpar::learner;

using TestTable = lrn::FixedStateTable<256>;

// The hole is centred at X = goal, its mouth at Z = 0.5, its bottom at Z = 0.
inline protocol::Settled toy_settled(const protocol::SetPoint& sp, double goal) {
    const double x = sp.grip_x_in;
    const double z = sp.grip_z_in;
    const double depth = z < 0.5 ? 0.5 - z : 0.0;
    const double fx = 200.0 * (x - goal) * depth;
    protocol::Settled s;
    s.move_id = sp.move_id;
    s.mean.fx = static_cast<float>(fx);
    s.mean.fz = z < 0.001 ? 20.0F : 0.0F;
    s.mean.my = static_cast<float>(-0.5 * fx);
    s.z_in = sp.grip_z_in;
    s.samples = 24;
    return s;
}

inline lrn::LearnerConfig toy_config() {
    lrn::LearnerConfig c;
    c.increment_z = 0.1;
    c.force_limit = 2.0;
    c.ranges[static_cast<std::size_t>(lrn::StateQuantity::kFx)] = {-4.0, 4.0, 6};
    c.ranges[static_cast<std::size_t>(lrn::StateQuantity::kFtheta)] = {-2.0, 2.0, 6};
    c.ranges[static_cast<std::size_t>(lrn::StateQuantity::kDFxDz)] = {-60.0, 60.0, 6};
    c.ranges[static_cast<std::size_t>(lrn::StateQuantity::kDFthetaDz)] = {-30.0, 30.0, 6};
    c.ranges[static_cast<std::size_t>(lrn::StateQuantity::kZ)] = {0.0, 1.0, 6};
    return c;
}

inline double draw_goal(lrn::Random& errors) {
    return errors.clipped_gaussian(0.08);
}

// The servo's report that move `move_id` put the grip at (x, z, theta).
inline protocol::ServoStatus servo_report(std::uint32_t move_id, float x, float z, float theta) {
    protocol::ServoStatus report;
    report.move_id = move_id;
    report.position[hal::index_of(hal::Axis::kX)] = x;
    report.position[hal::index_of(hal::Axis::kZ)] = z;
    report.position[hal::index_of(hal::Axis::kTilt)] = theta;
    return report;
}

// Records (assembly or probe) with this outcome.
template <typename Record, typename Outcome>
std::size_t count_outcome(const std::vector<Record>& records, Outcome outcome) {
    std::size_t n = 0;
    for (const Record& r : records) {
        n += r.outcome == outcome ? 1 : 0;
    }
    return n;
}

struct Pending {
    enum Kind { kOffsetReset, kSetPoint } kind;
    protocol::SetPoint set_point;
};

class CaptureOutputs final : public LearnerOutputs {
  public:
    hal::Status send_set_point(const protocol::SetPoint& sp) override {
        set_points.push_back(sp);
        pending.push_back({Pending::kSetPoint, sp});
        return set_point_status;
    }
    hal::Status request_offset_reset(std::uint32_t assembly) override {
        offset_requests.push_back(assembly);
        pending.push_back({Pending::kOffsetReset, {}});
        return hal::Status::kOk;
    }
    hal::Status send_assembly_record(const protocol::AssemblyRecord& r) override {
        records.push_back(r);
        if (r.outcome == protocol::AssemblyOutcome::kStarted && on_started) {
            on_started(r.number);
        }
        return hal::Status::kOk;
    }
    hal::Status send_branch_point(const protocol::BranchPointRecord& p) override {
        branch_points.push_back(p);
        return hal::Status::kOk;
    }
    hal::Status send_probe_record(const protocol::ProbeRecord& r) override {
        probes.push_back(r);
        if (r.outcome == protocol::ProbeOutcome::kStarted && on_probe_started) {
            on_probe_started(r.number);
        }
        return hal::Status::kOk;
    }
    hal::Status send_heartbeat(const protocol::Heartbeat& h) override {
        heartbeats.push_back(h);
        return hal::Status::kOk;
    }

    std::vector<protocol::AssemblyRecord> results() const {
        std::vector<protocol::AssemblyRecord> out;
        for (const auto& r : records) {
            if (r.outcome != protocol::AssemblyOutcome::kStarted) {
                out.push_back(r);
            }
        }
        return out;
    }

    // The probe's result records (neither kStarted nor kStep).
    std::vector<protocol::ProbeRecord> probe_results() const {
        std::vector<protocol::ProbeRecord> out;
        for (const auto& r : probes) {
            if (r.outcome != protocol::ProbeOutcome::kStarted &&
                r.outcome != protocol::ProbeOutcome::kStep) {
                out.push_back(r);
            }
        }
        return out;
    }

    std::vector<protocol::SetPoint> set_points;
    std::vector<std::uint32_t> offset_requests;
    std::vector<protocol::AssemblyRecord> records;
    std::vector<protocol::BranchPointRecord> branch_points;
    std::vector<protocol::ProbeRecord> probes;
    std::vector<protocol::Heartbeat> heartbeats;
    std::deque<Pending> pending;
    std::function<void(std::uint32_t)> on_started;
    std::function<void(std::uint32_t)> on_probe_started;
    hal::Status set_point_status = hal::Status::kOk;
};

// Service, table, memory board and the scripted cell around it.
struct Rig {
    explicit Rig(std::uint64_t cell_seed = 7, std::size_t store_words = table_store_words(256))
        : memory(store_words, 0),
          window{memory.data(), memory.size()},
          words(window),
          scratch(table_binary_capacity(256)),
          store(words, scratch),
          service(*table, &store, out),
          errors(cell_seed) {
        EXPECT_EQ(service.configure(toy_config()), hal::Status::kOk);
        out.on_started = [this](std::uint32_t) { goal = draw_goal(errors); };
    }

    // Answers what the service asked for, oldest first; `limit` answers at most. With
    // nothing to answer, gives the service background passes (work()) while it has work.
    std::size_t pump(std::size_t limit = 1000000) {
        std::size_t n = 0;
        while (n < limit) {
            if (out.pending.empty()) {
                if (!service.work()) {
                    break;
                }
                ++passes;
                continue;
            }
            const Pending p = out.pending.front();
            out.pending.pop_front();
            ++n;
            if (p.kind == Pending::kOffsetReset) {
                service.on_offsets_reset(protocol::OffsetResult::kOk);
            } else {
                service.on_settled(toy_settled(p.set_point, goal));
            }
        }
        return n;
    }

    // What force_io or the servo sends instead of the last move's Settled (the caller sets
    // the source or component when they matter).
    protocol::Abort abort_instead_of_settling(protocol::AbortReason reason) {
        out.pending.clear();
        protocol::Abort abort;
        abort.reason = reason;
        abort.move_id = out.set_points.back().move_id;
        return abort;
    }

    // The operator's `reset` as the learner sees it: the servo running again, its trip
    // resets one more.
    // Finishes the ended assembly's work as the background passes would; their number.
    std::size_t finish_work() {
        std::size_t n = 0;
        while (service.work()) {
            ++n;
        }
        passes += n;
        return n;
    }

    void reset_servo() {
        protocol::ServoStatus reset;
        reset.amplifiers_enabled = 0x3F;
        reset.trip_resets = ++servo_resets;
        service.on_servo_status(reset);
    }

    std::string table_text() const {
        std::string text(64 * 1024, '\0');
        text.resize(lrn::dump_table_text(*table, text.data(), text.size()).bytes);
        return text;
    }

    std::unique_ptr<TestTable> table = std::make_unique<TestTable>();
    std::vector<std::uint32_t> memory;
    hal::SharedWindow window;
    SharedWindowStore words;
    std::vector<std::uint8_t> scratch;
    TableStore store;
    CaptureOutputs out;
    LearnerService service;
    lrn::Random errors;
    double goal = 0.0;
    std::uint32_t servo_resets = 0;
    std::size_t passes = 0;  // work() calls that had work
};

}  // namespace mitpar::firmware::learner::fixture
