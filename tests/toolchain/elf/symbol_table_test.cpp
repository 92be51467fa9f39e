// The ELF symbol table reader on ELF files built here byte by byte (the layout m68k-elf's
// linker writes: header, sections, a symbol table linked to its string table), and on
// files that are not what it reads, each refused with the file's name and what was wrong.
#include "toolchain/elf/symbol_table.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace mitpar::elf {
namespace {

using ::testing::HasSubstr;

struct TestSymbol {
    std::string name;
    std::uint32_t value;
    std::uint8_t binding;   // 0 local, 1 global, 2 weak
    std::uint16_t section;  // 0: undefined
};

// A big-endian ELF32 file: header, the string table, the symbol table, then three section
// headers (null, .symtab linked to section 2, .strtab).
class ElfBuilder {
  public:
    std::vector<std::uint8_t> build(const std::vector<TestSymbol>& symbols) const {
        std::vector<std::uint8_t> strings{0};
        std::vector<std::uint8_t> table(16, 0);  // symbol 0 is the null symbol
        for (const TestSymbol& s : symbols) {
            const auto name_at = static_cast<std::uint32_t>(strings.size());
            strings.insert(strings.end(), s.name.begin(), s.name.end());
            strings.push_back(0);
            put32(table, name_at);
            put32(table, s.value);
            put32(table, 4);                                                 // st_size
            table.push_back(static_cast<std::uint8_t>(s.binding << 4 | 2));  // STT_FUNC
            table.push_back(0);
            put16(table, s.section);
        }
        std::vector<std::uint8_t> out(52, 0);
        const auto strings_at = static_cast<std::uint32_t>(out.size());
        out.insert(out.end(), strings.begin(), strings.end());
        while (out.size() % 4 != 0) {
            out.push_back(0);
        }
        const auto table_at = static_cast<std::uint32_t>(out.size());
        out.insert(out.end(), table.begin(), table.end());
        const auto headers_at = static_cast<std::uint32_t>(out.size());
        out.insert(out.end(), 40, 0);  // the null section
        section(out, symbol_type, table_at, static_cast<std::uint32_t>(table.size()), link);
        section(out, 3, strings_at, static_cast<std::uint32_t>(strings.size()), 0);
        const std::uint8_t ident[] = {0x7F, 'E', 'L', 'F', elf_class, data, 1};
        std::copy(std::begin(ident), std::end(ident), out.begin());
        set16(out, 16, 2);  // ET_EXEC
        set16(out, 18, 4);  // EM_68K
        set32(out, 32, headers_at);
        set16(out, 40, 52);  // e_ehsize
        set16(out, 46, 40);  // e_shentsize
        set16(out, 48, 3);   // e_shnum
        return out;
    }

    std::uint8_t elf_class = 1;
    std::uint8_t data = 2;
    std::uint32_t symbol_type = 2;  // SHT_SYMTAB
    std::uint32_t link = 2;

  private:
    static void put32(std::vector<std::uint8_t>& v, std::uint32_t x) {
        for (int shift = 24; shift >= 0; shift -= 8) {
            v.push_back(static_cast<std::uint8_t>(x >> shift));
        }
    }
    static void put16(std::vector<std::uint8_t>& v, std::uint16_t x) {
        v.push_back(static_cast<std::uint8_t>(x >> 8));
        v.push_back(static_cast<std::uint8_t>(x));
    }
    static void set32(std::vector<std::uint8_t>& v, std::size_t at, std::uint32_t x) {
        for (int i = 0; i < 4; ++i) {
            v[at + i] = static_cast<std::uint8_t>(x >> (24 - 8 * i));
        }
    }
    static void set16(std::vector<std::uint8_t>& v, std::size_t at, std::uint16_t x) {
        v[at] = static_cast<std::uint8_t>(x >> 8);
        v[at + 1] = static_cast<std::uint8_t>(x);
    }
    static void section(std::vector<std::uint8_t>& out, std::uint32_t type, std::uint32_t offset,
                        std::uint32_t size, std::uint32_t link) {
        put32(out, 0);  // sh_name
        put32(out, type);
        put32(out, 0);  // sh_flags
        put32(out, 0);  // sh_addr
        put32(out, offset);
        put32(out, size);
        put32(out, link);
        put32(out, 0);  // sh_info
        put32(out, 4);  // sh_addralign
        put32(out, type == 2 ? 16 : 0);
    }
};

const std::vector<TestSymbol> kSymbols = {
    {"decision_probe_begin", 0x00010A40, 1, 1},
    {"helper", 0x00010100, 0, 1},  // a static in one file
    {"helper", 0x00010200, 1, 1},  // and the global of the same name
    {"memcpy", 0, 1, 0},           // undefined: not an address of the image
    {"weak_default", 0x00010300, 2, 1},
};

std::string error_of(const std::vector<std::uint8_t>& bytes) {
    try {
        SymbolTable::parse(bytes, "probe.elf");
    } catch (const ElfError& error) {
        return error.what();
    }
    ADD_FAILURE() << "no error";
    return {};
}

TEST(SymbolTable, FindsEachDefinedSymbolsAddressAndPrefersTheGlobalOfTwoNamesakes) {
    const SymbolTable table = SymbolTable::parse(ElfBuilder{}.build(kSymbols), "probe.elf");
    EXPECT_EQ(table.address_of("decision_probe_begin"), 0x00010A40u);
    EXPECT_EQ(table.find("helper"), 0x00010200u);
    EXPECT_EQ(table.find("weak_default"), 0x00010300u);
    EXPECT_FALSE(table.find("memcpy").has_value());
    EXPECT_FALSE(table.find("decision_probe").has_value());
    EXPECT_EQ(table.size(), 3u);
}

TEST(SymbolTable, AMissingSymbolIsAnErrorNamingItAndTheFile) {
    const SymbolTable table = SymbolTable::parse(ElfBuilder{}.build(kSymbols), "probe.elf");
    try {
        table.address_of("decision_probe_end");
        ADD_FAILURE() << "no error";
    } catch (const ElfError& error) {
        EXPECT_THAT(error.what(), HasSubstr("probe.elf"));
        EXPECT_THAT(error.what(), HasSubstr("no symbol decision_probe_end"));
    }
}

TEST(SymbolTable, ReadsAFile) {
    const std::filesystem::path path =
        std::filesystem::path(::testing::TempDir()) / "symbol_table_test.elf";
    const std::vector<std::uint8_t> bytes = ElfBuilder{}.build(kSymbols);
    {
        std::ofstream out(path, std::ios::binary);
        out.write(reinterpret_cast<const char*>(bytes.data()),
                  static_cast<std::streamsize>(bytes.size()));
    }
    EXPECT_EQ(SymbolTable::read(path.string()).address_of("decision_probe_begin"), 0x00010A40u);
    std::filesystem::remove(path);
    try {
        SymbolTable::read(path.string());
        ADD_FAILURE() << "no error";
    } catch (const ElfError& error) {
        EXPECT_THAT(error.what(), HasSubstr(path.string() + ": cannot be opened"));
    }
}

TEST(SymbolTable, RefusesWhatIsNotABigEndianElf32FileWithASymbolTable) {
    std::vector<std::uint8_t> not_elf = ElfBuilder{}.build(kSymbols);
    not_elf[1] = 'X';
    EXPECT_THAT(error_of(not_elf), HasSubstr("probe.elf: not an ELF file"));

    ElfBuilder wide;
    wide.elf_class = 2;
    EXPECT_THAT(error_of(wide.build(kSymbols)), HasSubstr("not a 32-bit ELF file (class 2)"));

    ElfBuilder little;
    little.data = 1;
    EXPECT_THAT(error_of(little.build(kSymbols)),
                HasSubstr("not a big-endian ELF file (data encoding 1)"));

    ElfBuilder stripped;
    stripped.symbol_type = 1;  // SHT_PROGBITS
    EXPECT_THAT(error_of(stripped.build(kSymbols)), HasSubstr("no symbol table"));

    ElfBuilder bad_link;
    bad_link.link = 7;
    EXPECT_THAT(error_of(bad_link.build(kSymbols)),
                HasSubstr("the symbol table's string table is section 7 of 3"));
}

TEST(SymbolTable, AFileCutShortSaysWhatRunsPastItsEnd) {
    const std::vector<std::uint8_t> whole = ElfBuilder{}.build(kSymbols);
    EXPECT_THAT(error_of({whole.begin(), whole.begin() + 20}),
                HasSubstr("cut short: the ELF header"));
    EXPECT_THAT(error_of({whole.begin(), whole.end() - 8}),
                HasSubstr("cut short: a section header"));
}

}  // namespace
}  // namespace mitpar::elf
