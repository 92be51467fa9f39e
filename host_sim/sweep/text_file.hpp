#pragma once
// A whole file as text, for the sweep's small files (sweep files, completion markers).

#include <filesystem>
#include <optional>
#include <string>

namespace mitpar::sweep {

// None if the file cannot be read.
std::optional<std::string> read_text_file(const std::filesystem::path& path);

}  // namespace mitpar::sweep
