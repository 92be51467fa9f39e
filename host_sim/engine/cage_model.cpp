#include "host_sim/engine/cage_model.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <iterator>
#include <stdexcept>
#include <string>
#include <utility>

#include "board/cage/force_io_drivers.hpp"
#include "board/cage/servo_drivers.hpp"
#include "board/common/indexed_array.hpp"
#include "host_sim/devices/window_bus.hpp"
#include "host_sim/engine/jr3_words.hpp"

namespace mitpar::engine {

namespace cage = board::cage;
namespace iv = board::iv3201a;
namespace mvme = board::mvme340;
using hal::BoardId;

namespace {

using hal::kBoards;

void check(const board::cage::InitResult& result, BoardId board) {
    if (!result.ok()) {
        throw std::runtime_error(std::string("cage: ") + result.failed + " on the " +
                                 hal::to_string(board) +
                                 " board failed to initialise: " + hal::to_string(result.status));
    }
}

std::uint64_t mix(std::uint64_t hash, std::uint64_t value) {
    return (hash ^ value) * 0x100000001B3ULL;
}

}  // namespace

// The drivers the images use every tick or pass reach their own device through a
// WindowBus (one compare, no lookup); the full bus answers everything else they touch.
using DuartBus = devices::WindowBus<devices::Mc68681Model>;
using PitBus = devices::WindowBus<devices::Mc68230Model>;
using WhedcoBus = devices::WindowBus<devices::WhedcoEncoderModel>;
using Dt1406Bus = devices::WindowBus<devices::Dt1406Model>;
using Dt1401Bus = devices::WindowBus<devices::Dt1401Model>;

struct CageModel::Processor {
    explicit Processor(const SimTime& now) : clock(now) {}

    CpuBus bus;
    devices::Mc68681Model duart;
    devices::Iv3201aMailboxModel mailbox;
    DoorbellGate gate{mailbox.vme()};
    RamModel dpram{iv::kDpramWindowSize};
    SimClock clock;
    SimInterruptControl interrupts;
    iv::LocationMonitorMailbox<CpuBus> mailbox_driver{bus, cage::mailbox_config()};
    DuartBus console_bus{bus, iv::kDuartBase, iv::kDuartWindowSize, duart};  // polled
    iv::DuartConsole<DuartBus> console_driver{console_bus, iv::kDuartBase};
};

// The servo driver set (board/cage/servo_drivers.hpp) on the models: each driver on its
// own device's window, the system controller on the whole bus.
struct CageModel::ServoBoard {
    struct Buses {
        Buses(CpuBus& bus, CageModel& models)
            : tick_bus(bus, cage::kServoTickConfig.base, mvme::kWindowSize,
                       models.pits_[cage::kServoTickPit]),
              card_buses(board::make_indexed_array<board::whedco::kCards>([&](unsigned card) {
                  return WhedcoBus(bus, cage::encoder_card_config(card).base,
                                   board::whedco::kWindowSize, models.whedco_[card]);
              })),
              dt1406_bus(bus, cage::kDt1406Config.base, board::dt1406::kWindowSize, models.dt1406_),
              dt1401_bus(bus, cage::kDt1401Config.base, board::dt1401::kWindowSize, models.dt1401_),
              full(bus) {}

        PitBus& tick() { return tick_bus; }
        WhedcoBus& encoder_card(unsigned card) { return card_buses[card]; }
        Dt1406Bus& dt1406() { return dt1406_bus; }
        Dt1401Bus& dt1401() { return dt1401_bus; }
        CpuBus& vme() { return full; }
        bool maps_the_same() const {
            return tick_bus.maps_the_same() &&
                   std::all_of(card_buses.begin(), card_buses.end(),
                               [](const WhedcoBus& b) { return b.maps_the_same(); }) &&
                   dt1406_bus.maps_the_same() && dt1401_bus.maps_the_same();
        }

        PitBus tick_bus;
        std::array<WhedcoBus, board::whedco::kCards> card_buses;
        Dt1406Bus dt1406_bus;
        Dt1401Bus dt1401_bus;
        CpuBus& full;
    };

    ServoBoard(CpuBus& bus, CageModel& models) : buses(bus, models), drivers(buses) {}

    Buses buses;
    cage::ServoDrivers<Buses> drivers;
};

// The force/IO driver set (board/cage/force_io_drivers.hpp) on the models' windows.
struct CageModel::ForceIoBoard {
    struct Buses {
        Buses(CpuBus& bus, CageModel& models)
            : tick_bus(bus, cage::kForceIoTickConfig.base, mvme::kWindowSize,
                       models.pits_[cage::kForceIoTickPit]),
              jr3_bus(bus, cage::kJr3PortConfig.base, mvme::kWindowSize,
                      models.pits_[cage::kJr3PortPit]),
              dt1401_bus(bus, cage::kForceIoDigitalConfig.base, board::dt1401::kWindowSize,
                         models.dt1401_) {}

        PitBus& tick() { return tick_bus; }
        PitBus& jr3_port() { return jr3_bus; }
        Dt1401Bus& dt1401() { return dt1401_bus; }
        bool maps_the_same() const {
            return tick_bus.maps_the_same() && jr3_bus.maps_the_same() &&
                   dt1401_bus.maps_the_same();
        }

        PitBus tick_bus;
        PitBus jr3_bus;
        Dt1401Bus dt1401_bus;
    };

    ForceIoBoard(CpuBus& bus, CageModel& models) : buses(bus, models), drivers(buses) {}

    Buses buses;
    cage::ForceIoDrivers<Buses> drivers;
};

namespace {

template <typename P>
std::array<std::unique_ptr<P>, hal::kBoardCount> make_processors(const SimTime& now) {
    return {std::make_unique<P>(now), std::make_unique<P>(now), std::make_unique<P>(now)};
}

}  // namespace

CageModel::CageModel(const plant::PlantConfig& plant_config, std::uint64_t seed)
    : seed_(seed),
      cpus_(make_processors<Processor>(now_)),
      servo_board_(std::make_unique<ServoBoard>(cpu(BoardId::kServo).bus, *this)),
      force_io_board_(std::make_unique<ForceIoBoard>(cpu(BoardId::kForceIo).bus, *this)),
      plant_(plant_config, seed),
      servo_(servo_board_->drivers.platform(processor_platform(BoardId::kServo))),
      force_io_(force_io_board_->drivers.platform(processor_platform(BoardId::kForceIo))),
      learner_{processor_platform(BoardId::kLearner)} {
    for (const BoardId board : kBoards) {
        map_cage(cpu(board));
    }
    pits_[cage::kJr3PortPit].set_word_interval(kJr3WordIntervalClocks);
    connect_irq_lines();
    init_drivers();
}

void CageModel::connect_irq_lines() {
    for (unsigned r = 0; r < std::size(cage::kIrqRoutes); ++r) {
        const cage::IrqRoute& route = cage::kIrqRoutes[r];
        switch (route.source) {
            case cage::IrqSource::kServoTick:
                pits_[cage::kServoTickPit].connect_timer_irq(irq_requests_, r);
                break;
            case cage::IrqSource::kForceIoTick:
                pits_[cage::kForceIoTickPit].connect_timer_irq(irq_requests_, r);
                break;
            case cage::IrqSource::kJr3Port:
                pits_[cage::kJr3PortPit].connect_port_irq(irq_requests_, r);
                break;
            case cage::IrqSource::kMailbox:
                cpu(route.board).mailbox.connect_irq(irq_requests_, r);
                break;
        }
    }
}

CageModel::~CageModel() = default;

hal::ProcessorPlatform CageModel::processor_platform(BoardId board) {
    Processor& p = cpu(board);
    return {p.clock,
            p.interrupts,
            p.mailbox_driver,
            p.console_driver,
            p.dpram.window(),
            {cpu(BoardId::kServo).dpram.window(), cpu(BoardId::kForceIo).dpram.window(),
             cpu(BoardId::kLearner).dpram.window()},
            memory_board_.window()};
}

// Hot devices first: the bus searches its windows in map order.
void CageModel::map_cage(Processor& p) {
    for (unsigned i = 0; i < mvme::kPits; ++i) {
        p.bus.map(cage::pit_base(i), mvme::kWindowSize, pits_[i]);
    }
    for (unsigned i = 0; i < board::whedco::kCards; ++i) {
        p.bus.map(cage::encoder_card_config(i).base, board::whedco::kWindowSize, whedco_[i]);
    }
    p.bus.map(cage::kDt1406Config.base, board::dt1406::kWindowSize, dt1406_);
    p.bus.map(cage::kDt1401Config.base, board::dt1401::kWindowSize, dt1401_);
    p.bus.map(iv::mailbox::kLocalBase, iv::mailbox::kLane.offset_of(iv::mailbox::reg::kCount),
              p.mailbox.local());
    for (const BoardId board : kBoards) {
        p.bus.map(cage::local_a16(cage::kMailboxA16Address[hal::index_of(board)]),
                  iv::mailbox::kA16WindowSize, cpu(board).gate);
    }
    p.bus.map(iv::local_dpram_window().base, iv::kDpramWindowSize, p.dpram);
    for (const BoardId board : kBoards) {
        p.bus.map(cage::peer_dpram_window(board).base, iv::kDpramWindowSize, cpu(board).dpram);
    }
    p.bus.map(cage::kMemoryBoardWindow.base, cage::kMemoryBoardWindow.size, memory_board_);
    p.bus.map(iv::kDuartBase, iv::kDuartWindowSize, p.duart);
    p.bus.map(cage::kSystemControllerConfig.base, board::iv3273::kWindowSize, iv3273_);
    p.bus.set_fault_listener(&iv3273_);
}

void CageModel::init_drivers() {
    const bool consoles_mapped = std::all_of(cpus_.begin(), cpus_.end(), [](const auto& cpu) {
        return cpu->console_bus.maps_the_same();
    });
    if (!consoles_mapped || !servo_board_->buses.maps_the_same() ||
        !force_io_board_->buses.maps_the_same()) {
        throw std::logic_error("cage: a driver's window bus differs from the cage's map");
    }
    // Each board as its start-up does it: its driver set's sequence, then its mailbox.
    for (const BoardId board : kBoards) {
        cpu(board).console_driver.init();
        if (board == BoardId::kServo) {
            check(servo_board_->drivers.init(), board);
        } else if (board == BoardId::kForceIo) {
            check(force_io_board_->drivers.init(), board);
        }
        cage::InitResult mailbox;
        cage::init_step(mailbox, "mailbox", cpu(board).mailbox_driver.init());
        check(mailbox, board);
    }
    for (const BoardId board : kBoards) {
        if (cpu(board).bus.take_bus_error()) {
            throw std::runtime_error(std::string("cage: bus error initialising the ") +
                                     hal::to_string(board) + " board's drivers");
        }
    }
}

hal::ProcessorPlatform& CageModel::processor(BoardId board) {
    switch (board) {
        case BoardId::kServo:
            return servo_;
        case BoardId::kForceIo:
            return force_io_;
        case BoardId::kLearner:
            break;
    }
    return learner_;
}

void CageModel::advance_to(SimTime t) {
    if (t < now_) {
        throw std::logic_error("cage: time cannot run backwards");
    }
    now_ = t;
    const std::uint64_t pit_clocks = t / kNanosecondsPerPitClock;
    if (pit_clocks != pit_clocks_) {
        for (auto& pit : pits_) {
            pit.defer(pit_clocks - pit_clocks_);
        }
        pit_clocks_ = pit_clocks;
    }
    const std::uint64_t ticks = t / kNanosecondsPerDt1401Tick;
    if (ticks != dt1401_ticks_) {
        dt1401_.advance(ticks - dt1401_ticks_);
        dt1401_ticks_ = ticks;
    }
}

SimTime CageModel::next_device_event() const {
    std::uint64_t clocks = devices::Mc68230Model::kNever;
    for (const auto& pit : pits_) {
        clocks = std::min(clocks, pit.clocks_to_next_event());
    }
    if (clocks == devices::Mc68230Model::kNever) {
        return kNever;
    }
    return (pit_clocks_ + clocks) * kNanosecondsPerPitClock;
}

std::uint64_t CageModel::step_plant(SimTime dt) {
    for (unsigned axis = 0; axis < hal::kAxisCount; ++axis) {
        const cage::AxisWiring& w = cage::kAxisWiring[axis];
        const bool enabled = (dt1401_.driven_lines() & cage::amplifier_enable_mask(w)) != 0;
        plant_.set_dac_volts(static_cast<hal::Axis>(axis),
                             enabled ? dt1406_.volts(w.dac_channel) : 0.0);
    }
    plant_.step(static_cast<double>(dt) / kSecond);

    std::uint64_t digest = 0xCBF29CE484222325ULL;
    for (unsigned axis = 0; axis < hal::kAxisCount; ++axis) {
        const std::int32_t counts = plant_.encoder_counts(static_cast<hal::Axis>(axis));
        digest = mix(digest, static_cast<std::uint32_t>(counts));
        if (!frozen_[axis]) {
            const cage::AxisWiring& w = cage::kAxisWiring[axis];
            whedco_[w.encoder_card].set_position(w.encoder_channel, counts);
        }
    }
    if (jr3_connected_) {
        // The JR3 interface holds one sample besides the port latch; a sample that finds
        // it still full is lost, as the sensor does not wait for a slow reader.
        devices::Mc68230Model& port = pits_[cage::kJr3PortPit];
        const Jr3SampleWords words = jr3_sample_words(plant_.jr3_words(), jr3_saturation());
        if (port.words_waiting() + words.size() <= 2 * kJr3WordsPerSample) {
            for (const std::uint16_t word : words) {
                port.push_word(word);
                digest = mix(digest, word);
            }
            jr3_words_queued_ += words.size();
        } else {
            jr3_words_lost_ += words.size();
        }
    }
    return digest;
}

std::uint8_t CageModel::jr3_saturation() {
    if (jammed_holes_ == 0) {
        return jr3_saturate_;
    }
    if (plant_.hole_present()) {
        jammed_hole_in_place_ = true;
        if (!jammed_at_rest_ && std::fabs(plant_.axis(hal::Axis::kZ).velocity()) <= kJamSpeed) {
            return jr3_saturate_;
        }
        constexpr unsigned kFz = 2;  // the raw channels run Fx, Fy, Fz, Mx, My, Mz
        return static_cast<std::uint8_t>(jr3_saturate_ | (1U << kFz));
    }
    if (jammed_hole_in_place_) {  // taken away: the jam went with it
        jammed_hole_in_place_ = false;
        --jammed_holes_;
    }
    return jr3_saturate_;
}

void CageModel::set_jr3_word_interval(SimTime interval) {
    const std::uint64_t clocks = interval / kNanosecondsPerPitClock;
    pits_[cage::kJr3PortPit].set_word_interval(interval != 0 && clocks == 0 ? 1 : clocks);
}

void CageModel::servo_safe_state() {
    servo_board_->drivers.safe_state();
}

void CageModel::freeze_encoder(unsigned axis, bool frozen) {
    if (axis >= hal::kAxisCount) {
        throw std::out_of_range("cage: no axis " + std::to_string(axis) + " to freeze");
    }
    frozen_[axis] = frozen;
}

std::uint32_t CageModel::deliverable_routes() const {
    // Asked at every instant and after every handler, and mostly nothing is raised; when
    // something is, it is one request or two: only their boards' masks are looked at.
    std::uint32_t deliverable = 0;
    for (std::uint32_t up = irq_requests_; up != 0; up &= up - 1) {
        const cage::IrqRoute& route = cage::kIrqRoutes[std::countr_zero(up)];
        if (interrupts(route.board).accepts(route.level)) {
            deliverable |= up & (~up + 1);  // the lowest request: route r's bit
        }
    }
    return deliverable;
}

void CageModel::service(const cage::IrqRoute& route) {
    switch (route.source) {
        case cage::IrqSource::kServoTick:
            servo_board_->drivers.tick.handle_interrupt();
            return;
        case cage::IrqSource::kForceIoTick:
            force_io_board_->drivers.tick.handle_interrupt();
            return;
        case cage::IrqSource::kJr3Port:
            force_io_board_->drivers.jr3_port.handle_interrupt();
            return;
        case cage::IrqSource::kMailbox:
            cpu(route.board).mailbox_driver.handle_interrupt();
            return;
    }
}

const SimInterruptControl& CageModel::interrupts(BoardId board) const {
    return cpu(board).interrupts;
}
CpuBus& CageModel::bus(BoardId board) {
    return cpu(board).bus;
}
devices::Iv3201aMailboxModel& CageModel::mailbox(BoardId board) {
    return cpu(board).mailbox;
}
DoorbellGate& CageModel::doorbell_gate(BoardId board) {
    return cpu(board).gate;
}
devices::Mc68681Model& CageModel::console(BoardId board) {
    return cpu(board).duart;
}
RamModel& CageModel::dpram(BoardId board) {
    return cpu(board).dpram;
}

}  // namespace mitpar::engine
