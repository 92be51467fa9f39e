// Any words on the memory board where the learner keeps its table's two copies, read at
// boot. The first byte seals copy A (bit 0) and copy B (bit 1) with good magic and CRCs
// over whatever body and length the input gives, so the reader gets past them to the
// binary table inside. load() takes a table or leaves it empty; a table it took saves and
// loads back the same.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "firmware/learner/table_store.hpp"
#include "firmware/learner/word_store.hpp"
#include "learner/crc32.hpp"
#include "learner/state_table.hpp"
#include "tests/fuzz/fuzz_check.hpp"
#include "tests/fuzz/table_text.hpp"

namespace fl = mitpar::firmware::learner;
namespace lrn = mitpar::learner;
namespace hal = mitpar::hal;

namespace {

constexpr std::size_t kStates = 64;

std::uint32_t bytes_crc(const std::uint32_t* words, std::size_t count, std::size_t length) {
    std::vector<std::uint8_t> bytes(4 * count);
    for (std::size_t i = 0; i < bytes.size(); ++i)
        bytes[i] = static_cast<std::uint8_t>(words[i / 4] >> (24 - 8 * (i % 4)));
    return lrn::crc32(bytes.data(), length);
}

// Magic, a length within the copy and both CRCs, over what the input left there.
void seal(std::vector<std::uint32_t>& memory, std::size_t base, std::size_t copy_words) {
    const std::size_t body_words = copy_words - fl::kTableCopyHeaderWords;
    const std::uint32_t length = memory[base + 2] % static_cast<std::uint32_t>(4 * body_words + 1);
    const std::uint32_t body_crc =
        bytes_crc(&memory[base + fl::kTableCopyHeaderWords], body_words, length);
    memory[base + 0] = fl::kTableCopyMagic;
    memory[base + 1] |= 1;  // a generation, never 0
    memory[base + 2] = length;
    memory[base + 3] = body_crc;
    memory[base + 4] = bytes_crc(&memory[base], 4, 16);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0)
        return 0;
    std::vector<std::uint32_t> memory(fl::table_store_words(kStates), 0);
    const std::size_t copy_words = memory.size() / 2;
    const std::size_t taken = std::min(size - 1, 4 * memory.size());
    for (std::size_t i = 0; i < taken; ++i)
        memory[i / 4] |= static_cast<std::uint32_t>(data[1 + i]) << (24 - 8 * (i % 4));
    if ((data[0] & 1) != 0)
        seal(memory, 0, copy_words);
    if ((data[0] & 2) != 0)
        seal(memory, copy_words, copy_words);

    fl::SharedWindowStore words(hal::SharedWindow{memory.data(), memory.size()});
    std::vector<std::uint8_t> scratch(fl::table_binary_capacity(kStates));
    fl::TableStore store(words, scratch);
    lrn::FixedStateTable<kStates> table;
    if (store.load(table) != hal::Status::kOk) {
        MITPAR_FUZZ_CHECK(table.size() == 0);
        return 0;
    }
    MITPAR_FUZZ_CHECK(store.generation() != 0);
    MITPAR_FUZZ_CHECK(store.save(table) == hal::Status::kOk);
    fl::TableStore reboot(words, scratch);
    lrn::FixedStateTable<kStates> again;
    MITPAR_FUZZ_CHECK(reboot.load(again) == hal::Status::kOk);
    MITPAR_FUZZ_CHECK(mitpar::fuzz::table_text(again) == mitpar::fuzz::table_text(table));
    return 0;
}
