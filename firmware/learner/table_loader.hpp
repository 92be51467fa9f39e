// `table load`: Figure 2.5 rows, one console line at a time, into a staging table, so the
// learned table is replaced only once every row up to `end` has passed. The first bad
// line is kept (its number counts every line after the command, blank ones too); the
// lines after it are read and ignored up to `end`.
#pragma once

#include <cstddef>
#include <cstdint>

#include "learner/state_table.hpp"
#include "learner/table_text_format.hpp"

namespace mitpar::firmware::learner {

enum class LoadError : unsigned char {
    kNone,
    kText,       // parse_table_text refused the row: text_status says why
    kDimension,  // the row's index count is not the state set's
    kOverlong,   // longer than a console line
};

class TableLoader {
  public:
    // staging is cleared; rows must have `indices` indices (the configured state set).
    void begin(mitpar::learner::StateTable& staging, std::uint8_t indices);
    void line(const char* text, std::size_t length);
    void overlong_line();

    bool failed() const { return error_ != LoadError::kNone; }
    LoadError error() const { return error_; }
    mitpar::learner::TextStatus text_status() const { return text_status_; }
    std::uint32_t error_line() const { return error_line_; }
    std::uint8_t found_indices() const { return found_indices_; }
    std::uint8_t expected_indices() const { return indices_; }
    std::size_t rows() const { return staging_ != nullptr ? staging_->size() : 0; }

  private:
    void fail(LoadError error);

    mitpar::learner::StateTable* staging_ = nullptr;
    std::uint8_t indices_ = 0;
    std::uint32_t lines_ = 0;
    LoadError error_ = LoadError::kNone;
    mitpar::learner::TextStatus text_status_ = mitpar::learner::TextStatus::kOk;
    std::uint32_t error_line_ = 0;
    std::uint8_t found_indices_ = 0;
};

}  // namespace mitpar::firmware::learner
