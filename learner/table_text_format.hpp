#pragma once

#include <cstddef>
#include <cstdint>

#include "learner/state_table.hpp"

namespace mitpar::learner {

// The table as text, Figure 2.5: one state per line, its indices (5 or 7; 3 for Test5 and
// Test6), the 10 saved distances in ring-slot order, the visit count, single spaces,
// '\n' after every row.
enum class TextStatus : std::uint8_t {
    kOk,
    kBufferTooSmall,   // dump: nothing past the last whole row was written
    kBadNumber,        // parse: a field is not a decimal integer that fits
    kWrongFieldCount,  // parse: a row is not 3/5/7 indices + 10 distances + visits
    kMixedDimension,   // parse: rows with different numbers of indices
    kZeroVisits,       // parse: visits 0 (the thesis' end-of-list marker) in a row
    kDuplicateState,   // parse: the state is already in the table
    kTableFull,        // parse: more rows than room
};

struct TextResult {
    TextStatus status = TextStatus::kOk;
    std::size_t bytes = 0;   // written (dump) or consumed (parse)
    std::uint32_t line = 0;  // parse: 1-based line of the error
};

const char* text_status_name(TextStatus status);

// Write one row; returns the row's length, or 0 if it does not fit in `size` bytes.
std::size_t format_row(const StateEntry& entry, char* out, std::size_t size);

// Every row in insertion order. The output is not NUL-terminated.
TextResult dump_table_text(const StateTable& table, char* out, std::size_t size);

// Append the rows of `text` (fields separated by spaces or tabs, blank lines and '\r'
// ignored) to `table`. On any error the table is left as it was.
TextResult parse_table_text(const char* text, std::size_t size, StateTable& table);

}  // namespace mitpar::learner
