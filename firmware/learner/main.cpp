// The learner image. Until its services land it only proves the board start-up:
// it prints its banner and returns to the monitor.
#include <cstdio>

#include "firmware/common/banner.hpp"
#include "hal/boot_info.hpp"

int firmware_main(const mitpar::hal::BootInfo& boot) {
    mitpar::firmware::print_banner("learner", boot);
    std::printf("logic-branching learner: not running yet\n");
    return 0;
}
