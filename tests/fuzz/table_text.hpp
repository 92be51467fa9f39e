// The fuzz targets' view of a table: its Figure 2.5 text, to compare two tables by.
#pragma once

#include <string>

#include "learner/state_table.hpp"
#include "learner/table_text_format.hpp"
#include "tests/fuzz/fuzz_check.hpp"

namespace mitpar::fuzz {

inline std::string table_text(const learner::StateTable& table) {
    // A row is at most 7 + 10 indices and distances of 7 characters and a visit count.
    std::string text(table.size() * 160 + 1, '\0');
    const learner::TextResult result = learner::dump_table_text(table, text.data(), text.size());
    MITPAR_FUZZ_CHECK(result.status == learner::TextStatus::kOk);
    text.resize(result.bytes);
    return text;
}

}  // namespace mitpar::fuzz
