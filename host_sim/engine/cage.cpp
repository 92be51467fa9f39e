#include "host_sim/engine/cage.hpp"

#include <algorithm>
#include <bit>
#include <iterator>
#include <stdexcept>
#include <string>
#include <utility>

#include "board/dt1406/board_table.hpp"
#include "board/ironics_iv3201a/dpram_window.hpp"
#include "board/ironics_iv3273/board_table.hpp"
#include "host_sim/devices/window_bus.hpp"
#include "host_sim/engine/jr3_words.hpp"

namespace mitpar::engine {

namespace iv = board::iv3201a;
namespace mvme = board::mvme340;
using hal::BoardId;

namespace {

constexpr BoardId kBoards[] = {BoardId::kServo, BoardId::kForceIo, BoardId::kLearner};

void check(hal::Status status, const char* driver, BoardId board) {
    if (status != hal::Status::kOk) {
        throw std::runtime_error(std::string("cage: ") + driver + " on the " +
                                 hal::to_string(board) +
                                 " board failed to initialise: " + hal::to_string(status));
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

struct Cage::Processor {
    explicit Processor(const SimTime& now) : clock(now) {}

    CpuBus bus;
    devices::Mc68681Model duart;
    devices::Iv3201aMailboxModel mailbox;
    DoorbellGate gate{mailbox.vme()};
    RamModel dpram{iv::kDpramWindowSize};
    SimClock clock;
    SimInterruptControl interrupts;
    iv::LocationMonitorMailbox<CpuBus> mailbox_driver{bus};
    DuartBus console_bus{bus, iv::kDuartBase, cage::kDuartWindowSize, duart};  // polled
    iv::DuartConsole<DuartBus> console_driver{console_bus, iv::kDuartBase};
};

struct Cage::ServoDrivers {
    ServoDrivers(CpuBus& bus, Cage& models)
        : tick_bus(bus, mvme::kTickConfig.base, mvme::kWindowSize,
                   models.pits_[cage::kServoTickPit]),
          card_buses{whedco_bus(bus, models, 0), whedco_bus(bus, models, 1),
                     whedco_bus(bus, models, 2)},
          dt1406_bus(bus, board::dt1406::kConfig.base, board::dt1406::kWindowSize, models.dt1406_),
          dt1401_bus(bus, board::dt1401::kConfig.base, board::dt1401::kWindowSize, models.dt1401_),
          tick(tick_bus),
          cards{board::whedco::WhedcoEncoderCard<WhedcoBus>(card_buses[0],
                                                            board::whedco::card_config(0)),
                board::whedco::WhedcoEncoderCard<WhedcoBus>(card_buses[1],
                                                            board::whedco::card_config(1)),
                board::whedco::WhedcoEncoderCard<WhedcoBus>(card_buses[2],
                                                            board::whedco::card_config(2))},
          axis_dacs(dt1406_bus),
          aux_dacs(dt1401_bus),
          adc(dt1401_bus),
          amplifier_io(dt1401_bus) {}

    static WhedcoBus whedco_bus(CpuBus& bus, Cage& models, unsigned card) {
        return {bus, board::whedco::card_config(card).base, board::whedco::kWindowSize,
                models.whedco_[card]};
    }
    bool maps_the_same() const {
        return tick_bus.maps_the_same() && card_buses[0].maps_the_same() &&
               card_buses[1].maps_the_same() && card_buses[2].maps_the_same() &&
               dt1406_bus.maps_the_same() && dt1401_bus.maps_the_same();
    }

    PitBus tick_bus;
    WhedcoBus card_buses[board::whedco::kCards];
    Dt1406Bus dt1406_bus;
    Dt1401Bus dt1401_bus;
    board::mvme340::Mc68230Tick<PitBus> tick;
    board::whedco::WhedcoEncoderCard<WhedcoBus> cards[board::whedco::kCards];
    board::dt1406::Dt1406AnalogOutput<Dt1406Bus> axis_dacs;
    board::dt1401::Dt1401AnalogOutput<Dt1401Bus> aux_dacs;
    board::dt1401::Dt1401AnalogInput<Dt1401Bus> adc;
    board::dt1401::Dt1401DigitalIo<Dt1401Bus> amplifier_io;
};

struct Cage::ForceIoDrivers {
    ForceIoDrivers(CpuBus& bus, Cage& models)
        : tick_bus(bus, cage::kForceIoTickConfig.base, mvme::kWindowSize,
                   models.pits_[cage::kForceIoTickPit]),
          jr3_bus(bus, mvme::kJr3PortConfig.base, mvme::kWindowSize,
                  models.pits_[cage::kJr3PortPit]),
          dt1401_bus(bus, cage::kForceIoDigitalConfig.base, board::dt1401::kWindowSize,
                     models.dt1401_),
          tick(tick_bus, cage::kForceIoTickConfig),
          jr3_port(jr3_bus),
          digital_io(dt1401_bus, cage::kForceIoDigitalConfig) {}

    bool maps_the_same() const {
        return tick_bus.maps_the_same() && jr3_bus.maps_the_same() && dt1401_bus.maps_the_same();
    }

    PitBus tick_bus;
    PitBus jr3_bus;
    Dt1401Bus dt1401_bus;
    board::mvme340::Mc68230Tick<PitBus> tick;
    board::mvme340::Mc68230Jr3Port<PitBus> jr3_port;
    board::dt1401::Dt1401DigitalIo<Dt1401Bus> digital_io;
};

namespace {

template <typename P>
std::array<std::unique_ptr<P>, hal::kBoardCount> make_processors(const SimTime& now) {
    return {std::make_unique<P>(now), std::make_unique<P>(now), std::make_unique<P>(now)};
}

}  // namespace

Cage::Cage(const plant::PlantConfig& plant_config, std::uint64_t seed)
    : seed_(seed),
      cpus_(make_processors<Processor>(now_)),
      servo_drivers_(std::make_unique<ServoDrivers>(cpu(BoardId::kServo).bus, *this)),
      force_io_drivers_(std::make_unique<ForceIoDrivers>(cpu(BoardId::kForceIo).bus, *this)),
      plant_(plant_config, seed),
      servo_{processor_platform(BoardId::kServo),
             servo_drivers_->tick,
             {&servo_drivers_->cards[0], &servo_drivers_->cards[1], &servo_drivers_->cards[2]},
             servo_drivers_->axis_dacs,
             servo_drivers_->aux_dacs,
             servo_drivers_->adc,
             servo_drivers_->amplifier_io,
             {cage::axis_wiring(0), cage::axis_wiring(1), cage::axis_wiring(2),
              cage::axis_wiring(3), cage::axis_wiring(4), cage::axis_wiring(5)}},
      force_io_{processor_platform(BoardId::kForceIo), force_io_drivers_->tick,
                force_io_drivers_->jr3_port, force_io_drivers_->digital_io},
      learner_{processor_platform(BoardId::kLearner)} {
    for (const BoardId board : kBoards) {
        map_cage(cpu(board));
    }
    pits_[cage::kJr3PortPit].set_word_interval(cage::kJr3WordIntervalClocks);
    connect_irq_lines();
    init_drivers();
}

void Cage::connect_irq_lines() {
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

Cage::~Cage() = default;

hal::ProcessorPlatform Cage::processor_platform(BoardId board) {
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
void Cage::map_cage(Processor& p) {
    for (unsigned i = 0; i < mvme::kPits; ++i) {
        p.bus.map(mvme::pit_base(i), mvme::kWindowSize, pits_[i]);
    }
    for (unsigned i = 0; i < board::whedco::kCards; ++i) {
        p.bus.map(board::whedco::card_config(i).base, board::whedco::kWindowSize, whedco_[i]);
    }
    p.bus.map(board::dt1406::kConfig.base, board::dt1406::kWindowSize, dt1406_);
    p.bus.map(board::dt1401::kConfig.base, board::dt1401::kWindowSize, dt1401_);
    p.bus.map(iv::mailbox::kLocalBase, iv::mailbox::kLane.offset_of(iv::mailbox::reg::kCount),
              p.mailbox.local());
    for (const BoardId board : kBoards) {
        p.bus.map(iv::a16_local(iv::mailbox::kA16Address[hal::index_of(board)]),
                  iv::mailbox::kA16WindowSize, cpu(board).gate);
    }
    p.bus.map(iv::local_dpram_window().base, iv::kDpramWindowSize, p.dpram);
    for (const BoardId board : kBoards) {
        p.bus.map(iv::peer_dpram_window(board).base, iv::kDpramWindowSize, cpu(board).dpram);
    }
    p.bus.map(iv::a24_local(cage::kMemoryBoardA24Base), cage::kMemoryBoardSize, memory_board_);
    p.bus.map(iv::kDuartBase, cage::kDuartWindowSize, p.duart);
    p.bus.map(board::iv3273::kConfig.base, board::iv3273::kWindowSize, iv3273_);
    p.bus.set_fault_listener(&iv3273_);
}

void Cage::init_drivers() {
    const bool consoles_mapped = std::all_of(cpus_.begin(), cpus_.end(), [](const auto& cpu) {
        return cpu->console_bus.maps_the_same();
    });
    if (!consoles_mapped || !servo_drivers_->maps_the_same() ||
        !force_io_drivers_->maps_the_same()) {
        throw std::logic_error("cage: a driver's window bus differs from the cage's map");
    }
    for (const BoardId board : kBoards) {
        cpu(board).console_driver.init();
        check(cpu(board).mailbox_driver.init(), "mailbox", board);
    }
    ServoDrivers& s = *servo_drivers_;
    for (auto& card : s.cards) {
        check(card.init(), "Whedco encoder card", BoardId::kServo);
    }
    check(s.axis_dacs.init(), "DT1406", BoardId::kServo);
    check(s.adc.init(), "DT1401 ADC", BoardId::kServo);
    check(s.amplifier_io.init(), "DT1401 digital I/O", BoardId::kServo);
    check(force_io_drivers_->jr3_port.init(), "JR3 port", BoardId::kForceIo);
    for (const BoardId board : kBoards) {
        if (cpu(board).bus.take_bus_error()) {
            throw std::runtime_error(std::string("cage: bus error initialising the ") +
                                     hal::to_string(board) + " board's drivers");
        }
    }
}

hal::ProcessorPlatform& Cage::processor(BoardId board) {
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

void Cage::advance_to(SimTime t) {
    if (t < now_) {
        throw std::logic_error("cage: time cannot run backwards");
    }
    now_ = t;
    const std::uint64_t pit_clocks = t / cage::kNanosecondsPerPitClock;
    if (pit_clocks != pit_clocks_) {
        for (auto& pit : pits_) {
            pit.defer(pit_clocks - pit_clocks_);
        }
        pit_clocks_ = pit_clocks;
    }
    const std::uint64_t ticks = t / cage::kNanosecondsPerDt1401Tick;
    if (ticks != dt1401_ticks_) {
        dt1401_.advance(ticks - dt1401_ticks_);
        dt1401_ticks_ = ticks;
    }
}

SimTime Cage::next_device_event() const {
    std::uint64_t clocks = devices::Mc68230Model::kNever;
    for (const auto& pit : pits_) {
        clocks = std::min(clocks, pit.clocks_to_next_event());
    }
    if (clocks == devices::Mc68230Model::kNever) {
        return kNever;
    }
    return (pit_clocks_ + clocks) * cage::kNanosecondsPerPitClock;
}

std::uint64_t Cage::step_plant(SimTime dt) {
    for (unsigned axis = 0; axis < hal::kServoAxes; ++axis) {
        const hal::AxisWiring w = cage::axis_wiring(axis);
        const bool enabled = (dt1401_.driven_lines() & w.amplifier_enable) != 0;
        plant_.set_dac_volts(static_cast<plant::AxisId>(axis),
                             enabled ? dt1406_.volts(w.dac_channel) : 0.0);
    }
    plant_.step(static_cast<double>(dt) / kSecond);

    std::uint64_t digest = 0xCBF29CE484222325ULL;
    for (unsigned axis = 0; axis < hal::kServoAxes; ++axis) {
        const std::int32_t counts = plant_.encoder_counts(static_cast<plant::AxisId>(axis));
        digest = mix(digest, static_cast<std::uint32_t>(counts));
        if (!frozen_[axis]) {
            const hal::AxisWiring w = cage::axis_wiring(axis);
            whedco_[w.encoder_bank].set_position(w.encoder_channel, counts);
        }
    }
    if (jr3_connected_) {
        // The JR3 interface holds one sample besides the port latch; a sample that finds
        // it still full is lost, as the sensor does not wait for a slow reader.
        devices::Mc68230Model& port = pits_[cage::kJr3PortPit];
        const Jr3SampleWords words = jr3_sample_words(plant_.jr3_words(), jr3_saturate_);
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

void Cage::set_jr3_word_interval(SimTime interval) {
    const std::uint64_t clocks = interval / cage::kNanosecondsPerPitClock;
    pits_[cage::kJr3PortPit].set_word_interval(interval != 0 && clocks == 0 ? 1 : clocks);
}

void Cage::freeze_encoder(unsigned axis, bool frozen) {
    if (axis >= hal::kServoAxes) {
        throw std::out_of_range("cage: no axis " + std::to_string(axis) + " to freeze");
    }
    frozen_[axis] = frozen;
}

std::uint32_t Cage::deliverable_routes() const {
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

void Cage::service(const cage::IrqRoute& route) {
    switch (route.source) {
        case cage::IrqSource::kServoTick:
            servo_drivers_->tick.handle_interrupt();
            return;
        case cage::IrqSource::kForceIoTick:
            force_io_drivers_->tick.handle_interrupt();
            return;
        case cage::IrqSource::kJr3Port:
            force_io_drivers_->jr3_port.handle_interrupt();
            return;
        case cage::IrqSource::kMailbox:
            cpu(route.board).mailbox_driver.handle_interrupt();
            return;
    }
}

const SimInterruptControl& Cage::interrupts(BoardId board) const {
    return cpu(board).interrupts;
}
CpuBus& Cage::bus(BoardId board) {
    return cpu(board).bus;
}
devices::Iv3201aMailboxModel& Cage::mailbox(BoardId board) {
    return cpu(board).mailbox;
}
DoorbellGate& Cage::doorbell_gate(BoardId board) {
    return cpu(board).gate;
}
devices::Mc68681Model& Cage::console(BoardId board) {
    return cpu(board).duart;
}
RamModel& Cage::dpram(BoardId board) {
    return cpu(board).dpram;
}

}  // namespace mitpar::engine
