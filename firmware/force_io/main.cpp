// The force_io image on its board: the JR3 service on the platform the board start-up
// builds (hal/board_platforms.hpp), until the console's `exit` returns to the monitor.
#include "firmware/common/board_image.hpp"
#include "firmware/force_io/force_io_image.hpp"
#include "hal/board_platforms.hpp"
#include "hal/boot_info.hpp"

int firmware_main(const mitpar::hal::BootInfo& boot) {
    using namespace mitpar;
    return firmware::run_board_image<firmware::force_io::ForceIoImage>(
        "force_io", boot, &hal::board_force_io_platform);
}
