// The force_io answer to `status` on its console: forces, offsets, overload, stream
// health, settle state. Written into a caller's fixed buffer; no allocation.
#pragma once

#include <cstddef>
#include <span>

#include "firmware/force_io/force_io_service.hpp"
#include "hal/status.hpp"

namespace mitpar::firmware::force_io {

// Writes NUL-terminated text and its length (without the NUL). kOverflow when the buffer
// was too small: the text is then cut short but still terminated. kInvalidArgument for an
// empty buffer.
hal::Status format_status(const ForceIoStatus& status, std::span<char> buffer, std::size_t& length);

}  // namespace mitpar::firmware::force_io
