#include "host_sim/series/table_files.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>

#include "learner/table_binary_format.hpp"
#include "learner/table_text_format.hpp"

namespace mitpar::series {
namespace {

using learner::StateEntry;

std::string dump(const learner::StateTable& table) {
    std::string out(256 * (table.size() + 1), '\0');
    for (;;) {
        const learner::TextResult r = learner::dump_table_text(table, out.data(), out.size());
        if (r.status == learner::TextStatus::kOk) {
            out.resize(r.bytes);
            return out;
        }
        out.resize(out.size() * 2);
    }
}

HostTableStorage storage_for(std::size_t capacity) {
    capacity = std::max<std::size_t>(capacity, 1);
    return {std::vector<StateEntry>(capacity),
            std::vector<std::uint32_t>(learner::detail::slot_count_for(capacity))};
}

}  // namespace

HostStateTable::HostStateTable(std::size_t capacity)
    : HostTableStorage(storage_for(capacity)),
      learner::StateTable(entries.data(), slots.data(), entries.size(), slots.size()) {}

std::string table_text(const std::vector<StateEntry>& entries) {
    HostStateTable table(entries.size());
    for (std::size_t i = 0; i < entries.size(); ++i) {
        if (table.insert_entry(entries[i]) != learner::TableStatus::kOk) {
            throw TableFileError("learned table: entry " + std::to_string(i + 1) +
                                 " is a duplicate or has no visits");
        }
    }
    return dump(table);
}

std::vector<std::uint8_t> text_to_binary(const std::string& text, const std::string& source) {
    const std::size_t lines = static_cast<std::size_t>(std::count(text.begin(), text.end(), '\n'));
    HostStateTable table(lines + 1);
    const learner::TextResult r = learner::parse_table_text(text.data(), text.size(), table);
    if (r.status != learner::TextStatus::kOk) {
        throw TableFileError(source + ":" + std::to_string(r.line) + ": " +
                             learner::text_status_name(r.status));
    }
    std::vector<std::uint8_t> out(learner::table_binary_size(table));
    std::size_t written = 0;
    if (learner::write_table_binary(table, out.data(), out.size(), &written) !=
        learner::BinaryStatus::kOk) {
        throw TableFileError(source + ": cannot encode the table");
    }
    out.resize(written);
    return out;
}

std::string binary_to_text(const std::vector<std::uint8_t>& data, const std::string& source) {
    const std::size_t capacity = data.size() / learner::kTableBinaryEntry + 1;
    HostStateTable table(capacity);
    const learner::BinaryStatus s = learner::read_table_binary(data.data(), data.size(), table);
    if (s != learner::BinaryStatus::kOk) {
        throw TableFileError(source + ": " + learner::binary_status_name(s));
    }
    return dump(table);
}

std::vector<std::uint8_t> read_file_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw TableFileError(path + ": cannot open for reading");
    }
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void write_file_bytes(const std::string& path, const void* data, std::size_t size) {
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    out.write(static_cast<const char*>(data), static_cast<std::streamsize>(size));
    if (!out) {
        throw TableFileError(path + ": cannot write");
    }
}

}  // namespace mitpar::series
