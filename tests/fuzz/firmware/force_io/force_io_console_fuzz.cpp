// Any lines typed at force_io's terminal (`status`, `ack`, `exit`, `help`, anything else),
// the force_io image running in the simulation's cage on the plant's JR3 stream with the
// other boards' blocks formatted: every line is answered with the prompt last, and
// force_io keeps its time.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "firmware/force_io/force_io_image.hpp"
#include "tests/fuzz/firmware/image_console.hpp"

using mitpar::hal::BoardId;
namespace engine = mitpar::engine;
namespace protocol = mitpar::protocol;
namespace force_io = mitpar::firmware::force_io;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size > 2048)
        return 0;
    mitpar::fuzz::Cage cage;
    force_io::ForceIoImageConfig config;
    config.service.calibration = cage.model.plant().config().sensor.calibration();
    force_io::ForceIoImage image(cage.model.force_io(), config);
    auto runner = engine::make_runner("force_io", image, cage.model.force_io());
    cage.format_as(BoardId::kLearner, protocol::kLearnerDpram);
    cage.format_as(BoardId::kServo, protocol::kServoDpram);
    cage.scheduler.attach(BoardId::kForceIo, runner);
    cage.scheduler.run_until(engine::kMillisecond);
    mitpar::fuzz::type_lines(cage, BoardId::kForceIo,
                             std::string_view(reinterpret_cast<const char*>(data), size),
                             "force_io> ", 32);
    return 0;
}
