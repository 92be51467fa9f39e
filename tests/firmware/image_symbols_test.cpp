// The three product images link none of newlib's conversions that take memory from the
// heap, which the board refuses after start-up (board/ironics_iv3201a/syscalls.cpp):
// strtod and printf's floating-point conversions build their big integers with Balloc
// (malloc). The images' real values go through firmware/common/decimal_text.hpp and
// their text through newlib's integer-only printf (firmware/common/integer_printf.hpp).
// Read from each cross-built image's ELF symbol table.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "toolchain/elf/symbol_table.hpp"

namespace mitpar::firmware {
namespace {

constexpr const char* kImages[] = {"servo", "force_io", "learner"};

// strtod and its kin; dtoa and the big-integer arithmetic of mprec.c; the full printf
// family, which links dtoa whatever its format strings ask for.
constexpr const char* kHeapHungry[] = {
    "_strtod_r",  "strtod",      "_strtof_r",    "strtof",       "atof",    "_dtoa_r",
    "_Balloc",    "_Bfree",      "__d2b",        "__b2d",        "__mdiff", "__multiply",
    "__pow5mult", "_vfprintf_r", "_svfprintf_r", "_printf_float"};

std::filesystem::path elf_of(const char* image) {
    return std::filesystem::path(MITPAR_M68K_BUILD_DIR) / "firmware" /
           (std::string(image) + ".elf");
}

TEST(ImageSymbols, NoImageLinksTheHeapHungryNumberConversions) {
    for (const char* image : kImages) {
        const std::filesystem::path path = elf_of(image);
        ASSERT_TRUE(std::filesystem::exists(path))
            << path << " is missing: cross-build the images first (./mitpar firmware)";
        const elf::SymbolTable symbols = elf::SymbolTable::read(path.string());
        ASSERT_TRUE(symbols.find("board_start").has_value())
            << path << ": no board_start, so not an image's symbol table";
        for (const char* symbol : kHeapHungry) {
            EXPECT_FALSE(symbols.find(symbol).has_value()) << image << " links " << symbol;
        }
    }
}

}  // namespace
}  // namespace mitpar::firmware
