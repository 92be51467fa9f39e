#include "host_sim/emulated/mc68881_timing.hpp"

namespace mitpar::emulated::mc68881 {

using mc68020::EaKind;

Row conversion_in(Format format) {
    switch (format) {
        case Format::kExtended:
            return {{0, 0, 0}, Provenance::kEstimated};
        case Format::kByte:
        case Format::kWord:
        case Format::kLong:
            return {{10, 10, 10}, Provenance::kEstimated};
        case Format::kSingle:
        case Format::kDouble:
            return {{4, 4, 4}, Provenance::kEstimated};
        case Format::kPacked:
            return {{700, 700, 700}, Provenance::kEstimated};
    }
    return {{0, 0, 0}, Provenance::kEstimated};
}

namespace {

Row scaled(const Row& row, std::uint32_t times) {
    return {{row.cycles.best * times, row.cycles.cache * times, row.cycles.worst * times},
            row.provenance};
}

// The MPU's part in reaching the operand and handing it over. A memory operand: the
// address calculation (its fea row less the (An) row, which is the operand read) and, per
// long word, a read and an operand-register write (the transfer). A data register or an
// immediate: no memory read, one operand-register write per long word, and for an
// immediate the prefetch of its extension words (its fea row, per long word).
Row reach_and_hand_over(Format format, EaKind kind) {
    const std::uint32_t words = long_words(format);
    const Row write_only = scaled(Row{{3, 3, 3}, Provenance::kEstimated}, words);
    if (kind == EaKind::kNone || mc68020::is_register(kind)) {
        return write_only;
    }
    if (mc68020::is_immediate(kind)) {
        const Row fetch = mc68020::fetch_effective_address(kind);
        return (kind == EaKind::kImmediate ? fetch : scaled(fetch, words)) + write_only;
    }
    const Row fea = mc68020::fetch_effective_address(kind);
    const Cycles read = mc68020::fetch_effective_address(EaKind::kIndirect).cycles;
    const Row address{
        {fea.cycles.best - read.best, fea.cycles.cache - read.cache, fea.cycles.worst - read.worst},
        fea.provenance};
    const std::uint32_t clocks = words * kTransferClocksPerLongWord;
    return address + Row{{clocks, clocks, clocks}, Provenance::kEstimated};
}

}  // namespace

Row with_external_source(const Row& operation, Format format, EaKind source) {
    return operation + reach_and_hand_over(format, source) + conversion_in(format);
}

Row move_out(Format format, EaKind destination) {
    return op::kMoveOut + conversion_in(format) + reach_and_hand_over(format, destination);
}

}  // namespace mitpar::emulated::mc68881
