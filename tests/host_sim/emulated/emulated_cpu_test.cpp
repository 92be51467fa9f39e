// The emulated CPUs on hand-encoded 68020 programs: shared DPRAM seen through the VME
// addresses and what those accesses cost, interrupts held by the SR mask and taken above
// it, RTE back, STOP, VBR from MOVEC, the run budget, bus errors through the IV-3273's
// time-out and their frames, faults that name the CPU and the address, and the watched
// addresses a host times code between.
#include "host_sim/emulated/emulated_cpu.hpp"

#include <gtest/gtest.h>
#include <unicorn/unicorn.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <stdexcept>
#include <string>
#include <vector>

#include "board/cage/cage_table.hpp"
#include "board/ironics_iv3201a/board_table.hpp"
#include "board/ironics_iv3273/board_table.hpp"
#include "board/ironics_iv3273/system_controller.hpp"
#include "host_sim/emulated/cage_memory.hpp"
#include "host_sim/emulated/memory_wait_states.hpp"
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
// Where a handler leaves what it saw: the board's own DPRAM window, which the test reads
// in the CageMemory.
constexpr std::uint32_t kResultsOffset = 0x200;
constexpr std::uint32_t kResults = iv::kDpramWindowBase + kResultsOffset;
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
    Program& stop(std::uint16_t sr) { return word(0x4E72).word(sr); }
    Program& rte() { return word(0x4E73); }
    // move.w d(sp), (a).l and move.l d(sp), (a).l: a field of the stacked frame.
    Program& frame_word_to(std::uint16_t offset, std::uint32_t address) {
        return word(0x33EF).word(offset).longword(address);
    }
    Program& frame_long_to(std::uint16_t offset, std::uint32_t address) {
        return word(0x23EF).word(offset).longword(address);
    }
    Program& move_l_d0_to(std::uint32_t address) {  // move.l d0, (a).l
        return word(0x23C0).longword(address);
    }
    Program& add_one_to(std::uint32_t address) {  // addq.l #1, (a).l
        return word(0x52B9).longword(address);
    }
    // The IV-3273's bus time-out on, at its 64 us period (code 1), as the servo's init
    // sets it, or off.
    Program& enable_bus_timeout() { return bus_timer_control(board::iv3273::kTimerEnable | 1); }
    Program& disable_bus_timeout() { return bus_timer_control(0); }
    Program& bus_timer_control(std::uint8_t value) {
        namespace sc = board::iv3273;
        return move_b_to(value, board::cage::kSystemControllerConfig.base +
                                    sc::kLane.offset_of(sc::reg::kTimerControl));
    }
    std::uint32_t size() const { return static_cast<std::uint32_t>(bytes_.size()); }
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

    // A vector table at kVectorTable: the monitor's entries but for `own`, which go to
    // kHandler.
    void load_vector_table(BoardId board, std::initializer_list<unsigned> own) {
        Program table;
        for (unsigned vector = 0; vector < 256; ++vector) {
            const bool handled = std::find(own.begin(), own.end(), vector) != own.end();
            table.longword(handled ? kHandler : EmulatedCpu::kMonitorRom + 4 * vector);
        }
        cpu(board).load(kVectorTable, table.bytes());
    }
    // The long word a program stored at kResults + offset.
    std::uint32_t result(BoardId board, std::uint32_t offset) {
        return load_be32(memory_.dpram(board).bytes(), kResultsOffset + offset);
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

// A16 0x0100 and A24 0x400000: no board answers there.
const std::uint32_t kNoA16Board = cage::local_a16(0x0100);
const std::uint32_t kNoA24Board = cage::local_a24(0x400000);

TEST_F(EmulatedCpuTest, WithTheBusTimeOutOffAnAccessNoBoardAnswersHangsAndStopsTheCpu) {
    Program program;
    program.disable_bus_timeout();
    char read_at[48];
    std::snprintf(read_at, sizeof read_at, "PC 0x%08X", kProgram + program.size());
    program.move_l_from(kNoA16Board, 0).monitor_return();
    boot(BoardId::kLearner, program);
    EmulatedCpu& learner = cpu(BoardId::kLearner);
    learner.run(kBudget);
    EXPECT_EQ(learner.state(), CpuState::kFaulted);
    const std::string& fault = learner.fault();
    EXPECT_NE(fault.find("hangs"), std::string::npos) << fault;
    EXPECT_NE(fault.find("learner CPU"), std::string::npos) << fault;
    EXPECT_NE(fault.find("0xFFFF0100"), std::string::npos) << fault;
    EXPECT_NE(fault.find(read_at), std::string::npos) << fault;
    EXPECT_EQ(cage_.system_controller().timeout_count(), 0u);
    EXPECT_EQ(learner.stats().exceptions.bus_errors, 0u);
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

TEST_F(EmulatedCpuTest, ALocalAddressNoDeviceDecodesStopsTheCpuEvenWithTheBusTimeOutOn) {
    boot(BoardId::kServo,
         Program().enable_bus_timeout().move_l_from(iv::kDuartBase + 0x100, 0).monitor_return());
    EmulatedCpu& servo = cpu(BoardId::kServo);
    servo.run(kBudget);
    EXPECT_EQ(servo.state(), CpuState::kFaulted);
    EXPECT_NE(servo.fault().find("0xFFFE0100"), std::string::npos) << servo.fault();
    EXPECT_EQ(servo.stats().exceptions.bus_errors, 0u);
}

// The bus cycle fault frames' fields (MC68020 User's Manual section 6.4, Table 6-5).
constexpr std::uint16_t kFrameSr = 0x00;
constexpr std::uint16_t kFramePc = 0x02;
constexpr std::uint16_t kFrameFormatWord = 0x06;
constexpr std::uint16_t kFrameSsw = 0x0A;
constexpr std::uint16_t kFrameFaultAddress = 0x10;
constexpr std::uint16_t kFrameDataOutput = 0x18;
constexpr std::uint16_t kFrameDataInput = 0x2C;  // the long frame's
// What the vector 2 handler below leaves at kResults.
constexpr std::uint32_t kSeenFormatWord = 0;
constexpr std::uint32_t kSeenPc = 4;
constexpr std::uint32_t kSeenFaultAddress = 8;
constexpr std::uint32_t kSeenSsw = 12;
constexpr std::uint32_t kSeenData = 16;
constexpr std::uint32_t kSeenEntries = 20;
constexpr std::uint32_t kSeenByProgram = 24;  // the program's own store after the fault
constexpr std::uint32_t kSeenSr = 28;
// SSW: DF, RW read, SIZ (long 00, word 10), FC supervisor data (5).
constexpr std::uint32_t kSswLongRead = 0x0100 | 0x0040 | 0x0000 | 5;
constexpr std::uint32_t kSswWordWrite = 0x0100 | 0x0020 | 5;

// Stores the frame's format word, PC, fault address, SSW and the data buffer at
// `data_field`, counts its entries, and returns.
Program bus_error_handler(std::uint16_t data_field) {
    Program handler;
    handler.frame_word_to(kFrameFormatWord, kResults + kSeenFormatWord + 2)
        .frame_long_to(kFramePc, kResults + kSeenPc)
        .frame_long_to(kFrameFaultAddress, kResults + kSeenFaultAddress)
        .frame_word_to(kFrameSsw, kResults + kSeenSsw + 2)
        .frame_long_to(data_field, kResults + kSeenData)
        .frame_word_to(kFrameSr, kResults + kSeenSr + 2)
        .add_one_to(kResults + kSeenEntries)
        .rte();
    return handler;
}

TEST_F(EmulatedCpuTest, AReadNoVmeBoardAnswersIsABusErrorWithTheLongFrameAndTheHandlerReturns) {
    Program program;
    program.set_vbr(kVectorTable).enable_bus_timeout().move_l_from(kNoA16Board, 0);
    // The faulted read finishes on the open bus; the exception comes before the next
    // instruction that touches memory, where execution goes on after the RTE.
    const std::uint32_t resume = kProgram + program.size();
    program.move_l_d0_to(kResults + kSeenByProgram).monitor_return();
    boot(BoardId::kServo, program);
    load_vector_table(BoardId::kServo, {iv::vector::kBusError});
    cpu(BoardId::kServo).load(kHandler, bus_error_handler(kFrameDataInput).bytes());

    EmulatedCpu& servo = cpu(BoardId::kServo);
    servo.run(kBudget);
    ASSERT_EQ(servo.state(), CpuState::kReturnedToMonitor) << servo.fault();
    EXPECT_EQ(result(BoardId::kServo, kSeenEntries), 1u);
    EXPECT_EQ(result(BoardId::kServo, kSeenFormatWord), 0xB008u);  // long frame, vector 2
    EXPECT_EQ(result(BoardId::kServo, kSeenPc), resume);
    EXPECT_EQ(result(BoardId::kServo, kSeenFaultAddress), kNoA16Board);
    EXPECT_EQ(result(BoardId::kServo, kSeenSsw), kSswLongRead);
    EXPECT_EQ(result(BoardId::kServo, kSeenData), 0xFFFFFFFFu);  // what the open bus gave
    EXPECT_EQ(result(BoardId::kServo, kSeenSr) & 0xFF00, 0x2700u);
    EXPECT_EQ(result(BoardId::kServo, kSeenByProgram), 0xFFFFFFFFu);
    EXPECT_EQ(servo.stats().exceptions.bus_errors, 1u);
    EXPECT_EQ(servo.stats().bus_timeouts, 1u);
    // The IV-3273 latched the cycle, as the image's driver reads it back.
    board::iv3273::SystemController<engine::CpuBus> controller(cage_.bus(BoardId::kServo),
                                                               cage::kSystemControllerConfig);
    board::iv3273::BusErrorReport report;
    EXPECT_EQ(controller.read_bus_error(report), hal::Status::kOk);
    EXPECT_TRUE(report.timed_out);
    EXPECT_EQ(report.address, kNoA16Board);
    EXPECT_FALSE(report.write);
    // The cycle lasted the time-out's 64 us.
    EXPECT_GE(servo.stats().wait_cycles, 64 * EmulatedCpu::kClockHz / 1'000'000);
}

TEST_F(EmulatedCpuTest, AWriteNoVmeBoardAnswersIsABusErrorWithTheShortFrameAndItsData) {
    Program program;
    program.set_vbr(kVectorTable)
        .enable_bus_timeout()
        .word(0x33FC)  // move.w #$BEEF, (A24 0x400000).l
        .word(0xBEEF)
        .longword(kNoA24Board);
    const std::uint32_t resume = kProgram + program.size();
    program.move_l_d0_to(kResults + kSeenByProgram).monitor_return();
    boot(BoardId::kForceIo, program);
    load_vector_table(BoardId::kForceIo, {iv::vector::kBusError});
    cpu(BoardId::kForceIo).load(kHandler, bus_error_handler(kFrameDataOutput).bytes());

    EmulatedCpu& force_io = cpu(BoardId::kForceIo);
    force_io.run(kBudget);
    ASSERT_EQ(force_io.state(), CpuState::kReturnedToMonitor) << force_io.fault();
    EXPECT_EQ(result(BoardId::kForceIo, kSeenEntries), 1u);
    EXPECT_EQ(result(BoardId::kForceIo, kSeenFormatWord), 0xA008u);  // short frame, vector 2
    EXPECT_EQ(result(BoardId::kForceIo, kSeenPc), resume);
    EXPECT_EQ(result(BoardId::kForceIo, kSeenFaultAddress), kNoA24Board);
    EXPECT_EQ(result(BoardId::kForceIo, kSeenSsw), kSswWordWrite);
    EXPECT_EQ(result(BoardId::kForceIo, kSeenData), 0xBEEFu);  // the data output buffer
    EXPECT_EQ(cage_.system_controller().timeout_count(), 1u);
}

TEST_F(EmulatedCpuTest, AFaultedInstructionWithAnotherAccessIsTakenBeforeItAndRunsAgainAfterRte) {
    // move.l (no board).l, (results).l: the write is refused, so the instruction has not
    // run; the handler returns once (it faults again) and goes to the monitor the second
    // time.
    Program program;
    program.set_vbr(kVectorTable).enable_bus_timeout();
    const std::uint32_t faulted = kProgram + program.size();
    program.word(0x23F9).longword(kNoA16Board).longword(kResults + kSeenByProgram);
    program.monitor_return();
    boot(BoardId::kServo, program);
    load_vector_table(BoardId::kServo, {iv::vector::kBusError});
    Program handler;
    handler.frame_long_to(kFramePc, kResults + kSeenPc)
        .add_one_to(kResults + kSeenEntries)
        .word(0x0CB9)  // cmpi.l #2, (entries).l
        .longword(2)
        .longword(kResults + kSeenEntries)
        .word(0x6702)  // beq.s past the rte
        .rte()
        .monitor_return();
    cpu(BoardId::kServo).load(kHandler, handler.bytes());

    EmulatedCpu& servo = cpu(BoardId::kServo);
    servo.run(kBudget);
    ASSERT_EQ(servo.state(), CpuState::kReturnedToMonitor) << servo.fault();
    EXPECT_EQ(result(BoardId::kServo, kSeenEntries), 2u);
    EXPECT_EQ(result(BoardId::kServo, kSeenPc), faulted);
    EXPECT_EQ(result(BoardId::kServo, kSeenByProgram), 0u);  // the move never finished
    EXPECT_EQ(servo.stats().bus_timeouts, 2u);
}

TEST_F(EmulatedCpuTest, ABusErrorTheImageLeavesToTheMonitorReturnsThereNamingTheAddress) {
    // VBR stays at the monitor's table, as 'G' leaves it.
    boot(BoardId::kLearner,
         Program().enable_bus_timeout().move_l_from(kNoA16Board, 0).monitor_return());
    EmulatedCpu& learner = cpu(BoardId::kLearner);
    learner.run(kBudget);
    EXPECT_EQ(learner.state(), CpuState::kMonitorCaughtVector);
    EXPECT_EQ(learner.monitor_vector(), iv::vector::kBusError);
    const std::string& fault = learner.fault();
    EXPECT_NE(fault.find("bus error"), std::string::npos) << fault;
    EXPECT_NE(fault.find("learner CPU"), std::string::npos) << fault;
    EXPECT_NE(fault.find("0xFFFF0100"), std::string::npos) << fault;
    EXPECT_NE(fault.find("IV-3273"), std::string::npos) << fault;
}

// The servo program of the mailbox tests, ending in STOP #sr before it copies D2 (the
// handler's count) to D3; the doorbell is rung first if `ring_first`.
Program stop_program(std::uint16_t sr, bool ring_first) {
    namespace mb = iv::mailbox;
    const auto reg = [](unsigned r) { return mb::kLocalBase + mb::kLane.offset_of(r); };
    Program p;
    p.set_vbr(kVectorTable)
        .move_b_to(mb::kVector, reg(mb::reg::kVector))
        .move_b_to(static_cast<std::uint8_t>(mb::kControlEnable | iv::irq_level::kMailbox),
                   reg(mb::reg::kControl))
        .word(0x7400);  // moveq #0, d2
    if (ring_first) {
        p.move_b_to(mb::kRingValue, cage::local_a16(cage::kMailboxA16Address[0]));
    }
    p.stop(sr).copy_d2_to(3).monitor_return();
    return p;
}

void load_mailbox_handler(EmulatedCpu& cpu) {
    Program handler;
    handler
        .word(0x5282)  // addq.l #1, d2
        .move_b_to(
            iv::mailbox::kStatusPending,
            iv::mailbox::kLocalBase + iv::mailbox::kLane.offset_of(iv::mailbox::reg::kStatus))
        .rte();
    cpu.load(kHandler, handler.bytes());
}

TEST_F(EmulatedCpuTest, AStopWaitsWithoutRunningInstructionsUntilAnInterruptAboveItsMask) {
    boot(BoardId::kServo, stop_program(0x2000, false));
    load_vector_table(BoardId::kServo, {iv::mailbox::kVector});
    EmulatedCpu& servo = cpu(BoardId::kServo);
    load_mailbox_handler(servo);

    // The run reaches STOP and waits out the rest of its budget.
    EXPECT_EQ(servo.run(kBudget), kBudget);
    ASSERT_EQ(servo.state(), CpuState::kRunning) << servo.fault();
    EXPECT_TRUE(servo.waiting_for_interrupt());
    const std::uint64_t instructions = servo.stats().instructions;
    const std::uint64_t idle = servo.stats().idle_cycles;
    EXPECT_GT(idle, kBudget / 2);
    // Nothing requested: a run passes at once, its clocks idle.
    constexpr std::uint64_t kQuiet = 10'000;
    EXPECT_EQ(servo.run(kQuiet), kQuiet);
    EXPECT_EQ(servo.stats().instructions, instructions);
    EXPECT_EQ(servo.stats().idle_cycles, idle + kQuiet);
    EXPECT_EQ(servo.reg(UC_M68K_REG_SR) & 0x0700, 0u);  // STOP set the mask

    // Another board rings the servo's mailbox: the next run takes the interrupt.
    cage_.bus(BoardId::kLearner)
        .write8(cage::local_a16(cage::kMailboxA16Address[0]), iv::mailbox::kRingValue);
    servo.run(kBudget);
    ASSERT_EQ(servo.state(), CpuState::kReturnedToMonitor) << servo.fault();
    EXPECT_FALSE(servo.waiting_for_interrupt());
    EXPECT_EQ(servo.reg(UC_M68K_REG_D3), 1u);  // the handler ran, then the code after STOP
    EXPECT_EQ(servo.stats().exceptions.interrupts_taken, 1u);
    EXPECT_EQ(servo.stats().idle_cycles, idle + kQuiet);
}

TEST_F(EmulatedCpuTest, AStopWithTheRequestAlreadyUpTakesItAtOnceAboveItsMaskOnly) {
    // Mask 4 under the mailbox's level 5: taken at once, no clock idle.
    boot(BoardId::kServo, stop_program(0x2400, true));
    load_vector_table(BoardId::kServo, {iv::mailbox::kVector});
    EmulatedCpu& servo = cpu(BoardId::kServo);
    load_mailbox_handler(servo);
    servo.run(kBudget);
    ASSERT_EQ(servo.state(), CpuState::kReturnedToMonitor) << servo.fault();
    EXPECT_EQ(servo.reg(UC_M68K_REG_D3), 1u);
    EXPECT_EQ(servo.stats().idle_cycles, 0u);

    // Mask 5, the request's own level: it waits.
    boot(BoardId::kServo, stop_program(0x2500, true));
    servo.run(kBudget);
    servo.run(kBudget);
    EXPECT_EQ(servo.state(), CpuState::kRunning) << servo.fault();
    EXPECT_TRUE(servo.waiting_for_interrupt());
    EXPECT_EQ(servo.stats().exceptions.interrupts_taken, 0u);
}

// Sixteen long reads from `base` on, then back to the monitor: the clocks of the run.
std::uint64_t sixteen_reads(EmulatedCpu& cpu, std::uint32_t base, std::uint64_t& worst) {
    Program program;
    for (std::uint32_t i = 0; i < 16; ++i) {
        program.move_l_from(base + 4 * i, 0);
    }
    program.monitor_return();
    cpu.load(kProgram, program.bytes());
    cpu.start(kProgram);
    const std::uint64_t worst_before = cpu.stats().worst_case_cycles;
    const std::uint64_t used = cpu.run(kBudget);
    EXPECT_EQ(cpu.state(), CpuState::kReturnedToMonitor) << cpu.fault();
    worst = cpu.stats().worst_case_cycles - worst_before;
    return used;
}

TEST_F(EmulatedCpuTest, ReadsThroughVmeCostTheirBoardsWaitStatesOverLocalReads) {
    EmulatedCpu& servo = cpu(BoardId::kServo);
    std::uint64_t local_worst = 0;
    std::uint64_t peer_worst = 0;
    std::uint64_t board_worst = 0;
    const std::uint64_t local = sixteen_reads(servo, iv::kDpramWindowBase, local_worst);
    const std::uint64_t peer =
        sixteen_reads(servo, cage::peer_dpram_window(BoardId::kLearner).base, peer_worst);
    const std::uint64_t memory_board =
        sixteen_reads(servo, cage::kMemoryBoardWindow.base, board_worst);
    EXPECT_EQ(peer - local, 16 * (wait_states::kVmeDpram - wait_states::kLocalDram));
    EXPECT_EQ(peer_worst - local_worst, 16 * (wait_states::kVmeDpram - wait_states::kLocalDram));
    EXPECT_EQ(memory_board - local, 16 * (wait_states::kVmeMemoryBoard - wait_states::kLocalDram));
    EXPECT_EQ(servo.stats().vme_memory_accesses, 32u);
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
