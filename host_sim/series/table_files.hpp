#pragma once
// The learned table on the host: Figure 2.5 text (table.txt, learner/table_text_format)
// and the learner's binary form (learner/table_binary_format), converted both ways.

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "learner/state_table.hpp"

namespace mitpar::series {

class TableFileError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

struct HostTableStorage {
    std::vector<learner::StateEntry> entries;
    std::vector<std::uint32_t> slots;
};

// A StateTable whose capacity is chosen at run time (the host is not bound to the
// boards' fixed 4,096); the storage is a base so it exists before StateTable points at it.
class HostStateTable : private HostTableStorage, public learner::StateTable {
  public:
    explicit HostStateTable(std::size_t capacity);
};

// Entries in order; throws TableFileError on a duplicate or a zero-visit entry.
std::string table_text(const std::vector<learner::StateEntry>& entries);

// `source` names the input in errors: "FILE:LINE: wrong field count".
std::vector<std::uint8_t> text_to_binary(const std::string& text, const std::string& source);
std::string binary_to_text(const std::vector<std::uint8_t>& data, const std::string& source);

std::vector<std::uint8_t> read_file_bytes(const std::string& path);
void write_file_bytes(const std::string& path, const void* data, std::size_t size);

}  // namespace mitpar::series
