// The host back-end of the HAL: the VMEbus cage as register-level device models, one
// ModelBus per processor board seeing the cage's address map, the real board drivers
// running on those buses (the tick path's through a WindowBus onto their own board's
// window, the same answers without the lookup), and the plant wired to the I/O boards.
// Each image gets its hal/platform.hpp bundle from here, every driver in it initialised.
//
// Address map of every CPU (board tables + cage_table.hpp): its own DPRAM window and
// DUART and mailbox registers locally; every board's DPRAM window and the memory board
// through the A24 window; every board's mailbox, the DT1401, DT1406, Whedco cards,
// MVME340 PI/Ts and the IV-3273 through the A16 window. A CPU may touch any VME board, as
// on the real backplane; the cage table says whose drivers and interrupts each one is.
//
// Time: the cage holds the simulated time and advances the models to it on request
// (advance_to; the PI/Ts defer it, working it through at their own events or their next
// access, which is indistinguishable from advancing them); it says when the models next
// do something on their own (next_device_event). The scheduler owns the order of
// everything else.
#pragma once

#include <array>
#include <cstdint>
#include <memory>

#include "board/cage/cage_table.hpp"
#include "board/dt1401/analog_input.hpp"
#include "board/dt1401/analog_output.hpp"
#include "board/dt1401/digital_io.hpp"
#include "board/dt1406/analog_output.hpp"
#include "board/ironics_iv3201a/duart_console.hpp"
#include "board/ironics_iv3201a/location_monitor_mailbox.hpp"
#include "board/mvme340/jr3_port.hpp"
#include "board/mvme340/timer_tick.hpp"
#include "board/whedco_encoder/encoder_card.hpp"
#include "hal/platform.hpp"
#include "host_sim/devices/dt1401_model.hpp"
#include "host_sim/devices/dt1406_model.hpp"
#include "host_sim/devices/iv3201a_mailbox_model.hpp"
#include "host_sim/devices/iv3273_model.hpp"
#include "host_sim/devices/mc68230_model.hpp"
#include "host_sim/devices/mc68681_model.hpp"
#include "host_sim/devices/model_bus.hpp"
#include "host_sim/devices/whedco_encoder_model.hpp"
#include "host_sim/engine/doorbell_gate.hpp"
#include "host_sim/engine/host_cpu.hpp"
#include "host_sim/engine/model_clocks.hpp"
#include "host_sim/engine/ram_model.hpp"
#include "host_sim/engine/sim_time.hpp"
#include "host_sim/plant/plant.hpp"

namespace mitpar::engine {

using CpuBus = devices::ModelBus;

class CageModel {
  public:
    // Throws std::runtime_error naming the driver if one fails its initialisation.
    CageModel(const plant::PlantConfig& plant_config, std::uint64_t seed);
    CageModel(const CageModel&) = delete;
    CageModel& operator=(const CageModel&) = delete;
    ~CageModel();

    hal::ServoPlatform& servo() { return servo_; }
    hal::ForceIoPlatform& force_io() { return force_io_; }
    hal::LearnerPlatform& learner() { return learner_; }
    hal::ProcessorPlatform& processor(hal::BoardId board);

    // Time.
    SimTime now() const { return now_; }
    void advance_to(SimTime t);
    SimTime next_device_event() const;

    // The plant, stepped by dt: amplifier commands (DT1406 volts where the DT1401 enable
    // line is on, else 0 V) in, encoder positions to the Whedco cards and one JR3 sample
    // queued at the port out. Returns a digest of what the plant produced, for the trace.
    std::uint64_t step_plant(SimTime dt);
    // Paces the JR3 interface: one word per interval while the port takes them (0: as
    // fast as the port takes them, the cage's own kJr3WordIntervalClocks). For tests.
    void set_jr3_word_interval(SimTime interval);
    // What the servo board's safe-state hook does (amplifiers off, DACs 0 V, the tick
    // stopped), for tests and tools.
    void servo_safe_state();
    // Faults on the plant side.
    void freeze_encoder(unsigned axis, bool frozen);
    void set_jr3_saturation(std::uint8_t channel_mask) { jr3_saturate_ = channel_mask; }
    void set_jr3_connected(bool connected) { jr3_connected_ = connected; }
    // The peg jams in the next `holes` holes (the one in place first): while a jammed hole
    // is in place, the JR3's Fz channel reads full scale whenever the Z axis moves (faster
    // than kJamSpeed), so every move, the withdraw included, overloads, until the hole is
    // taken away (by the part change or by hand). Held still, the axis reads true, unless
    // `even_at_rest` (a peg wedged so hard that it overloads the sensor standing).
    void jam_peg(std::uint32_t holes, bool even_at_rest = false) {
        jammed_holes_ = holes;
        jammed_at_rest_ = even_at_rest;
    }
    static constexpr double kJamSpeed = 0.01;  // in/s
    std::uint32_t jammed_holes() const { return jammed_holes_; }

    // Interrupts. Bit r set: route r (board::cage::kIrqRoutes) has its request up. The requests
    // come from the models' lines (irq_line.hpp), bit r each, so an instant with nothing
    // raised costs one load.
    std::uint32_t raised_routes() const { return irq_requests_; }
    // Those of the raised routes that their board's mask lets through; and a route's ISR
    // (the driver's handle_interrupt, which calls the image's handler).
    std::uint32_t deliverable_routes() const;
    void service(const board::cage::IrqRoute& route);
    const SimInterruptControl& interrupts(hal::BoardId board) const;

    // The models, for tests, faults and tools.
    plant::Plant& plant() { return plant_; }
    std::uint64_t seed() const { return seed_; }
    CpuBus& bus(hal::BoardId board);
    devices::Dt1401Model& dt1401() { return dt1401_; }
    devices::Dt1406Model& dt1406() { return dt1406_; }
    devices::WhedcoEncoderModel& whedco(unsigned card) { return whedco_[card]; }
    devices::Mc68230Model& pit(unsigned index) { return pits_[index]; }
    devices::Iv3273Model& system_controller() { return iv3273_; }
    devices::Iv3201aMailboxModel& mailbox(hal::BoardId board);
    DoorbellGate& doorbell_gate(hal::BoardId board);
    devices::Mc68681Model& console(hal::BoardId board);
    RamModel& dpram(hal::BoardId board);
    RamModel& memory_board() { return memory_board_; }
    std::uint64_t jr3_words_queued() const { return jr3_words_queued_; }
    std::uint64_t jr3_words_lost() const { return jr3_words_lost_; }

  private:
    // The JR3 channels that read full scale now: the saturation faults' and a jammed peg's.
    std::uint8_t jr3_saturation();
    struct Processor;     // one IV-3201A: its bus, local devices, drivers, clock, mask
    struct ServoBoard;    // the servo driver set on the models
    struct ForceIoBoard;  // the force/IO driver set on the models

    Processor& cpu(hal::BoardId board) const { return *cpus_[hal::index_of(board)]; }
    void map_cage(Processor& cpu);
    void connect_irq_lines();
    void init_drivers();
    hal::ProcessorPlatform processor_platform(hal::BoardId board);

    std::uint64_t seed_;
    std::uint32_t irq_requests_ = 0;  // bit r: route r's source has its request up
    SimTime now_ = 0;
    std::uint64_t pit_clocks_ = 0;
    std::uint64_t dt1401_ticks_ = 0;

    // VME boards.
    devices::Dt1401Model dt1401_{0};  // handlers run in zero time: conversions finish at once
    devices::Dt1406Model dt1406_;
    std::array<devices::WhedcoEncoderModel, board::whedco::kCards> whedco_;
    std::array<devices::Mc68230Model, board::mvme340::kPits> pits_;
    devices::Iv3273Model iv3273_;
    RamModel memory_board_{board::cage::kMemoryBoardSize};
    std::array<std::unique_ptr<Processor>, hal::kBoardCount> cpus_;
    std::unique_ptr<ServoBoard> servo_board_;
    std::unique_ptr<ForceIoBoard> force_io_board_;

    plant::Plant plant_;
    std::array<bool, hal::kAxisCount> frozen_{};
    std::uint8_t jr3_saturate_ = 0;
    bool jr3_connected_ = true;
    std::uint32_t jammed_holes_ = 0;
    bool jammed_hole_in_place_ = false;
    bool jammed_at_rest_ = false;
    std::uint64_t jr3_words_queued_ = 0;
    std::uint64_t jr3_words_lost_ = 0;

    hal::ServoPlatform servo_;
    hal::ForceIoPlatform force_io_;
    hal::LearnerPlatform learner_;
};

}  // namespace mitpar::engine
