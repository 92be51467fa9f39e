// The learner board's platform (hal::board_learner_platform): no I/O board of its own
// beyond the memory board every platform has; its clock is a free-running MVME340
// timer (cage_table.hpp kLearnerClockPit), its only interrupt the mailbox.
#include <type_traits>

#include "board/cage/cage_table.hpp"
#include "board/cage/processor_board.hpp"
#include "board/ironics_iv3201a/runtime.hpp"
#include "board/mvme340/counter_clock.hpp"
#include "hal/board_platforms.hpp"

namespace mitpar::board::cage {
namespace {

namespace iv = iv3201a;

struct LearnerBoard {
    ProcessorBoard cpu;
    mvme340::Mc68230CounterClock<MmioBus> clock{cpu.bus, pit_base(kLearnerClockPit)};
    hal::LearnerPlatform platform{cpu.platform(clock)};
};
static_assert(std::is_trivially_destructible_v<LearnerBoard>);

LearnerBoard learner;

// The clock raises no interrupt and may run on.
void safe_state() {
    learner.cpu.mailbox.shutdown();
}

bool init_learner_board() {
    constexpr const char* kBoard = "learner";
    iv::set_safe_state_hook(&safe_state);
    return initialised(kBoard, "clock", learner.clock.start()) &&
           initialised(kBoard, "mailbox", learner.cpu.init());
}

}  // namespace
}  // namespace mitpar::board::cage

mitpar::hal::LearnerPlatform* mitpar::hal::board_learner_platform() {
    using namespace mitpar::board::cage;
    return platform_or_null(init_learner_board(), learner.platform);
}
