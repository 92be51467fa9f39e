#include "toolchain/srec/reader.hpp"

#include <fmt/format.h>

#include <fstream>
#include <istream>
#include <map>

#include "toolchain/srec/srec_error.hpp"

namespace mitpar::srec {

namespace {

bool blank(const std::string& text) {
    return text.find_first_not_of(" \t\r\n") == std::string::npos;
}

std::string range(std::uint64_t first, std::uint64_t end) {
    return fmt::format("0x{:X}-0x{:X}", first, end - 1);
}

// Checks one file's structure record by record; keeps which line set which bytes.
class ImageBuilder {
  public:
    ImageBuilder(const SrecFile& file, const ReadOptions& options)
        : file_(file), options_(options) {}

    Image build() {
        for (std::size_t i = 0; i < file_.records.size(); ++i)
            take(i, file_.records[i]);
        if (options_.require_entry && !entry_line_)
            throw SrecError(file_.name, file_.line_count,
                            "no termination record (S7/S8/S9) at the end of the file");
        return std::move(image_);
    }

  private:
    [[noreturn]] void fail(std::size_t line, const std::string& problem) const {
        throw SrecError(file_.name, line, problem);
    }

    void take(std::size_t index, const NumberedRecord& numbered) {
        const Record& record = numbered.record;
        const std::size_t line = numbered.line;
        const int type = static_cast<int>(record.type);
        if (entry_line_)
            fail(line, fmt::format("S{} record after the termination record on line {}", type,
                                   *entry_line_));
        if (record.type == RecordType::kHeader) {
            if (index != 0)
                fail(line, fmt::format("S0 header must be the first record (first is on line {})",
                                       file_.records.front().line));
            image_.set_header(record.data);
        } else if (is_data(record.type)) {
            take_data(record, line);
        } else if (is_count(record.type)) {
            if (count_line_)
                fail(line, fmt::format("second record count (first on line {})", *count_line_));
            if (record.address != data_records_)
                fail(line, fmt::format("S{} says {} data records, {} precede it", type,
                                       record.address, data_records_));
            count_line_ = line;
        } else {
            check_window(line, record.address, 1, "entry address");
            image_.set_entry(record.address);
            entry_line_ = line;
        }
    }

    void take_data(const Record& record, std::size_t line) {
        ++data_records_;
        if (record.data.empty())
            return;
        const std::uint64_t end = std::uint64_t{record.address} + record.data.size();
        const std::uint64_t top = max_address(record.type);
        if (end - 1 > top)
            fail(line, fmt::format("S{} data {} runs past 0x{:X}, the top of its {}-bit address "
                                   "space",
                                   static_cast<int>(record.type), range(record.address, end), top,
                                   8 * address_bytes(record.type)));
        check_window(line, record.address, record.data.size(), "data");
        if (auto at = image_.first_overlap(record.address, record.data.size())) {
            auto owner = std::prev(lines_.upper_bound(*at));
            fail(line, fmt::format("data {} overlaps line {} ({})", range(record.address, end),
                                   owner->second.line, range(owner->first, owner->second.end)));
        }
        image_.add(record.address, record.data);
        lines_[record.address] = {end, line};
    }

    void check_window(std::size_t line, std::uint32_t address, std::size_t size,
                      const char* what) const {
        if (!options_.window)
            return;
        const MemoryWindow& window = *options_.window;
        const std::uint64_t end = std::uint64_t{address} + size;
        const std::uint64_t window_end = std::uint64_t{window.base} + window.size;
        if (address < window.base || end > window_end)
            fail(line, fmt::format("{} {} lies outside the memory window {}", what,
                                   range(address, end), range(window.base, window_end)));
    }

    struct Owner {
        std::uint64_t end;
        std::size_t line;
    };

    const SrecFile& file_;
    const ReadOptions& options_;
    Image image_;
    std::map<std::uint32_t, Owner> lines_;  // record start -> its end and line
    std::size_t data_records_ = 0;
    std::optional<std::size_t> count_line_;
    std::optional<std::size_t> entry_line_;
};

}  // namespace

SrecFile read_records(std::istream& in, const std::string& name) {
    SrecFile file;
    file.name = name;
    std::string text;
    while (std::getline(in, text)) {
        ++file.line_count;
        if (blank(text))
            continue;
        file.records.push_back({file.line_count, parse_record(text, name, file.line_count)});
    }
    return file;
}

SrecFile read_records_file(const std::string& path) {
    std::ifstream in(path);
    if (!in)
        throw SrecError(path, 0, "cannot open file");
    return read_records(in, path);
}

Image build_image(const SrecFile& file, const ReadOptions& options) {
    return ImageBuilder(file, options).build();
}

Image read_image_file(const std::string& path, const ReadOptions& options) {
    return build_image(read_records_file(path), options);
}

}  // namespace mitpar::srec
