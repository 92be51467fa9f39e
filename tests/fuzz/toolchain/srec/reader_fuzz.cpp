// The S-record reader on any text: read_records and build_image either accept it or throw
// SrecError (anything else escaping is a finding), and every record they accept formats
// back to a line that reads as the same record.
#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>

#include "tests/fuzz/fuzz_check.hpp"
#include "toolchain/srec/reader.hpp"
#include "toolchain/srec/srec_error.hpp"

namespace srec = mitpar::srec;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::istringstream text(std::string(reinterpret_cast<const char*>(data), size));
    srec::SrecFile file;
    try {
        file = srec::read_records(text, "fuzz.srec");
    } catch (const srec::SrecError&) {
        return 0;
    }
    for (const srec::NumberedRecord& numbered : file.records) {
        const std::string line = srec::format_record(numbered.record);
        MITPAR_FUZZ_CHECK(srec::parse_record(line, "formatted", 1) == numbered.record);
    }
    // A board's 1 MB RAM above its monitor, as mitpar-load checks an image against it.
    const srec::ReadOptions in_ram{srec::MemoryWindow{0x10000, 0xF0000}, true};
    for (const srec::ReadOptions& options : {srec::ReadOptions{}, in_ram}) {
        try {
            const srec::Image image = srec::build_image(file, options);
            MITPAR_FUZZ_CHECK(image.empty() || image.lowest_address() < image.end_address());
        } catch (const srec::SrecError&) {
        }
    }
    return 0;
}
