// Any characters typed at the learner's terminal, read a budget at a time (the first
// byte picks it), with a scripted cell that answers what the learner asks for between
// polls (offsets zeroed; every move settles on a toy hole), so `start`, `probe`, `stop`
// and `status` meet a learner that is running as well as an idle one. Whatever is typed,
// the last reply ends with a prompt, the configuration stays one that validates and the
// table within its capacity.
#include <cstddef>
#include <cstdint>
#include <deque>
#include <string>
#include <string_view>
#include <vector>

#include "firmware/learner/learner_console.hpp"
#include "firmware/learner/learner_outputs.hpp"
#include "firmware/learner/learner_service.hpp"
#include "firmware/learner/table_store.hpp"
#include "firmware/learner/word_store.hpp"
#include "learner/config.hpp"
#include "learner/state_table.hpp"
#include "tests/fuzz/firmware/scripted_console.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace fl = mitpar::firmware::learner;
namespace lrn = mitpar::learner;
namespace protocol = mitpar::protocol;
namespace hal = mitpar::hal;

namespace {

using Table = lrn::FixedStateTable<256>;

// force_io and the servo, scripted: each request is answered on the next pump.
class ScriptedCell final : public fl::LearnerOutputs {
  public:
    hal::Status send_set_point(const protocol::SetPoint& set_point) override {
        set_points.push_back(set_point);
        return hal::Status::kOk;
    }
    hal::Status request_offset_reset(std::uint32_t) override {
        ++offset_requests;
        return hal::Status::kOk;
    }
    hal::Status send_assembly_record(const protocol::AssemblyRecord&) override {
        return hal::Status::kOk;
    }
    hal::Status send_branch_point(const protocol::BranchPointRecord&) override {
        return hal::Status::kOk;
    }
    hal::Status send_probe_record(const protocol::ProbeRecord&) override {
        return hal::Status::kOk;
    }
    hal::Status send_heartbeat(const protocol::Heartbeat&) override { return hal::Status::kOk; }

    // Answers up to `most` requests, oldest first.
    void pump(fl::LearnerService& service, std::size_t most) {
        for (std::size_t n = 0; n < most; ++n) {
            if (offset_requests > 0) {
                --offset_requests;
                service.on_offsets_reset(protocol::OffsetResult::kOk);
            } else if (!set_points.empty()) {
                const protocol::SetPoint sp = set_points.front();
                set_points.pop_front();
                service.on_settled(settled_on_toy_hole(sp));
            } else {
                return;
            }
        }
    }

  private:
    // The hole 0.05 in to the right of the start, its mouth at Z = 0.5 in.
    static protocol::Settled settled_on_toy_hole(const protocol::SetPoint& sp) {
        const double depth = sp.grip_z_in < 0.5 ? 0.5 - sp.grip_z_in : 0.0;
        const double fx = 200.0 * (sp.grip_x_in - 0.05) * depth;
        protocol::Settled s;
        s.move_id = sp.move_id;
        s.mean.fx = static_cast<float>(fx);
        s.mean.fz = sp.grip_z_in < 0.001 ? 20.0F : 0.0F;
        s.mean.my = static_cast<float>(-0.5 * fx);
        s.z_in = sp.grip_z_in;
        s.samples = 24;
        return s;
    }

    std::deque<protocol::SetPoint> set_points;
    std::size_t offset_requests = 0;
};

struct Learner {
    Learner()
        : memory(fl::table_store_words(256), 0),
          words(hal::SharedWindow{memory.data(), memory.size()}),
          scratch(fl::table_binary_capacity(256)),
          store(words, scratch),
          service(table, &store, cell) {}

    std::vector<std::uint32_t> memory;
    fl::SharedWindowStore words;
    std::vector<std::uint8_t> scratch;
    fl::TableStore store;
    ScriptedCell cell;
    Table table;
    fl::LearnerService service;
};

// More than the longest reply's lines (a table dump of the fuzz table's 256 states).
constexpr int kPassesToFinishAReply = 4096;

bool ends_with(const std::string& text, std::string_view tail) {
    return text.size() >= tail.size() &&
           text.compare(text.size() - tail.size(), tail.size(), tail.data(), tail.size()) == 0;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0 || size > 4096)
        return 0;
    const std::size_t budget = 1 + data[0] % 128;
    const std::string_view typed = mitpar::fuzz::as_text(data + 1, size - 1);

    Learner learner;
    Table staging;
    mitpar::fuzz::ScriptedConsole terminal(typed);
    fl::LearnerConsole console(terminal, learner.service, staging);
    console.begin();
    hal::Microseconds now = 0;
    // Background passes as the image runs them, until every line is read and the last
    // reply is out (a long one goes out a line a pass): bounded, so a reply that never
    // ends fails the prompt check below.
    auto pass = [&] {
        console.poll(budget);
        now += 1000;
        learner.service.tick(now);
        learner.service.work();
        learner.cell.pump(learner.service, 4);
    };
    while (!terminal.typed_all()) {
        pass();
    }
    for (int extra = 0;
         extra < kPassesToFinishAReply && !ends_with(terminal.output(), fl::kPrompt) &&
         !ends_with(terminal.output(), fl::kTablePrompt);
         ++extra) {
        pass();
    }
    MITPAR_FUZZ_CHECK(lrn::validate(learner.service.config()) == lrn::ConfigField::kNone);
    MITPAR_FUZZ_CHECK(learner.table.size() <= learner.table.capacity());

    const char last = typed.empty() ? '\n' : typed.back();
    if (last == '\n' || last == '\r') {
        const std::string& out = terminal.output();
        MITPAR_FUZZ_CHECK(ends_with(out, fl::kPrompt) || ends_with(out, fl::kTablePrompt));
    }
    return 0;
}
