// The servo board's drivers, composed once for the board build and the host's cage: the
// instances (board tables and cage_table.hpp give every address), how they become the
// hal::ServoPlatform's devices (the axes as cage_table.hpp wires them), the board's init
// order and its safe state. Buses says what each driver runs on: the board puts them all
// on MmioBus (servo_board.cpp); the host gives each its own model's window
// (host_sim/engine/cage_model.cpp). Buses provides tick(), encoder_card(n), dt1406(),
// dt1401() and vme() (the whole bus, for the system controller).
#pragma once

#include <array>
#include <cstddef>
#include <type_traits>
#include <utility>

#include "board/cage/cage_table.hpp"
#include "board/cage/init_result.hpp"
#include "board/common/indexed_array.hpp"
#include "board/dt1401/analog_input.hpp"
#include "board/dt1401/analog_output.hpp"
#include "board/dt1401/digital_io.hpp"
#include "board/dt1406/analog_output.hpp"
#include "board/ironics_iv3273/system_controller.hpp"
#include "board/mvme340/timer_tick.hpp"
#include "board/whedco_encoder/encoder_card.hpp"
#include "hal/axis.hpp"
#include "hal/platform.hpp"

namespace mitpar::board::cage {

template <class Buses>
class ServoDrivers {
  public:
    using TickBus = std::remove_reference_t<decltype(std::declval<Buses&>().tick())>;
    using CardBus = std::remove_reference_t<decltype(std::declval<Buses&>().encoder_card(0))>;
    using Dt1406Bus = std::remove_reference_t<decltype(std::declval<Buses&>().dt1406())>;
    using Dt1401Bus = std::remove_reference_t<decltype(std::declval<Buses&>().dt1401())>;
    using VmeBus = std::remove_reference_t<decltype(std::declval<Buses&>().vme())>;

    // Takes addresses only: a static instance's constructor does no I/O.
    explicit ServoDrivers(Buses& buses)
        : tick(buses.tick(), kServoTickConfig),
          cards(make_indexed_array<whedco::kCards>([&](unsigned card) {
              return whedco::WhedcoEncoderCard<CardBus>(buses.encoder_card(card),
                                                        encoder_card_config(card));
          })),
          axis_dacs(buses.dt1406(), kDt1406Config),
          aux_dacs(buses.dt1401(), kDt1401Config),
          adc(buses.dt1401(), kDt1401Config),
          amplifier_io(buses.dt1401(), kDt1401Config),
          system_controller(buses.vme(), kSystemControllerConfig) {}
    ServoDrivers(const ServoDrivers&) = delete;  // the platform points into it
    ServoDrivers& operator=(const ServoDrivers&) = delete;

    // The board's order: the amplifier enables low before anything else is touched, every
    // axis DAC at 0 V, the IV-3273 bus time-out (a dead I/O board is then a bus error and
    // so the safe state, not a hung tick), the encoder cards, the ADC. Stops at the first
    // failure, naming it.
    InitResult init() {
        InitResult result;
        std::uint32_t timeout_us = 0;
        if (!init_step(result, "DT1401 amplifier enables", amplifier_io.init()) ||
            !init_step(result, "DT1406 axis DACs", axis_dacs.init()) ||
            !init_step(
                result, "IV-3273 bus time-out",
                system_controller.enable_bus_timeout(iv3273::kDefaultTimeoutUs, timeout_us))) {
            return result;
        }
        for (auto& card : cards) {
            if (!init_step(result, "Whedco encoder card", card.init())) {
                return result;
            }
        }
        init_step(result, "DT1401 ADC", adc.init());
        return result;
    }

    // Amplifiers off, then every DAC at 0 V, then the tick stopped. Integer code only, no
    // status checks: every write is tried whatever the others did.
    void safe_state() {
        amplifier_io.write_outputs(kDt1401OutputLines, 0);
        axis_dacs.init();  // every channel 0 V
        for (unsigned channel = 0; channel < dt1401::kDacChannels; ++channel) {
            aux_dacs.write(channel, 0);
        }
        tick.stop();
    }

    // The image's devices; the processor's part (clock, mailbox, console, windows) is the
    // engine's.
    hal::ServoPlatform platform(const hal::ProcessorPlatform& processor) {
        return platform(processor, std::make_index_sequence<hal::kAxisCount>{});
    }

    mvme340::Mc68230Tick<TickBus> tick;
    std::array<whedco::WhedcoEncoderCard<CardBus>, whedco::kCards> cards;
    dt1406::Dt1406AnalogOutput<Dt1406Bus> axis_dacs;
    dt1401::Dt1401AnalogOutput<Dt1401Bus> aux_dacs;
    dt1401::Dt1401AnalogInput<Dt1401Bus> adc;
    dt1401::Dt1401DigitalIo<Dt1401Bus> amplifier_io;
    iv3273::SystemController<VmeBus> system_controller;

  private:
    // hal::ServoAxisIo on this set's cards and axis DACs, wired as axis_io() wires them:
    // the drivers called directly, one virtual call a tick for all the axes.
    class AxisBank final : public hal::ServoAxisIo {
      public:
        explicit AxisBank(ServoDrivers& drivers) : drivers_(drivers) {}
        hal::Status read_encoders(std::int32_t* counts, unsigned& failed_axis) override {
            for (unsigned i = 0; i < hal::kAxisCount; ++i) {
                const AxisWiring& w = kAxisWiring[i];
                const hal::Status s =
                    drivers_.cards[w.encoder_card].read(w.encoder_channel, counts[i]);
                if (s != hal::Status::kOk) {
                    failed_axis = i;
                    return s;
                }
            }
            return hal::Status::kOk;
        }
        hal::Status write_drives(const std::int16_t* dac_counts, unsigned& failed_axis) override {
            for (unsigned i = 0; i < hal::kAxisCount; ++i) {
                const hal::Status s =
                    drivers_.axis_dacs.write(kAxisWiring[i].dac_channel, dac_counts[i]);
                if (s != hal::Status::kOk) {
                    failed_axis = i;
                    return s;
                }
            }
            return hal::Status::kOk;
        }

      private:
        ServoDrivers& drivers_;
    };

    AxisBank axis_bank_{*this};

    template <std::size_t... A>
    hal::ServoPlatform platform(const hal::ProcessorPlatform& processor,
                                std::index_sequence<A...>) {
        return {processor,    tick,       {axis_io(hal::axis_at(A))...}, aux_dacs, adc,
                amplifier_io, &axis_bank_};
    }
    hal::AxisIo axis_io(hal::Axis axis) {
        const AxisWiring w = axis_wiring(axis);
        return {&cards[w.encoder_card], w.encoder_channel, &axis_dacs, w.dac_channel,
                amplifier_enable_mask(w)};
    }
};

}  // namespace mitpar::board::cage
