#include "host_sim/engine/scheduler.hpp"

#include <algorithm>
#include <bit>
#include <cstdio>
#include <stdexcept>

namespace mitpar::engine {

using hal::BoardId;

namespace {

constexpr std::size_t kRouteCount =
    sizeof board::cage::kIrqRoutes / sizeof board::cage::kIrqRoutes[0];

std::string milliseconds(SimTime t) {
    char text[32];
    std::snprintf(text, sizeof text, "%.3f ms", static_cast<double>(t) / kMillisecond);
    return text;
}

}  // namespace

const char* to_string(StopReason reason) {
    switch (reason) {
        case StopReason::kTimeLimit:
            return "time limit";
        case StopReason::kCondition:
            return "condition met";
        case StopReason::kStalled:
            return "image stalled";
        case StopReason::kInterruptStorm:
            return "interrupt storm";
        case StopReason::kStartFailed:
            return "image start failed";
    }
    return "?";
}

Scheduler::Scheduler(CageModel& cage, const SchedulerConfig& config)
    : cage_(cage), config_(config), faults_(plant::derive_seed(cage.seed(), 0xFA017)) {
    if (config_.plant_dt == 0 || config_.watchdog_check == 0 || config_.background_passes == 0) {
        throw std::invalid_argument(
            "scheduler: plant_dt, watchdog_check and background_passes "
            "must be positive");
    }
    for (const SimTime period : config_.background_period) {
        if (period == 0) {
            throw std::invalid_argument("scheduler: a background_period is zero");
        }
    }
    trace_.keep_events(config_.keep_trace_events);
}

void Scheduler::attach(BoardId board, ImageRunner& image) {
    if (started_) {
        throw std::logic_error("scheduler: attach before the first run");
    }
    Slot& slot = slots_[hal::index_of(board)];
    if (slot.image != nullptr) {
        throw std::logic_error(std::string("scheduler: the ") + hal::to_string(board) +
                               " board already runs an image");
    }
    slot.image = &image;
}

bool Scheduler::start_images(RunResult& result) {
    started_ = true;
    const SimTime t = cage_.now();
    next_plant_ = t + config_.plant_dt;
    next_watchdog_ = t + config_.watchdog_check;
    for (unsigned b = 0; b < hal::kBoardCount; ++b) {
        Slot& slot = slots_[b];
        if (slot.image == nullptr) {
            continue;
        }
        const hal::Status status = slot.image->start();
        trace_.add(t, TraceKind::kStart, b, static_cast<std::uint64_t>(status));
        if (status != hal::Status::kOk) {
            result = {StopReason::kStartFailed, t, static_cast<BoardId>(b),
                      std::string("image '") + slot.image->name() + "' on the " +
                          hal::to_string(static_cast<BoardId>(b)) +
                          " board failed to start: " + hal::to_string(status)};
            return false;
        }
        slot.next_background = t;
        slot.last_progress = slot.image->progress();
        slot.last_change = t;
    }
    update_next_own();
    return true;
}

void Scheduler::update_next_own() {
    next_own_ = std::min(next_plant_, next_watchdog_);
    for (const Slot& slot : slots_) {
        if (slot.image != nullptr) {
            next_own_ = std::min(next_own_, slot.next_background);
        }
    }
}

SimTime Scheduler::next_event() const {
    SimTime next = std::min(next_own_, cage_.next_device_event());
    const SimTime fault = faults_.next_time();
    if (fault != kNever) {
        next = std::min(next, std::max(fault, cage_.now()));
    }
    return next;
}

RunResult Scheduler::run_until(SimTime limit, StopCondition condition, void* context) {
    RunResult result;
    if (!started_ && !start_images(result)) {
        return result;
    }
    stop_ = false;
    for (;;) {
        const SimTime t = next_event();
        if (t > limit) {
            cage_.advance_to(std::max(limit, cage_.now()));
            return {StopReason::kTimeLimit, cage_.now(), BoardId::kServo, {}};
        }
        run_instant(t);
        if (stop_) {
            return stop_result_;
        }
        if (condition != nullptr && condition(context)) {
            return {StopReason::kCondition, t, BoardId::kServo, {}};
        }
    }
}

void Scheduler::run_instant(SimTime t) {
    cage_.advance_to(t);
    if (faults_.next_time() <= t) {
        faults_.apply_due(t, cage_, stalled_, trace_);
        update_stalled_routes();
    }
    // Most instants are only a device's (a JR3 word, a tick): interrupts and nothing else.
    if (t != next_own_) {
        deliver_interrupts();
        return;
    }
    run_own_instant(t);
    update_next_own();
}

void Scheduler::run_own_instant(SimTime t) {
    if (next_plant_ == t) {
        trace_.add(t, TraceKind::kPlantStep, 0, cage_.step_plant(config_.plant_dt));
        next_plant_ += config_.plant_dt;
    }
    if (!deliver_interrupts()) {
        return;
    }
    for (unsigned b = 0; b < hal::kBoardCount; ++b) {
        Slot& slot = slots_[b];
        if (slot.image == nullptr || slot.next_background > t) {
            continue;
        }
        // A stalled board's slot keeps its place in time, so it resumes on its period.
        while (slot.next_background <= t) {
            slot.next_background += config_.background_period[b];
        }
        if (stalled_[b]) {
            continue;
        }
        for (unsigned pass = 0; pass < config_.background_passes; ++pass) {
            slot.image->run_background_once();
            faults_.after_image_code(t, trace_);
            trace_.add(t, TraceKind::kBackground, b, slot.image->progress());
            if (!deliver_interrupts()) {
                return;
            }
        }
    }
    if (next_watchdog_ == t) {
        check_watchdog(t);
        next_watchdog_ += config_.watchdog_check;
    }
}

void Scheduler::update_stalled_routes() {
    stalled_routes_ = 0;
    for (std::size_t r = 0; r < kRouteCount; ++r) {
        if (stalled_[hal::index_of(board::cage::kIrqRoutes[r].board)]) {
            stalled_routes_ |= std::uint32_t{1} << r;
        }
    }
}

bool Scheduler::deliver_interrupts() {
    static_assert(kRouteCount <= 32, "the route mask is 32 bits");
    unsigned delivered = 0;
    for (;;) {
        // Rescanned after every handler: it may have raised a higher request.
        const std::uint32_t routes = cage_.deliverable_routes() & ~stalled_routes_;
        if (routes == 0) {
            return true;
        }
        const auto r = static_cast<std::size_t>(std::countr_zero(routes));
        const board::cage::IrqRoute& route = board::cage::kIrqRoutes[r];
        const unsigned b = hal::index_of(route.board);
        if (++delivered > config_.max_interrupts_per_instant) {
            stop_ = true;
            stop_result_ = {StopReason::kInterruptStorm, cage_.now(), route.board,
                            std::string("interrupt storm on the ") + hal::to_string(route.board) +
                                " board: its level " + std::to_string(route.level) +
                                " request stays up after its handler at " +
                                milliseconds(cage_.now()) + " sim time"};
            return false;
        }
        cage_.service(route);
        ++interrupts_;
        faults_.after_image_code(cage_.now(), trace_);
        trace_.add(cage_.now(), TraceKind::kInterrupt, b, r);
    }
}

void Scheduler::check_watchdog(SimTime t) {
    std::string stalled;
    for (unsigned b = 0; b < hal::kBoardCount; ++b) {
        Slot& slot = slots_[b];
        if (slot.image == nullptr) {
            continue;
        }
        const std::uint64_t progress = slot.image->progress();
        if (progress != slot.last_progress) {
            slot.last_progress = progress;
            slot.last_change = t;
            continue;
        }
        if (t - slot.last_change < config_.watchdog_timeout) {
            continue;
        }
        if (stalled.empty()) {
            stop_result_ = {StopReason::kStalled, t, static_cast<BoardId>(b), {}};
        } else {
            stalled += "; ";
        }
        stalled += std::string("image '") + slot.image->name() + "' on the " +
                   hal::to_string(static_cast<BoardId>(b)) + " board made no progress for " +
                   milliseconds(t - slot.last_change) + " (last at " +
                   milliseconds(slot.last_change) + ")";
    }
    if (!stalled.empty()) {
        stop_ = true;
        stop_result_.message = "watchdog at " + milliseconds(t) + " sim time: " + stalled;
    }
}

}  // namespace mitpar::engine
