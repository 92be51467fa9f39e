// The start-up banner every image prints: who it is, which build, where it lives.
#pragma once

#include "hal/boot_info.hpp"

namespace mitpar::firmware {

const char* version();
void print_banner(const char* image_name, const hal::BootInfo& boot);

}  // namespace mitpar::firmware
