#include "toolchain/srec/writer.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <ostream>
#include <stdexcept>

#include "toolchain/srec/record.hpp"

namespace mitpar::srec {

namespace {

struct WidthTypes {
    RecordType data;
    RecordType entry;
};

// Data records and the termination record that goes with them.
WidthTypes types_for(AddressWidth width) {
    switch (width) {
        case AddressWidth::k16:
            return {RecordType::kData16, RecordType::kEntry16};
        case AddressWidth::k24:
            return {RecordType::kData24, RecordType::kEntry24};
        case AddressWidth::k32:
            break;
    }
    return {RecordType::kData32, RecordType::kEntry32};
}

}  // namespace

AddressWidth smallest_width(const Image& image) {
    const std::uint64_t top = std::max<std::uint64_t>(image.empty() ? 0 : image.end_address() - 1,
                                                      image.entry().value_or(0));
    if (top <= 0xFFFF)
        return AddressWidth::k16;
    if (top <= 0xFFFFFF)
        return AddressWidth::k24;
    return AddressWidth::k32;
}

std::string write_srec(const Image& image, const WriteOptions& options) {
    const auto [type, entry_type] = types_for(options.width);
    if (options.bytes_per_record == 0 || options.bytes_per_record > max_data_bytes(type))
        throw std::invalid_argument(fmt::format("{} bytes per record: S{} holds 1 to {}",
                                                options.bytes_per_record, static_cast<int>(type),
                                                max_data_bytes(type)));
    if (!image.empty() && image.end_address() - 1 > max_address(type))
        throw std::invalid_argument(fmt::format(
            "data up to 0x{:X} does not fit {}-bit S{} records", image.end_address() - 1,
            static_cast<int>(options.width), static_cast<int>(type)));

    std::string out;
    auto emit = [&](const Record& record) { out += format_record(record) + options.line_end; };
    if (!image.header().empty())
        emit({RecordType::kHeader, 0, image.header()});

    std::uint32_t data_records = 0;
    // A structured binding is captured by copy (clang 14, the fuzz build, refuses it by
    // reference).
    image.for_each_chunk([&, data_type = type](std::uint32_t address,
                                               std::span<const std::uint8_t> bytes) {
        for (std::size_t offset = 0; offset < bytes.size(); offset += options.bytes_per_record) {
            const auto part =
                bytes.subspan(offset, std::min(options.bytes_per_record, bytes.size() - offset));
            emit({data_type,
                  static_cast<std::uint32_t>(address + offset),
                  {part.begin(), part.end()}});
            ++data_records;
        }
    });
    if (options.write_count) {
        if (data_records <= max_address(RecordType::kCount16))
            emit({RecordType::kCount16, data_records, {}});
        else if (data_records <= max_address(RecordType::kCount24))
            emit({RecordType::kCount24, data_records, {}});
        // More records than S6 can count: the count is optional, so leave it out.
    }
    emit({entry_type, image.entry().value_or(0), {}});
    return out;
}

void write_srec(std::ostream& out, const Image& image, const WriteOptions& options) {
    out << write_srec(image, options);
}

}  // namespace mitpar::srec
