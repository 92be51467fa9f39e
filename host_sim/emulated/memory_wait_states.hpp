// Wait states per bus access, by what the address reaches. The 68020's cycle tables
// (mc68020_timing.hpp, mc68881_timing.hpp) assume three-clock bus cycles; a slower
// device stretches each access by these clocks (at 16 MHz a clock is 62.5 ns). No
// manual was found for the IV-3201A or the I/O boards (board/ironics_iv3201a/
// board_table.hpp), so every figure is an estimate from the parts and the bus, with its
// reasoning; a user with the real manuals or a logic analyser changes them here.
#pragma once

#include <cstdint>

namespace mitpar::emulated::wait_states {

// Local DRAM (1 MB on the IV-3201A). A zero-wait 68020 read at 16 MHz wants data about
// two clocks (125 ns) after the address; DRAM of the board's generation (100-120 ns
// access, RAS precharge, refresh arbitration) misses that by about one clock.
inline constexpr std::uint32_t kLocalDram = 1;

// The board's own DPRAM window reached locally: the same DRAM, arbitrated against VMEbus
// masters; uncontended it costs what local DRAM costs.
inline constexpr std::uint32_t kLocalDpram = kLocalDram;

// Another board's DPRAM over VMEbus (A24, D32). The local VME interface requests and wins
// the bus (about 100 ns when no other master holds it), drives address and strobes (35 ns
// set-up), the slave decodes and arbitrates its DRAM against its own 68020 (200-300 ns)
// and returns DTACK, which the master synchronises (about 60 ns): about 500 ns, eight
// clocks, over the three-clock cycle.
inline constexpr std::uint32_t kVmeDpram = 8;

// The 2 MB memory board over VMEbus (A24, D32; board/cage/cage_table.hpp: a plain memory
// slave, no manual known). The master's part is the same as for a DPRAM window (bus won
// in about 100 ns, 35 ns set-up, about 60 ns to synchronise DTACK), but the slave has no
// processor of its own to arbitrate against: its decode and DRAM access take about
// 150-200 ns. About 370 ns, six clocks.
inline constexpr std::uint32_t kVmeMemoryBoard = 6;

// Device registers over VMEbus: A24 (the DT1401 and DT1406 converters, the MVME340) and
// A16 short I/O (the Whedco encoder cards, the mailboxes). Register slaves of that
// generation answer DTACK 150-250 ns after the strobe; with the master's arbitration and
// synchronisation about 375 ns, six clocks, over the cycle. A16 and A24 cycles differ only
// in the address modifier, not in time.
inline constexpr std::uint32_t kVmeA24Device = 6;
inline constexpr std::uint32_t kVmeA16Device = 6;

// The local MC68681-class console DUART: an 8-bit device whose own DTACK follows its chip
// select by up to about 200 ns at its 3.6864 MHz clock; board glue for such parts adds
// three to four clocks. Four.
inline constexpr std::uint32_t kLocalDuart = 4;

// The MC68881's interface registers: three-clock accesses except the response and save
// registers, which take five (two wait states), as the MC68881 User's Manual's timing
// section assumes. The FPU rows already include these.
inline constexpr std::uint32_t kCoprocessorResponse = 2;

}  // namespace mitpar::emulated::wait_states
