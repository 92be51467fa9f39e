#include "learner/table_text_format.hpp"

namespace mitpar::learner {

namespace {

constexpr std::size_t kMaxFields = kMaxStateDimension + kSavedMoves + 1;

// Appends the decimal form of v; false if it does not fit.
bool put_int(std::int64_t v, char* out, std::size_t size, std::size_t& pos) {
    char digits[24];
    std::size_t n = 0;
    const bool negative = v < 0;
    std::uint64_t u = negative ? static_cast<std::uint64_t>(-v) : static_cast<std::uint64_t>(v);
    do {
        digits[n++] = static_cast<char>('0' + u % 10);
        u /= 10;
    } while (u != 0);
    if (pos + n + (negative ? 1 : 0) > size) {
        return false;
    }
    if (negative) {
        out[pos++] = '-';
    }
    while (n != 0) {
        out[pos++] = digits[--n];
    }
    return true;
}

bool put_char(char c, char* out, std::size_t size, std::size_t& pos) {
    if (pos >= size) {
        return false;
    }
    out[pos++] = c;
    return true;
}

bool parse_int(const char* s, std::size_t n, std::int64_t lo, std::int64_t hi, std::int64_t* v) {
    std::size_t i = 0;
    const bool negative = n > 0 && s[0] == '-';
    i = negative ? 1 : 0;
    if (i == n) {
        return false;
    }
    std::int64_t value = 0;
    for (; i < n; ++i) {
        if (s[i] < '0' || s[i] > '9') {
            return false;
        }
        value = value * 10 + (s[i] - '0');
        if (value > 0xFFFFFFFFll) {
            return false;
        }
    }
    value = negative ? -value : value;
    if (value < lo || value > hi) {
        return false;
    }
    *v = value;
    return true;
}

bool blank(char c) {
    return c == ' ' || c == '\t' || c == '\r';
}

TextStatus table_error(TableStatus s) {
    switch (s) {
        case TableStatus::kFull:
            return TextStatus::kTableFull;
        case TableStatus::kDuplicate:
            return TextStatus::kDuplicateState;
        case TableStatus::kZeroVisits:
            return TextStatus::kZeroVisits;
        case TableStatus::kOk:
        case TableStatus::kInvalidKey:
            break;
    }
    return TextStatus::kWrongFieldCount;
}

// One row's fields -> entry. `fields` holds `count` values.
TextStatus to_entry(const std::int64_t* fields, std::size_t count, StateEntry* entry) {
    const std::size_t dimension = count - kSavedMoves - 1;
    // 3 (Test5, Test6), 5 (the default) or 7 indices.
    if (count < kSavedMoves + 2 || (dimension != 3 && dimension != 5 && dimension != 7)) {
        return TextStatus::kWrongFieldCount;
    }
    *entry = StateEntry{};
    entry->key.count = static_cast<std::uint8_t>(dimension);
    for (std::size_t i = 0; i < count; ++i) {
        const std::int64_t v = fields[i];
        const bool visits = i == count - 1;
        if (visits ? v < 0 : (v < INT16_MIN || v > INT16_MAX)) {
            return TextStatus::kBadNumber;
        }
        if (i < dimension) {
            entry->key.index[i] = static_cast<std::int16_t>(v);
        } else if (!visits) {
            entry->distance[i - dimension] = static_cast<std::int16_t>(v);
        } else {
            entry->visits = static_cast<std::uint32_t>(v);
        }
    }
    return TextStatus::kOk;
}

}  // namespace

const char* text_status_name(TextStatus status) {
    switch (status) {
        case TextStatus::kOk:
            return "ok";
        case TextStatus::kBufferTooSmall:
            return "buffer too small";
        case TextStatus::kBadNumber:
            return "bad number";
        case TextStatus::kWrongFieldCount:
            return "wrong number of fields";
        case TextStatus::kMixedDimension:
            return "rows with different numbers of indices";
        case TextStatus::kZeroVisits:
            return "zero visits";
        case TextStatus::kDuplicateState:
            return "duplicate state";
        case TextStatus::kTableFull:
            return "table full";
    }
    return "unknown";
}

std::size_t format_row(const StateEntry& entry, char* out, std::size_t size) {
    std::size_t pos = 0;
    bool ok = true;
    for (std::size_t i = 0; ok && i < entry.key.count; ++i) {
        ok = put_int(entry.key.index[i], out, size, pos) && put_char(' ', out, size, pos);
    }
    for (std::size_t i = 0; ok && i < kSavedMoves; ++i) {
        ok = put_int(entry.distance[i], out, size, pos) && put_char(' ', out, size, pos);
    }
    ok = ok && put_int(entry.visits, out, size, pos) && put_char('\n', out, size, pos);
    return ok ? pos : 0;
}

TextResult dump_table_text(const StateTable& table, char* out, std::size_t size) {
    TextResult r;
    for (std::size_t i = 0; i < table.size(); ++i) {
        const std::size_t n = format_row(table.at(i), out + r.bytes, size - r.bytes);
        if (n == 0) {
            r.status = TextStatus::kBufferTooSmall;
            return r;
        }
        r.bytes += n;
    }
    return r;
}

TextResult parse_table_text(const char* text, std::size_t size, StateTable& table) {
    TextResult r;
    const std::size_t before = table.size();
    std::size_t dimension = before == 0 ? 0 : table.at(0).key.count;
    std::size_t pos = 0;
    while (pos < size && r.status == TextStatus::kOk) {
        ++r.line;
        std::int64_t fields[kMaxFields + 1];
        std::size_t count = 0;
        while (pos < size && text[pos] != '\n' && r.status == TextStatus::kOk) {
            if (blank(text[pos])) {
                ++pos;
                continue;
            }
            const std::size_t start = pos;
            while (pos < size && text[pos] != '\n' && !blank(text[pos])) {
                ++pos;
            }
            if (count == kMaxFields + 1) {
                r.status = TextStatus::kWrongFieldCount;
            } else if (!parse_int(text + start, pos - start, INT32_MIN, UINT32_MAX,
                                  &fields[count++])) {
                r.status = TextStatus::kBadNumber;
            }
        }
        pos += pos < size ? 1 : 0;  // the '\n'
        if (r.status != TextStatus::kOk || count == 0) {
            continue;
        }
        StateEntry entry;
        r.status = to_entry(fields, count, &entry);
        if (r.status != TextStatus::kOk) {
            continue;
        }
        if (dimension == 0) {
            dimension = entry.key.count;
        } else if (dimension != entry.key.count) {
            r.status = TextStatus::kMixedDimension;
            continue;
        }
        const TableStatus s = table.insert_entry(entry);
        if (s != TableStatus::kOk) {
            r.status = table_error(s);
        }
    }
    if (r.status != TextStatus::kOk) {
        table.truncate(before);
        return r;
    }
    r.bytes = pos;
    r.line = 0;
    return r;
}

}  // namespace mitpar::learner
