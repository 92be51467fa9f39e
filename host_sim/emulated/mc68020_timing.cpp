#include "host_sim/emulated/mc68020_timing.hpp"

namespace mitpar::emulated::mc68020 {
namespace {

constexpr Row kImmediateWordFetch{{0, 2, 3}};  // the fea row of #<data>.W
constexpr Row kImmediateLongFetch{{1, 4, 5}};  // the fiea row #<data>.L,Dn

}  // namespace

// The manual's fea table. The full-format rows are the manual's fiea rows
// "#<data>.W,(B)" 4/9/12, "#<data>.W,(d16,B)" 6/11/15 and "#<data>.W,(d32,B)" 10/15/19
// less the #<data>.W fetch 0/2/3, the relation that holds between the two tables' brief
// index rows (fiea 4/9/11, fea 4/7/8).
Row fetch_effective_address(EaKind kind) {
    switch (kind) {
        case EaKind::kNone:
        case EaKind::kDataRegister:
        case EaKind::kAddressRegister:
            return {{0, 0, 0}};
        case EaKind::kIndirect:
            return {{3, 4, 4}};
        case EaKind::kPostIncrement:
            return {{4, 4, 4}};
        case EaKind::kPreDecrement:
            return {{3, 5, 5}};
        case EaKind::kDisplacement:
            return {{3, 5, 6}};
        case EaKind::kBriefIndex:
            return {{4, 7, 8}};
        case EaKind::kAbsoluteShort:
            return {{3, 4, 6}};
        case EaKind::kAbsoluteLong:
            return {{3, 4, 7}};
        case EaKind::kImmediate:
            return kImmediateWordFetch;
        case EaKind::kImmediateLong:
            return {{0, 4, 5}};
        case EaKind::kFullNoDisplacement:
            return {{4, 7, 9}, Provenance::kComposed};
        case EaKind::kFullWordDisplacement:
            return {{6, 9, 12}, Provenance::kComposed};
        case EaKind::kFullLongDisplacement:
            return {{10, 13, 16}, Provenance::kComposed};
        case EaKind::kMemoryIndirect:
            // The (d16,B) row plus the indirect long read as an (An) fetch; the outer
            // displacement's prefetch is not counted apart.
            return {{9, 13, 16}, Provenance::kEstimated};
    }
    return {{0, 0, 0}};
}

// The manual's fiea rows for a register destination ("#<data>.W,Dn" 0/2/3,
// "#<data>.L,Dn" 1/4/5); for a memory destination the destination's fea plus the
// immediate's fetch, the relation the two tables' brief-index and full-format rows keep.
Row fetch_immediate_effective_address(EaKind destination, bool long_immediate) {
    const Row immediate = long_immediate ? kImmediateLongFetch : kImmediateWordFetch;
    if (!is_memory(destination)) {
        return immediate;
    }
    const Row sum = fetch_effective_address(destination) + immediate;
    return {sum.cycles, weakest(sum.provenance, Provenance::kComposed)};
}

namespace {

// The MOVE table's destination columns for a register source.
Row move_from_register(EaKind destination) {
    switch (destination) {
        case EaKind::kDataRegister:
        case EaKind::kAddressRegister:
            return {{0, 2, 3}};
        case EaKind::kIndirect:
            return {{3, 4, 5}};
        case EaKind::kPostIncrement:
            return {{4, 4, 5}};
        case EaKind::kPreDecrement:
            return {{3, 5, 6}};
        case EaKind::kDisplacement:
            return {{3, 5, 7}};
        case EaKind::kBriefIndex:
            return {{4, 7, 9}};
        case EaKind::kAbsoluteShort:
            return {{3, 4, 7}};
        case EaKind::kAbsoluteLong:
            return {{5, 6, 9}};
        default:
            // A full-format destination: the brief-index column exceeds the brief fea
            // by 0/0/1 (4/7/9 against 4/7/8); the same over the full format's fea.
            return {fetch_effective_address(destination).cycles + Cycles{0, 0, 1},
                    Provenance::kEstimated};
    }
}

// The MOVE table's rows for the memory sources it has, by destination group.
struct MemorySourceRow {
    Row to_register, to_indirect, to_displacement, to_brief_index;
};

bool memory_source_row(EaKind source, MemorySourceRow& row) {
    switch (source) {
        case EaKind::kIndirect:
            row = {{{3, 6, 7}}, {{6, 7, 9}}, {{6, 7, 11}}, {{8, 9, 11}}};
            return true;
        case EaKind::kDisplacement:
            row = {{{3, 7, 9}}, {{6, 8, 11}}, {{6, 8, 13}}, {{8, 10, 13}}};
            return true;
        case EaKind::kBriefIndex:
            row = {{{4, 9, 11}}, {{7, 10, 13}}, {{7, 10, 15}}, {{9, 12, 15}}};
            return true;
        default:
            return false;
    }
}

}  // namespace

Row move(EaKind source, EaKind destination) {
    if (is_register(source)) {
        return move_from_register(destination);
    }
    MemorySourceRow row;
    if (memory_source_row(source, row)) {
        switch (destination) {
            case EaKind::kDataRegister:
            case EaKind::kAddressRegister:
                return row.to_register;
            case EaKind::kIndirect:
            case EaKind::kPostIncrement:
            case EaKind::kPreDecrement:
                return row.to_indirect;
            case EaKind::kDisplacement:
                return row.to_displacement;
            case EaKind::kBriefIndex:
                return row.to_brief_index;
            default:
                break;
        }
    }
    const Row sum = fetch_effective_address(source) + move_from_register(destination);
    return {sum.cycles, weakest(sum.provenance, Provenance::kComposed)};
}

}  // namespace mitpar::emulated::mc68020
