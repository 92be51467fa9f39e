// read_table_binary on any bytes (the first byte, when odd, has the CRC after the counted
// entries made good, so the entries get read), appended to a table that holds a row: on an error
// the table is as it was; a table it took writes and reads back the same.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "learner/crc32.hpp"
#include "learner/state_table.hpp"
#include "learner/table_binary_format.hpp"
#include "learner/table_text_format.hpp"
#include "tests/fuzz/fuzz_check.hpp"
#include "tests/fuzz/table_text.hpp"

namespace lrn = mitpar::learner;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0)
        return 0;
    std::vector<std::uint8_t> bytes(data + 1, data + size);
    if ((data[0] & 1) != 0 && bytes.size() >= lrn::kTableBinaryHeader) {
        // The CRC follows the entries the header counts.
        std::uint64_t count = 0;
        for (std::size_t i = 8; i < 12; ++i)
            count = count << 8 | bytes[i];
        const std::uint64_t body = lrn::kTableBinaryHeader + count * lrn::kTableBinaryEntry;
        if (body + 4 <= bytes.size()) {
            const std::uint32_t crc = lrn::crc32(bytes.data(), body);
            for (std::size_t i = 0; i < 4; ++i)
                bytes[body + i] = static_cast<std::uint8_t>(crc >> (24 - 8 * i));
        }
    }
    static constexpr char kFirstRow[] = "9 9 9 9 9 0 0 0 0 0 0 0 0 0 0 1\n";
    lrn::FixedStateTable<64> table;
    MITPAR_FUZZ_CHECK(lrn::parse_table_text(kFirstRow, sizeof kFirstRow - 1, table).status ==
                      lrn::TextStatus::kOk);
    const std::string before = mitpar::fuzz::table_text(table);

    if (lrn::read_table_binary(bytes.data(), bytes.size(), table) != lrn::BinaryStatus::kOk) {
        MITPAR_FUZZ_CHECK(mitpar::fuzz::table_text(table) == before);
        return 0;
    }
    std::vector<std::uint8_t> written(lrn::table_binary_size(table));
    std::size_t length = 0;
    MITPAR_FUZZ_CHECK(lrn::write_table_binary(table, written.data(), written.size(), &length) ==
                      lrn::BinaryStatus::kOk);
    MITPAR_FUZZ_CHECK(length == written.size());
    lrn::FixedStateTable<64> again;
    MITPAR_FUZZ_CHECK(lrn::read_table_binary(written.data(), length, again) ==
                      lrn::BinaryStatus::kOk);
    MITPAR_FUZZ_CHECK(mitpar::fuzz::table_text(again) == mitpar::fuzz::table_text(table));
    return 0;
}
