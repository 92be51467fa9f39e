// The platform bundles (platform.hpp) a board build supplies to its images'
// firmware_main (boot_info.hpp): each builds its board's drivers on the real bus at the
// board tables' addresses, initialises them, installs their interrupt entries and lets
// the interrupts in (a driver's interrupt only reaches the image once the image
// registers its handler). Null if a driver failed; the board has said which on its
// console. Call once; the bundle lives until the image returns to the monitor.
#pragma once

#include "hal/platform.hpp"

namespace mitpar::hal {

ServoPlatform* board_servo_platform();
ForceIoPlatform* board_force_io_platform();
LearnerPlatform* board_learner_platform();

}  // namespace mitpar::hal
