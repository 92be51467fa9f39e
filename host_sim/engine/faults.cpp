#include "host_sim/engine/faults.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

#include "host_sim/engine/cage_model.hpp"
#include "host_sim/engine/trace.hpp"

namespace mitpar::engine {

namespace {
constexpr unsigned kNoBoard = hal::kBoardCount;
}

const char* to_string(FaultKind kind) {
    switch (kind) {
        case FaultKind::kDropDoorbells:
            return "drop doorbells";
        case FaultKind::kDropDoorbellsRandomly:
            return "drop doorbells randomly";
        case FaultKind::kRestoreDoorbells:
            return "restore doorbells";
        case FaultKind::kCorruptNextWrite:
            return "corrupt next write";
        case FaultKind::kStallImage:
            return "stall image";
        case FaultKind::kResumeImage:
            return "resume image";
        case FaultKind::kFreezeEncoder:
            return "freeze encoder";
        case FaultKind::kThawEncoder:
            return "thaw encoder";
        case FaultKind::kSaturateJr3:
            return "saturate JR3";
        case FaultKind::kClearJr3Saturation:
            return "clear JR3 saturation";
        case FaultKind::kDisconnectJr3:
            return "disconnect JR3";
        case FaultKind::kReconnectJr3:
            return "reconnect JR3";
        case FaultKind::kJamPeg:
            return "jam the peg";
    }
    return "?";
}

FaultInjector::FaultInjector(std::uint64_t seed) : rng_(seed), seed_(seed) {}

void FaultInjector::schedule(const Fault& fault) {
    const auto later =
        std::upper_bound(faults_.begin() + static_cast<std::ptrdiff_t>(next_), faults_.end(),
                         fault.at, [](SimTime at, const Fault& f) { return at < f.at; });
    faults_.insert(later, fault);
    update_next_at();
}

void FaultInjector::drop_doorbells(SimTime at, hal::BoardId board, std::uint64_t rings) {
    schedule({.at = at,
              .kind = FaultKind::kDropDoorbells,
              .target = hal::index_of(board),
              .count = rings});
}
void FaultInjector::drop_doorbells_randomly(SimTime at, hal::BoardId board, double probability) {
    if (!(probability >= 0.0 && probability <= 1.0)) {
        throw std::invalid_argument("faults: doorbell drop probability " +
                                    std::to_string(probability) + " is not in [0, 1]");
    }
    schedule({.at = at,
              .kind = FaultKind::kDropDoorbellsRandomly,
              .target = hal::index_of(board),
              .probability = probability});
}
void FaultInjector::restore_doorbells(SimTime at, hal::BoardId board) {
    schedule({.at = at, .kind = FaultKind::kRestoreDoorbells, .target = hal::index_of(board)});
}
void FaultInjector::corrupt_next_write(SimTime at, hal::SharedWindow window, std::size_t first_word,
                                       std::size_t words) {
    if (words == 0 || !window.contains(first_word, words)) {
        throw std::out_of_range("faults: corruption range " + std::to_string(first_word) + "+" +
                                std::to_string(words) + " is outside a window of " +
                                std::to_string(window.word_count) + " words");
    }
    schedule({.at = at,
              .kind = FaultKind::kCorruptNextWrite,
              .target = kNoBoard,
              .window = window,
              .first_word = first_word,
              .words = words});
}
void FaultInjector::stall_image(SimTime at, hal::BoardId board) {
    schedule({.at = at, .kind = FaultKind::kStallImage, .target = hal::index_of(board)});
}
void FaultInjector::resume_image(SimTime at, hal::BoardId board) {
    schedule({.at = at, .kind = FaultKind::kResumeImage, .target = hal::index_of(board)});
}
void FaultInjector::freeze_encoder(SimTime at, unsigned axis) {
    if (axis >= hal::kAxisCount) {
        throw std::out_of_range("faults: no axis " + std::to_string(axis));
    }
    schedule({.at = at, .kind = FaultKind::kFreezeEncoder, .target = axis});
}
void FaultInjector::thaw_encoder(SimTime at, unsigned axis) {
    if (axis >= hal::kAxisCount) {
        throw std::out_of_range("faults: no axis " + std::to_string(axis));
    }
    schedule({.at = at, .kind = FaultKind::kThawEncoder, .target = axis});
}
void FaultInjector::saturate_jr3(SimTime at, unsigned channel) {
    if (channel >= 6) {
        throw std::out_of_range("faults: no JR3 channel " + std::to_string(channel));
    }
    schedule({.at = at, .kind = FaultKind::kSaturateJr3, .target = channel});
}
void FaultInjector::clear_jr3_saturation(SimTime at) {
    schedule({.at = at, .kind = FaultKind::kClearJr3Saturation});
}
void FaultInjector::disconnect_jr3(SimTime at) {
    schedule({.at = at, .kind = FaultKind::kDisconnectJr3});
}
void FaultInjector::reconnect_jr3(SimTime at) {
    schedule({.at = at, .kind = FaultKind::kReconnectJr3});
}
void FaultInjector::jam_peg(SimTime at, std::uint32_t holes, bool even_at_rest) {
    schedule(
        {.at = at, .kind = FaultKind::kJamPeg, .target = even_at_rest ? 1u : 0u, .count = holes});
}

void FaultInjector::apply_due(SimTime now, CageModel& cage, bool (&stalled)[hal::kBoardCount],
                              Trace& trace) {
    while (next_ < faults_.size() && faults_[next_].at <= now) {
        const Fault f = faults_[next_++];
        const auto board = static_cast<hal::BoardId>(f.target);
        switch (f.kind) {
            case FaultKind::kDropDoorbells:
                cage.doorbell_gate(board).drop_next(f.count);
                break;
            case FaultKind::kDropDoorbellsRandomly:
                cage.doorbell_gate(board).drop_with_probability(
                    f.probability, plant::derive_seed(seed_, ++streams_));
                break;
            case FaultKind::kRestoreDoorbells:
                cage.doorbell_gate(board).reopen();
                break;
            case FaultKind::kCorruptNextWrite:
                arm(f);
                break;
            case FaultKind::kStallImage:
            case FaultKind::kResumeImage:
                stalled[f.target] = f.kind == FaultKind::kStallImage;
                break;
            case FaultKind::kFreezeEncoder:
            case FaultKind::kThawEncoder:
                cage.freeze_encoder(f.target, f.kind == FaultKind::kFreezeEncoder);
                break;
            case FaultKind::kSaturateJr3:
                jr3_saturation_ = static_cast<std::uint8_t>(jr3_saturation_ | (1U << f.target));
                cage.set_jr3_saturation(jr3_saturation_);
                break;
            case FaultKind::kClearJr3Saturation:
                jr3_saturation_ = 0;
                cage.set_jr3_saturation(0);
                break;
            case FaultKind::kDisconnectJr3:
            case FaultKind::kReconnectJr3:
                cage.set_jr3_connected(f.kind == FaultKind::kReconnectJr3);
                break;
            case FaultKind::kJamPeg:
                cage.jam_peg(static_cast<std::uint32_t>(f.count), f.target != 0);
                break;
        }
        trace.add(now, TraceKind::kFault, f.target, static_cast<std::uint64_t>(f.kind));
    }
    update_next_at();
}

void FaultInjector::arm(const Fault& f) {
    Watcher w{f.window, f.first_word, {}, f.target};
    w.before.resize(f.words);
    for (std::size_t i = 0; i < f.words; ++i) {
        w.before[i] = f.window.load(f.first_word + i);
    }
    watchers_.push_back(std::move(w));
}

void FaultInjector::check_watchers(SimTime now, Trace& trace) {
    for (auto it = watchers_.begin(); it != watchers_.end();) {
        std::size_t changed = it->before.size();
        for (std::size_t i = 0; i < it->before.size(); ++i) {
            if (it->window.load(it->first_word + i) != it->before[i]) {
                changed = i;
                break;
            }
        }
        if (changed == it->before.size()) {
            ++it;
            continue;
        }
        const std::size_t word = it->first_word + changed;
        const auto bit = static_cast<unsigned>(rng_.next_u64() % 32);
        it->window.store(word, it->window.load(word) ^ (1U << bit));
        corruptions_.push_back({now, word, bit});
        trace.add(now, TraceKind::kCorruption, it->board, std::uint64_t{word} << 8 | bit);
        it = watchers_.erase(it);
    }
}

}  // namespace mitpar::engine
