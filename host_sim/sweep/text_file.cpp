#include "host_sim/sweep/text_file.hpp"

#include <fstream>
#include <iterator>

namespace mitpar::sweep {

std::optional<std::string> read_text_file(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        return std::nullopt;
    }
    std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    if (in.bad()) {
        return std::nullopt;
    }
    return text;
}

}  // namespace mitpar::sweep
