// Any lines as the rows of a `table load` (the first byte picks the state set's index
// count, 3, 5 or 7): the loader either takes every row, each with that many indices, or
// names the first bad line; rows it took dump and parse back to the same table.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "firmware/learner/table_loader.hpp"
#include "learner/state_table.hpp"
#include "learner/table_text_format.hpp"
#include "tests/fuzz/fuzz_check.hpp"
#include "tests/fuzz/table_text.hpp"

namespace fl = mitpar::firmware::learner;
namespace lrn = mitpar::learner;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0 || size > 16384)
        return 0;
    static constexpr std::uint8_t kIndexCounts[] = {3, 5, 7};
    const std::uint8_t indices = kIndexCounts[data[0] % 3];
    const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);

    lrn::FixedStateTable<64> staging;
    fl::TableLoader loader;
    loader.begin(staging, indices);
    std::uint32_t lines = 0;
    for (std::size_t at = 0; at <= text.size();) {
        std::size_t end = text.find('\n', at);
        if (end == std::string_view::npos)
            end = text.size();
        const std::string line(text.substr(at, end - at));
        if (line.size() > 160)
            loader.overlong_line();
        else
            loader.line(line.c_str(), line.size());
        ++lines;
        at = end + 1;
    }
    MITPAR_FUZZ_CHECK(loader.rows() == staging.size());
    if (loader.failed()) {
        MITPAR_FUZZ_CHECK(loader.error_line() >= 1 && loader.error_line() <= lines);
        return 0;
    }
    for (std::size_t i = 0; i < staging.size(); ++i)
        MITPAR_FUZZ_CHECK(staging.at(i).key.count == indices);
    const std::string dumped = mitpar::fuzz::table_text(staging);
    lrn::FixedStateTable<64> again;
    MITPAR_FUZZ_CHECK(lrn::parse_table_text(dumped.data(), dumped.size(), again).status ==
                      lrn::TextStatus::kOk);
    MITPAR_FUZZ_CHECK(mitpar::fuzz::table_text(again) == dumped);
    return 0;
}
