// The learner image on its board: the series service on the platform the board
// start-up builds (hal/board_platforms.hpp), until the console's `exit` returns to the
// monitor.
#include "firmware/common/board_image.hpp"
#include "firmware/learner/learner_image.hpp"
#include "hal/board_platforms.hpp"
#include "hal/boot_info.hpp"

int firmware_main(const mitpar::hal::BootInfo& boot) {
    using namespace mitpar;
    return firmware::run_board_image<firmware::learner::LearnerImage>("learner", boot,
                                                                      &hal::board_learner_platform);
}
