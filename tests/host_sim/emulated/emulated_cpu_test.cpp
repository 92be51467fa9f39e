// The emulated CPUs on hand-encoded 68020 programs: shared DPRAM seen through the VME
// addresses, interrupts held by the SR mask and taken above it, RTE back, VBR from MOVEC,
// the run budget, faults that name the CPU and the address, and the watched addresses
// a host times code between.
#include "host_sim/emulated/emulated_cpu.hpp"

#include <gtest/gtest.h>
#include <unicorn/unicorn.h>

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "board/cage/cage_table.hpp"
#include "board/ironics_iv3201a/board_table.hpp"
#include "host_sim/emulated/cage_memory.hpp"
#include "host_sim/engine/cage_model.hpp"
#include "host_sim/plant/presets.hpp"

namespace mitpar::emulated {
namespace {

using hal::BoardId;
namespace iv = board::iv3201a;
namespace cage = board::cage;

constexpr std::uint32_t kProgram = 0x1000;
constexpr std::uint32_t kVectorTable = 0x2000;
constexpr std::uint32_t kHandler = 0x2800;
constexpr std::uint64_t kBudget = 1'000'000;

// A program as 68020 words (MC68020 User's Manual encodings; checked with the cross
// assembler).
class Program {
  public:
    Program& word(std::uint16_t w) {
        bytes_.push_back(static_cast<std::uint8_t>(w >> 8));
        bytes_.push_back(static_cast<std::uint8_t>(w));
        return *this;
    }
    Program& longword(std::uint32_t l) {
        return word(static_cast<std::uint16_t>(l >> 16)).word(static_cast<std::uint16_t>(l));
    }
    Program& move_l_to(std::uint32_t value, std::uint32_t address) {  // move.l #v, (a).l
        return word(0x23FC).longword(value).longword(address);
    }
    Program& move_b_to(std::uint8_t value, std::uint32_t address) {  // move.b #v, (a).l
        return word(0x13FC).word(value).longword(address);
    }
    Program& move_l_from(std::uint32_t address, unsigned dn) {  // move.l (a).l, Dn
        return word(static_cast<std::uint16_t>(0x2039 | dn << 9)).longword(address);
    }
    Program& set_vbr(std::uint32_t base) {  // movea.l #base, a0; movec a0, vbr
        return word(0x207C).longword(base).word(0x4E7B).word(0x8801);
    }
    Program& set_sr(std::uint16_t sr) { return word(0x46FC).word(sr); }  // move.w #sr, sr
    Program& delay_loop(std::uint16_t passes) {  // move.w #n, d1; 1: subq.w #1, d1; bne.s 1b
        return word(0x323C).word(passes).word(0x5341).word(0x66FC);
    }
    Program& copy_d2_to(unsigned dn) {  // move.l d2, Dn
        return word(static_cast<std::uint16_t>(0x2002 | dn << 9));
    }
    Program& monitor_return() { return word(0x4E4F).word(0x0063); }  // trap #15; .RETURN
    const std::vector<std::uint8_t>& bytes() const { return bytes_; }

  private:
    std::vector<std::uint8_t> bytes_;
};

class EmulatedCpuTest : public ::testing::Test {
  protected:
    EmulatedCpuTest() : cage_(plant::preset("coke_can"), 1) {}

    EmulatedCpu& cpu(BoardId board) {
        auto& slot = cpus_[hal::index_of(board)];
        if (!slot) {
            slot = std::make_unique<EmulatedCpu>(board, cage_, memory_);
        }
        return *slot;
    }
    void boot(BoardId board, const Program& program, std::uint32_t at = kProgram) {
        cpu(board).load(at, program.bytes());
        cpu(board).start(at);
    }

    engine::CageModel cage_;
    CageMemory memory_;
    std::unique_ptr<EmulatedCpu> cpus_[hal::kBoardCount];
};

constexpr std::uint32_t kOffset = 0x100;

TEST_F(EmulatedCpuTest, AStoreToTheOwnDpramWindowIsReadByAnotherCpuThroughTheVmeAddress) {
    boot(BoardId::kServo,
         Program().move_l_to(0x12345678, iv::kDpramWindowBase + kOffset).monitor_return());
    boot(BoardId::kLearner,
         Program()
             .move_l_from(cage::peer_dpram_window(BoardId::kServo).base + kOffset, 0)
             .move_l_from(cage::peer_dpram_window(BoardId::kForceIo).base + kOffset, 1)
             .monitor_return());
    cpu(BoardId::kServo).run(kBudget);
    ASSERT_EQ(cpu(BoardId::kServo).state(), CpuState::kReturnedToMonitor)
        << cpu(BoardId::kServo).fault();
    cpu(BoardId::kLearner).run(kBudget);
    ASSERT_EQ(cpu(BoardId::kLearner).state(), CpuState::kReturnedToMonitor)
        << cpu(BoardId::kLearner).fault();
    EXPECT_EQ(cpu(BoardId::kLearner).reg(UC_M68K_REG_D0), 0x12345678u);
    EXPECT_EQ(cpu(BoardId::kLearner).reg(UC_M68K_REG_D1), 0u);  // the other window is apart
    // The host reads the same buffer, big-endian as the 68020 stored it.
    EXPECT_EQ(memory_.dpram(BoardId::kServo).bytes()[kOffset], 0x12);
    EXPECT_EQ(load_be32(memory_.dpram(BoardId::kServo).bytes(), kOffset), 0x12345678u);
}

TEST_F(EmulatedCpuTest, AStoreThroughTheVmeAddressReachesThePeersLocalWindowAndTheMemoryBoard) {
    boot(BoardId::kForceIo,
         Program()
             .move_l_to(0xCAFEF00D, cage::peer_dpram_window(BoardId::kServo).base + kOffset)
             .move_l_to(0x0BADBEEF, cage::kMemoryBoardWindow.base + kOffset)
             .monitor_return());
    boot(BoardId::kServo, Program()
                              .move_l_from(iv::kDpramWindowBase + kOffset, 0)
                              .move_l_from(cage::kMemoryBoardWindow.base + kOffset, 1)
                              .monitor_return());
    cpu(BoardId::kForceIo).run(kBudget);
    cpu(BoardId::kServo).run(kBudget);
    ASSERT_EQ(cpu(BoardId::kServo).state(), CpuState::kReturnedToMonitor)
        << cpu(BoardId::kServo).fault();
    EXPECT_EQ(cpu(BoardId::kServo).reg(UC_M68K_REG_D0), 0xCAFEF00Du);
    EXPECT_EQ(cpu(BoardId::kServo).reg(UC_M68K_REG_D1), 0x0BADBEEFu);
    // Nothing reached the force/IO board's own window.
    EXPECT_EQ(load_be32(memory_.dpram(BoardId::kForceIo).bytes(), kOffset), 0u);
}

// The servo board's mailbox rung by its own CPU, its request at the mailbox route's
// level. The handler counts in D2 and clears the doorbell.
Program mailbox_program(unsigned level) {
    namespace mb = iv::mailbox;
    const auto reg = [](unsigned r) { return mb::kLocalBase + mb::kLane.offset_of(r); };
    Program p;
    p.set_vbr(kVectorTable)
        .move_b_to(mb::kVector, reg(mb::reg::kVector))
        .move_b_to(static_cast<std::uint8_t>(mb::kControlEnable | level),
                   reg(mb::reg::kControl))
        .word(0x7400)  // moveq #0, d2
        .move_b_to(mb::kRingValue, cage::local_a16(cage::kMailboxA16Address[0]))
        .delay_loop(100)  // mask 7 (as 'G' leaves it)
        .copy_d2_to(3)
        .set_sr(static_cast<std::uint16_t>(0x2000 | level << 8))  // mask at the level
        .delay_loop(100)
        .copy_d2_to(5)
        .set_sr(static_cast<std::uint16_t>(0x2000 | (level - 1) << 8))  // below it
        .delay_loop(100)
        .copy_d2_to(4)
        .monitor_return();
    return p;
}

TEST_F(EmulatedCpuTest, AMaskedInterruptWaitsAndOneAboveTheMaskIsTakenAndReturns) {
    const unsigned level = cage::kIrqRoutes[1].level;  // the servo's mailbox route
    ASSERT_EQ(cage::kIrqRoutes[1].source, cage::IrqSource::kMailbox);
    ASSERT_EQ(cage::kIrqRoutes[1].board, BoardId::kServo);
    boot(BoardId::kServo, mailbox_program(level));
    // The program's vector table: the monitor's entries (TRAP #15 returns to it), the
    // mailbox's vector to the handler.
    Program table;
    for (unsigned vector = 0; vector < 256; ++vector) {
        table.longword(vector == iv::mailbox::kVector ? kHandler
                                                      : EmulatedCpu::kMonitorRom + 4 * vector);
    }
    cpu(BoardId::kServo).load(kVectorTable, table.bytes());
    Program handler;
    handler
        .word(0x5282)  // addq.l #1, d2
        .move_b_to(
            iv::mailbox::kStatusPending,
            iv::mailbox::kLocalBase + iv::mailbox::kLane.offset_of(iv::mailbox::reg::kStatus))
        .word(0x4E73);  // rte
    cpu(BoardId::kServo).load(kHandler, handler.bytes());

    EmulatedCpu& servo = cpu(BoardId::kServo);
    servo.run(kBudget);
    ASSERT_EQ(servo.state(), CpuState::kReturnedToMonitor) << servo.fault();
    EXPECT_EQ(servo.vbr(), kVectorTable);
    EXPECT_EQ(servo.reg(UC_M68K_REG_D3), 0u);           // mask 7: held
    EXPECT_EQ(servo.reg(UC_M68K_REG_D5), 0u);           // mask at the level: held
    EXPECT_EQ(servo.reg(UC_M68K_REG_D4), 1u);           // below it: taken once, and RTE came back
    EXPECT_EQ(servo.reg(UC_M68K_REG_D1) & 0xFFFF, 0u);  // the loop it interrupted finished
    EXPECT_EQ(servo.stats().exceptions.interrupts_taken, 1u);
    EXPECT_FALSE(cage_.mailbox(BoardId::kServo).irq_asserted());
    EXPECT_EQ(servo.reg(UC_M68K_REG_SR) & 0x0700, (level - 1) << 8);  // RTE restored the mask
}

TEST_F(EmulatedCpuTest, RunStopsAtItsBudgetAndResumesWhereItStopped) {
    // d2 counts passes of a loop: addq.l #1, d2; bra.s back.
    Program loop;
    loop.word(0x7400).word(0x5282).word(0x60FC);
    boot(BoardId::kForceIo, loop);
    EmulatedCpu& cpu = this->cpu(BoardId::kForceIo);
    std::uint64_t used = 0;
    for (int quantum = 0; quantum < 50; ++quantum) {
        const std::uint64_t ran = cpu.run(800);
        EXPECT_GE(ran, 800u);
        EXPECT_LT(ran, 800u + 100u);  // past the budget by at most a block
        used += ran;
    }
    EXPECT_EQ(cpu.state(), CpuState::kRunning);
    const CpuStats& stats = cpu.stats();
    EXPECT_EQ(stats.cycles, used);
    // Every pass charged once: the instruction count is the program's own count.
    const std::uint64_t passes = cpu.reg(UC_M68K_REG_D2);
    EXPECT_GT(passes, 100u);
    EXPECT_EQ(stats.instructions, 1 + 2 * passes);
}

TEST_F(EmulatedCpuTest, AnAccessNoModelAnswersStopsTheCpuNamingItTheAddressAndThePc) {
    // A16 0x0100: no board answers there.
    const std::uint32_t nowhere = cage::local_a16(0x0100);
    boot(BoardId::kLearner, Program().move_l_from(nowhere, 0).monitor_return());
    EmulatedCpu& learner = cpu(BoardId::kLearner);
    learner.run(kBudget);
    EXPECT_EQ(learner.state(), CpuState::kFaulted);
    const std::string& fault = learner.fault();
    EXPECT_NE(fault.find("learner CPU"), std::string::npos) << fault;
    EXPECT_NE(fault.find("0xFFFF0100"), std::string::npos) << fault;
    EXPECT_NE(fault.find("block at 0x00001000"), std::string::npos) << fault;
    // A CPU that faulted runs no more.
    EXPECT_EQ(learner.run(kBudget), 0u);
}

TEST_F(EmulatedCpuTest, AnAccessWhereNothingIsMappedStopsTheCpuToo) {
    boot(BoardId::kServo, Program().move_l_from(0x40000000, 0).monitor_return());
    EmulatedCpu& servo = cpu(BoardId::kServo);
    servo.run(kBudget);
    EXPECT_EQ(servo.state(), CpuState::kFaulted);
    EXPECT_NE(servo.fault().find("0x40000000"), std::string::npos) << servo.fault();
    EXPECT_NE(servo.fault().find("servo CPU"), std::string::npos) << servo.fault();
}

TEST_F(EmulatedCpuTest, AProgramLoadedAgainAtTheSameAddressRunsAsLoaded) {
    EmulatedCpu& servo = cpu(BoardId::kServo);
    boot(BoardId::kServo, Program().word(0x7001).monitor_return());  // moveq #1, d0
    servo.run(kBudget);
    ASSERT_EQ(servo.state(), CpuState::kReturnedToMonitor) << servo.fault();
    ASSERT_EQ(servo.reg(UC_M68K_REG_D0), 1u);
    boot(BoardId::kServo, Program().word(0x7002).monitor_return());  // moveq #2, d0
    servo.run(kBudget);
    ASSERT_EQ(servo.state(), CpuState::kReturnedToMonitor) << servo.fault();
    EXPECT_EQ(servo.reg(UC_M68K_REG_D0), 2u);  // not the first program's translation
}

TEST_F(EmulatedCpuTest, ATrapTheImageDoesNotOwnIsCaughtByTheMonitor) {
    boot(BoardId::kServo, Program().word(0x4E4E));  // trap #14: the monitor's breakpoint
    EmulatedCpu& servo = cpu(BoardId::kServo);
    servo.run(kBudget);
    EXPECT_EQ(servo.state(), CpuState::kMonitorCaughtVector);
    EXPECT_EQ(servo.monitor_vector(), 46u);
}

// moveq #0, d2; moveq #5, d1; 1: addq.l #1, d2; subq.l #1, d1; bne.s 1b; then the monitor.
constexpr std::uint32_t kLoopTop = kProgram + 4;
constexpr std::uint32_t kLoopPasses = 5;
Program counted_loop() {
    return Program()
        .word(0x7400)
        .word(0x7205)
        .word(0x5282)
        .word(0x5381)
        .word(0x66FA)
        .monitor_return();
}

struct WatchHit {
    std::uint32_t d2;
    std::uint64_t cycles;
};

TEST_F(EmulatedCpuTest, AWatchedAddressIsSeenBeforeItsInstructionRunsWithItsBlockCharged) {
    boot(BoardId::kLearner, counted_loop());
    EmulatedCpu& learner = cpu(BoardId::kLearner);
    std::vector<WatchHit> hits;
    learner.watch(kLoopTop, [&](EmulatedCpu& c) {
        hits.push_back({c.reg(UC_M68K_REG_D2), c.stats().cycles});
    });
    std::vector<std::uint64_t> at_start;
    learner.watch(kProgram, [&](EmulatedCpu& c) { at_start.push_back(c.stats().cycles); });
    learner.run(kBudget);
    ASSERT_EQ(learner.state(), CpuState::kReturnedToMonitor) << learner.fault();
    ASSERT_EQ(hits.size(), kLoopPasses);
    ASSERT_EQ(at_start.size(), 1u);
    EXPECT_GT(at_start[0], 0u);  // the first block was charged before its first instruction
    for (std::uint32_t pass = 0; pass < kLoopPasses; ++pass) {
        EXPECT_EQ(hits[pass].d2, pass);  // the addq at the watched address has not run yet
    }
    // From the second pass on, each pass is the loop's own block, charged at its start.
    const std::uint64_t pass_cycles = hits[2].cycles - hits[1].cycles;
    EXPECT_GT(pass_cycles, 0u);
    for (std::uint32_t pass = 2; pass < kLoopPasses; ++pass) {
        EXPECT_EQ(hits[pass].cycles - hits[pass - 1].cycles, pass_cycles);
    }
}

TEST_F(EmulatedCpuTest, AWatchAddedAfterTheCodeRanStillTakes) {
    boot(BoardId::kLearner, counted_loop());
    EmulatedCpu& learner = cpu(BoardId::kLearner);
    learner.run(kBudget);
    ASSERT_EQ(learner.state(), CpuState::kReturnedToMonitor) << learner.fault();
    std::uint32_t hits = 0;
    learner.watch(kLoopTop, [&](EmulatedCpu&) { ++hits; });
    learner.start(kProgram);  // the same code again, translated the first time round
    learner.run(kBudget);
    ASSERT_EQ(learner.state(), CpuState::kReturnedToMonitor) << learner.fault();
    EXPECT_EQ(hits, kLoopPasses);
}

TEST_F(EmulatedCpuTest, ReadLongReadsTheBoardsMemoryBigEndianAndRefusesAnAddressOutsideIt) {
    boot(BoardId::kServo, counted_loop());
    EmulatedCpu& servo = cpu(BoardId::kServo);
    EXPECT_EQ(servo.read_long(kProgram), 0x74007205u);
    servo.load(iv::kDpramWindowBase + kOffset, std::vector<std::uint8_t>{0xDE, 0xAD, 0xBE, 0xEF});
    EXPECT_EQ(servo.read_long(iv::kDpramWindowBase + kOffset), 0xDEADBEEFu);
    try {
        servo.read_long(0x40000000);
        ADD_FAILURE() << "no error";
    } catch (const std::out_of_range& error) {
        EXPECT_NE(std::string(error.what()).find("servo CPU: read at 0x40000000"),
                  std::string::npos)
            << error.what();
    }
}

}  // namespace
}  // namespace mitpar::emulated
