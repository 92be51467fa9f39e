// Any lines typed at the servo's terminal (`status`, `reset`, `exit`, `help`, anything
// else), the servo image running in the simulation's cage with the other boards' blocks
// formatted: every line is answered with the prompt last, and the servo keeps its time.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "firmware/servo/servo_image.hpp"
#include "tests/fuzz/firmware/image_console.hpp"

using mitpar::hal::BoardId;
namespace engine = mitpar::engine;
namespace protocol = mitpar::protocol;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > 2048)
        return 0;
    mitpar::fuzz::Cage cage;
    mitpar::firmware::servo::ServoImage image(cage.model.servo());
    auto runner = engine::make_runner("servo", image, cage.model.servo());
    cage.format_as(BoardId::kLearner, protocol::kLearnerDpram);
    cage.format_as(BoardId::kForceIo, protocol::kForceIoDpram);
    cage.scheduler.attach(BoardId::kServo, runner);
    cage.scheduler.run_until(engine::kMillisecond);
    mitpar::fuzz::type_lines(cage, BoardId::kServo,
                             std::string_view(reinterpret_cast<const char*>(data), size), "servo> ",
                             32);
    return 0;
}
