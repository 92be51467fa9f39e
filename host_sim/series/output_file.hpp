#pragma once
// Writing one output file whole: created or truncated, written by `body`, checked.

#include <filesystem>
#include <functional>
#include <iosfwd>

namespace mitpar::series {

// Throws std::runtime_error "PATH: cannot write" if the file cannot be written.
void write_output_file(const std::filesystem::path& path,
                       const std::function<void(std::ostream&)>& body);

}  // namespace mitpar::series
