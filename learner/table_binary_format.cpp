#include "learner/table_binary_format.hpp"

#include "learner/crc32.hpp"

namespace mitpar::learner {

namespace {

constexpr std::uint8_t kMagic[4] = {'M', 'L', 'S', 'T'};

void put16(std::uint8_t*& p, std::uint16_t v) {
    *p++ = static_cast<std::uint8_t>(v >> 8);
    *p++ = static_cast<std::uint8_t>(v);
}

void put32(std::uint8_t*& p, std::uint32_t v) {
    put16(p, static_cast<std::uint16_t>(v >> 16));
    put16(p, static_cast<std::uint16_t>(v));
}

std::uint16_t get16(const std::uint8_t*& p) {
    const std::uint16_t v = static_cast<std::uint16_t>((p[0] << 8) | p[1]);
    p += 2;
    return v;
}

std::uint32_t get32(const std::uint8_t*& p) {
    const std::uint32_t high = get16(p);
    return (high << 16) | get16(p);
}

}  // namespace

const char* binary_status_name(BinaryStatus status) {
    switch (status) {
        case BinaryStatus::kOk:
            return "ok";
        case BinaryStatus::kBufferTooSmall:
            return "buffer too small";
        case BinaryStatus::kTruncated:
            return "truncated";
        case BinaryStatus::kBadMagic:
            return "bad magic";
        case BinaryStatus::kBadVersion:
            return "unsupported version";
        case BinaryStatus::kBadCrc:
            return "CRC mismatch";
        case BinaryStatus::kBadEntry:
            return "bad entry";
        case BinaryStatus::kDuplicate:
            return "duplicate state";
        case BinaryStatus::kTableFull:
            return "table full";
    }
    return "unknown";
}

std::size_t table_binary_size(const StateTable& table) {
    return kTableBinaryHeader + table.size() * kTableBinaryEntry + 4;
}

BinaryStatus TableBinaryWriter::begin(const StateTable& table, std::uint8_t* out,
                                      std::size_t size) {
    table_ = &table;
    out_ = out;
    p_ = out;
    next_ = 0;
    done_ = true;
    if (size < table_binary_size(table)) {
        return BinaryStatus::kBufferTooSmall;
    }
    for (std::uint8_t c : kMagic) {
        *p_++ = c;
    }
    put16(p_, kTableBinaryVersion);
    put16(p_, static_cast<std::uint16_t>(kSavedMoves));
    put32(p_, static_cast<std::uint32_t>(table.size()));
    crc_ = crc32(out_, kTableBinaryHeader);
    done_ = false;
    return BinaryStatus::kOk;
}

bool TableBinaryWriter::write_entries(std::size_t entries) {
    if (done_) {
        return false;
    }
    std::uint8_t* const from = p_;
    for (std::size_t n = 0; n < entries && next_ < table_->size(); ++n, ++next_) {
        const StateEntry& e = table_->at(next_);
        *p_++ = e.key.count;
        for (std::int16_t v : e.key.index) {
            put16(p_, static_cast<std::uint16_t>(v));
        }
        for (std::int16_t v : e.distance) {
            put16(p_, static_cast<std::uint16_t>(v));
        }
        put32(p_, e.visits);
    }
    crc_ = crc32(from, static_cast<std::size_t>(p_ - from), crc_);
    if (next_ < table_->size()) {
        return true;
    }
    put32(p_, crc_);
    done_ = true;
    return false;
}

BinaryStatus write_table_binary(const StateTable& table, std::uint8_t* out, std::size_t size,
                                std::size_t* written) {
    *written = 0;
    TableBinaryWriter writer;
    const BinaryStatus status = writer.begin(table, out, size);
    if (status != BinaryStatus::kOk) {
        return status;
    }
    while (writer.write_entries(table.size())) {
    }
    *written = writer.written();
    return BinaryStatus::kOk;
}

BinaryStatus read_table_binary(const std::uint8_t* data, std::size_t size, StateTable& table) {
    if (size < kTableBinaryHeader + 4) {
        return BinaryStatus::kTruncated;
    }
    for (std::size_t i = 0; i < 4; ++i) {
        if (data[i] != kMagic[i]) {
            return BinaryStatus::kBadMagic;
        }
    }
    const std::uint8_t* p = data + 4;
    if (get16(p) != kTableBinaryVersion || get16(p) != kSavedMoves) {
        return BinaryStatus::kBadVersion;
    }
    const std::uint32_t count = get32(p);
    if (count > (size - kTableBinaryHeader - 4) / kTableBinaryEntry) {
        return BinaryStatus::kTruncated;
    }
    const std::size_t body = kTableBinaryHeader + count * kTableBinaryEntry;
    const std::uint8_t* crc_at = data + body;
    if (crc32(data, body) != get32(crc_at)) {
        return BinaryStatus::kBadCrc;
    }
    const std::size_t before = table.size();
    BinaryStatus status = BinaryStatus::kOk;
    for (std::uint32_t n = 0; n < count && status == BinaryStatus::kOk; ++n) {
        StateEntry e;
        e.key.count = *p++;
        for (std::int16_t& v : e.key.index) {
            v = static_cast<std::int16_t>(get16(p));
        }
        for (std::int16_t& v : e.distance) {
            v = static_cast<std::int16_t>(get16(p));
        }
        e.visits = get32(p);
        switch (table.insert_entry(e)) {
            case TableStatus::kOk:
                break;
            case TableStatus::kFull:
                status = BinaryStatus::kTableFull;
                break;
            case TableStatus::kDuplicate:
                status = BinaryStatus::kDuplicate;
                break;
            case TableStatus::kInvalidKey:
            case TableStatus::kZeroVisits:
                status = BinaryStatus::kBadEntry;
                break;
        }
    }
    if (status != BinaryStatus::kOk) {
        table.truncate(before);
    }
    return status;
}

}  // namespace mitpar::learner
