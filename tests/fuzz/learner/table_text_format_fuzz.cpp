// parse_table_text on any text, appended to a table that already holds a row: on an error
// the table is as it was and the error's line is within the text; rows it took dump and
// parse back to the same table.
#include <cstddef>
#include <cstdint>
#include <string>

#include "learner/state_table.hpp"
#include "learner/table_text_format.hpp"
#include "tests/fuzz/fuzz_check.hpp"
#include "tests/fuzz/table_text.hpp"

namespace lrn = mitpar::learner;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static constexpr char kFirstRow[] = "1 2 3 4 5 0 0 0 0 0 0 0 0 0 0 1\n";
    lrn::FixedStateTable<64> table;
    MITPAR_FUZZ_CHECK(lrn::parse_table_text(kFirstRow, sizeof kFirstRow - 1, table).status ==
                      lrn::TextStatus::kOk);
    const std::string before = mitpar::fuzz::table_text(table);

    const char* text = reinterpret_cast<const char*>(data);
    const lrn::TextResult result = lrn::parse_table_text(text, size, table);
    if (result.status != lrn::TextStatus::kOk) {
        MITPAR_FUZZ_CHECK(mitpar::fuzz::table_text(table) == before);
        std::size_t lines = 1;
        for (std::size_t i = 0; i < size; ++i)
            lines += text[i] == '\n' ? 1 : 0;
        MITPAR_FUZZ_CHECK(result.line >= 1 && result.line <= lines);
        return 0;
    }
    MITPAR_FUZZ_CHECK(result.bytes <= size);
    const std::string dumped = mitpar::fuzz::table_text(table);
    lrn::FixedStateTable<64> again;
    MITPAR_FUZZ_CHECK(lrn::parse_table_text(dumped.data(), dumped.size(), again).status ==
                      lrn::TextStatus::kOk);
    MITPAR_FUZZ_CHECK(mitpar::fuzz::table_text(again) == dumped);
    return 0;
}
