// The servo image on its board: the six-axis controller on the platform the board
// start-up builds (hal/board_platforms.hpp), its 1 kHz tick the timer interrupt, until
// the console's `exit` turns the amplifiers off and returns to the monitor.
#include "firmware/common/board_image.hpp"
#include "firmware/servo/servo_image.hpp"
#include "hal/board_platforms.hpp"
#include "hal/boot_info.hpp"

int firmware_main(const mitpar::hal::BootInfo& boot) {
    using namespace mitpar;
    return firmware::run_board_image<firmware::servo::ServoImage>("servo", boot,
                                                                  &hal::board_servo_platform);
}
