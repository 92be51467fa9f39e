#include "host_sim/series/output_file.hpp"

#include <fstream>
#include <stdexcept>

namespace mitpar::series {

void write_output_file(const std::filesystem::path& path,
                       const std::function<void(std::ostream&)>& body) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    body(out);
    out.close();
    if (!out) {
        throw std::runtime_error(path.string() + ": cannot write");
    }
}

}  // namespace mitpar::series
