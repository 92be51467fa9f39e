#include "toolchain/elf/symbol_table.hpp"

#include <algorithm>
#include <fstream>
#include <iterator>
#include <vector>

namespace mitpar::elf {

namespace {

// ELF32 (the System V ABI's gABI): header, section header and symbol sizes and fields.
constexpr std::size_t kHeaderSize = 52;
constexpr std::size_t kSectionHeaderSize = 40;
constexpr std::size_t kSymbolSize = 16;
constexpr std::uint8_t kClass32 = 1;
constexpr std::uint8_t kBigEndian = 2;
constexpr std::uint32_t kSymbolTableSection = 2;  // SHT_SYMTAB
constexpr std::uint16_t kUndefinedSection = 0;    // SHN_UNDEF
constexpr std::uint8_t kGlobalBinding = 1;        // STB_GLOBAL
constexpr std::uint8_t kWeakBinding = 2;          // STB_WEAK

class Reader {
  public:
    Reader(std::span<const std::uint8_t> bytes, const std::string& name)
        : bytes_(bytes), name_(name) {}

    std::uint32_t u32(std::size_t at, const char* what) const {
        need(at, 4, what);
        return std::uint32_t{bytes_[at]} << 24 | std::uint32_t{bytes_[at + 1]} << 16 |
               std::uint32_t{bytes_[at + 2]} << 8 | bytes_[at + 3];
    }
    std::uint16_t u16(std::size_t at, const char* what) const {
        need(at, 2, what);
        return static_cast<std::uint16_t>(bytes_[at] << 8 | bytes_[at + 1]);
    }
    std::uint8_t u8(std::size_t at, const char* what) const {
        need(at, 1, what);
        return bytes_[at];
    }
    void need(std::size_t at, std::size_t size, const char* what) const {
        if (at > bytes_.size() || size > bytes_.size() - at) {
            fail(std::string("cut short: ") + what + " at offset " + std::to_string(at) +
                 " runs past the file's " + std::to_string(bytes_.size()) + " bytes");
        }
    }
    // The NUL-terminated string at `at` inside [table, table + size).
    std::string string_at(std::size_t table, std::size_t size, std::size_t at) const {
        need(table, size, "the symbol string table");
        if (at >= size) {
            fail("a symbol's name at " + std::to_string(at) + " is outside its string table of " +
                 std::to_string(size) + " bytes");
        }
        const auto* begin = bytes_.data() + table + at;
        const auto* end = bytes_.data() + table + size;
        const auto* nul = std::find(begin, end, std::uint8_t{0});
        if (nul == end) {
            fail("a symbol's name runs past the end of its string table");
        }
        return std::string(begin, nul);
    }
    [[noreturn]] void fail(const std::string& what) const { throw ElfError(name_ + ": " + what); }

  private:
    std::span<const std::uint8_t> bytes_;
    const std::string& name_;
};

}  // namespace

SymbolTable SymbolTable::read(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    if (!in) {
        throw ElfError(path + ": cannot be opened");
    }
    const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                          std::istreambuf_iterator<char>());
    if (in.bad()) {
        throw ElfError(path + ": could not be read");
    }
    return parse(bytes, path);
}

SymbolTable SymbolTable::parse(std::span<const std::uint8_t> bytes, const std::string& name) {
    const Reader r(bytes, name);
    r.need(0, kHeaderSize, "the ELF header");
    if (bytes[0] != 0x7F || bytes[1] != 'E' || bytes[2] != 'L' || bytes[3] != 'F') {
        r.fail("not an ELF file (no \\x7FELF at its start)");
    }
    if (bytes[4] != kClass32) {
        r.fail("not a 32-bit ELF file (class " + std::to_string(bytes[4]) + ")");
    }
    if (bytes[5] != kBigEndian) {
        r.fail("not a big-endian ELF file (data encoding " + std::to_string(bytes[5]) + ")");
    }
    const std::uint32_t section_headers = r.u32(32, "e_shoff");
    const std::uint16_t entry_size = r.u16(46, "e_shentsize");
    const std::uint16_t sections = r.u16(48, "e_shnum");
    if (sections != 0 && entry_size < kSectionHeaderSize) {
        r.fail("section headers of " + std::to_string(entry_size) + " bytes, fewer than " +
               std::to_string(kSectionHeaderSize));
    }
    const auto header = [&](std::size_t index) -> std::size_t {
        const std::size_t at = section_headers + index * entry_size;
        r.need(at, kSectionHeaderSize, "a section header");
        return at;
    };

    SymbolTable table;
    table.name_ = name;
    bool found = false;
    for (std::size_t s = 0; s < sections; ++s) {
        const std::size_t h = header(s);
        if (r.u32(h + 4, "sh_type") != kSymbolTableSection) {
            continue;
        }
        found = true;
        const std::uint32_t offset = r.u32(h + 16, "sh_offset");
        const std::uint32_t size = r.u32(h + 20, "sh_size");
        const std::uint32_t link = r.u32(h + 24, "sh_link");
        if (link >= sections) {
            r.fail("the symbol table's string table is section " + std::to_string(link) + " of " +
                   std::to_string(sections));
        }
        const std::size_t strings = header(link);
        const std::uint32_t strings_offset = r.u32(strings + 16, "sh_offset");
        const std::uint32_t strings_size = r.u32(strings + 20, "sh_size");
        r.need(offset, size, "the symbol table");
        for (std::size_t at = offset; at + kSymbolSize <= std::size_t{offset} + size;
             at += kSymbolSize) {
            const std::uint32_t name_at = r.u32(at, "st_name");
            const std::uint16_t section = r.u16(at + 14, "st_shndx");
            if (name_at == 0 || section == kUndefinedSection) {
                continue;
            }
            const std::uint8_t binding = r.u8(at + 12, "st_info") >> 4;
            const bool global = binding == kGlobalBinding || binding == kWeakBinding;
            const Symbol symbol{r.u32(at + 4, "st_value"), global};
            auto [it, inserted] =
                table.symbols_.emplace(r.string_at(strings_offset, strings_size, name_at), symbol);
            if (!inserted && global && !it->second.global) {
                it->second = symbol;
            }
        }
    }
    if (!found) {
        r.fail("no symbol table (was the image stripped?)");
    }
    return table;
}

std::optional<std::uint32_t> SymbolTable::find(std::string_view symbol) const {
    const auto it = symbols_.find(symbol);
    if (it == symbols_.end()) {
        return std::nullopt;
    }
    return it->second.value;
}

std::uint32_t SymbolTable::address_of(std::string_view symbol) const {
    const std::optional<std::uint32_t> value = find(symbol);
    if (!value) {
        throw ElfError(name_ + ": no symbol " + std::string(symbol));
    }
    return *value;
}

}  // namespace mitpar::elf
