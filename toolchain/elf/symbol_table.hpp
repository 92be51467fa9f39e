// The symbol table of a 32-bit big-endian ELF file, as m68k-elf's linker writes an
// image's .elf: each defined symbol's name and value (for code and data, its address), so
// that a host tool can find a function of the image it runs from the S-records.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <string_view>

namespace mitpar::elf {

// What was wrong with the file, naming it (and the section or symbol).
class ElfError : public std::runtime_error {
  public:
    using std::runtime_error::runtime_error;
};

class SymbolTable {
  public:
    // Throws ElfError naming the file: unreadable, not a 32-bit big-endian ELF file, cut
    // short, or without a symbol table.
    static SymbolTable read(const std::string& path);
    // The same from the file's bytes; `name` is what errors call the file.
    static SymbolTable parse(std::span<const std::uint8_t> bytes, const std::string& name);

    // A global symbol wins over a local one of the same name (a static in some file).
    std::optional<std::uint32_t> find(std::string_view symbol) const;
    // Throws ElfError naming the symbol and the file when it is not there.
    std::uint32_t address_of(std::string_view symbol) const;
    std::size_t size() const { return symbols_.size(); }

  private:
    struct Symbol {
        std::uint32_t value = 0;
        bool global = false;
    };

    std::string name_;
    std::map<std::string, Symbol, std::less<>> symbols_;
};

}  // namespace mitpar::elf
