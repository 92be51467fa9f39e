// The virtual cage as a lab's user meets it: every board in its ROM monitor on a
// pseudo-terminal, mitpar-load's real DownloadSession sending each cross-built image over
// its board's pty and starting it, then the consoles read and typed at through the ptys.
// In process and in lockstep: the loader's waiter pumps the cage (one quantum a pump) and
// its timeouts are simulated time, so nothing waits on the clock. The images are the m68k
// build's (./mitpar firmware).
#include "host_sim/emulated/pty_cage.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>

#include "board/cage/cage_table.hpp"
#include "host_sim/plant/presets.hpp"
#include "tests/host_sim/emulated/product_images.hpp"
#include "toolchain/mitpar_load/download_session.hpp"
#include "toolchain/mitpar_load/link.hpp"
#include "toolchain/mitpar_load/serial_port.hpp"
#include "toolchain/srec/reader.hpp"

namespace mitpar::emulated {
namespace {

using engine::kMillisecond;
using engine::SimTime;
using hal::BoardId;
using testing::amplifiers_on;
using ::testing::HasSubstr;
using testing::image_path;
using testing::images_built;
using testing::kBoards;
using testing::learner_heartbeats;

constexpr load::SerialSettings kSerial{9600, 8, load::Parity::kNone, load::FlowControl::kNone};
// How long the loader lets the monitor stay silent, in simulated time.
constexpr std::chrono::milliseconds kLoaderTimeout{500};

bool ready(int fd, short events) {
    pollfd entry{fd, events, 0};
    return ::poll(&entry, 1, 0) == 1 && (entry.revents & events) != 0;
}

// The loader's waiter: pumps the cage until the port is ready or the timeout has passed
// in simulated time.
class CagePump : public load::Waiter {
  public:
    explicit CagePump(PtyCage& cage) : cage_(cage) {}

    bool wait(int fd, short events, std::chrono::milliseconds timeout) override {
        const SimTime end =
            cage_.cage().now() + static_cast<SimTime>(timeout.count()) * kMillisecond;
        while (!ready(fd, events)) {
            if (cage_.cage().now() >= end) {
                return false;
            }
            cage_.pump();
        }
        return true;
    }

  private:
    PtyCage& cage_;
};

// A board's serial line as the test's terminal: what it read so far, and typing.
struct Terminal {
    Terminal(PtyCage& on, BoardId board) : cage(on), port(on.slave_path(board), kSerial) {}

    void take() {
        char buffer[512];
        for (;;) {
            const ssize_t got = ::read(port.fd(), buffer, sizeof buffer);
            if (got <= 0) {
                return;
            }
            seen.append(buffer, static_cast<std::size_t>(got));
        }
    }
    // A pty that is full takes more once the cage has read from it.
    void write(std::string_view bytes) {
        while (!bytes.empty()) {
            const ssize_t written = ::write(port.fd(), bytes.data(), bytes.size());
            if (written > 0) {
                bytes.remove_prefix(static_cast<std::size_t>(written));
            } else if (written < 0 && errno != EAGAIN && errno != EINTR) {
                throw std::runtime_error(std::string("write to the pty: ") + std::strerror(errno));
            } else {
                cage.pump();
                take();
            }
        }
    }

    PtyCage& cage;
    load::SerialPort port;
    std::string seen;
};

// Pumps until `text` has come on the terminal (from where it had read to) or `within`
// has passed in simulated time.
bool pump_until_seen(PtyCage& cage, Terminal& terminal, const std::string& text, SimTime within) {
    const std::size_t from = terminal.seen.size();
    const SimTime end = cage.cage().now() + within;
    for (;;) {
        terminal.take();
        if (terminal.seen.find(text, from) != std::string::npos) {
            return true;
        }
        if (cage.cage().now() >= end) {
            return false;
        }
        cage.pump();
    }
}

TEST(PtyCage, TheLoaderDownloadsEachImageOverItsPtyAndTheConsolesAnswerThere) {
    ASSERT_TRUE(images_built());
    PtyCage cell(plant::preset("coke_can"), 1);
    CagePump pump(cell);
    std::vector<std::unique_ptr<Terminal>> terminals;
    const auto wall_start = std::chrono::steady_clock::now();
    for (const BoardId board : kBoards) {
        SCOPED_TRACE(hal::to_string(board));
        EXPECT_TRUE(cell.cage().in_monitor(board));
        terminals.push_back(std::make_unique<Terminal>(cell, board));
        load::Link link(terminals.back()->port.fd(), pump, kLoaderTimeout);
        const srec::SrecFile file = srec::read_records_file(image_path(board).string());
        std::ostringstream progress;
        const load::MonitorDialogue dialogue;
        load::DownloadSession session(link, dialogue, {kLoaderTimeout, true}, progress);
        const load::LoadSummary summary = session.run(file);
        ASSERT_TRUE(summary.started_at.has_value());
        EXPECT_FALSE(cell.cage().in_monitor(board));
        EXPECT_EQ(cell.cage().cpu(board).state(), CpuState::kRunning)
            << cell.cage().cpu(board).fault();
        EXPECT_EQ(cell.cage().monitor(board)->images_loaded(), 1u);
    }
    const SimTime downloaded_at = cell.cage().now();
    for (const BoardId board : kBoards) {
        Terminal& terminal = *terminals[hal::index_of(board)];
        EXPECT_TRUE(pump_until_seen(cell, terminal,
                                    std::string("MITPAR ") + hal::to_string(board) + " image ",
                                    200 * kMillisecond))
            << hal::to_string(board) << " pty:\n"
            << terminal.seen;
    }
    // The servo turns the amplifiers on once it hears the learner's heartbeat.
    while (!amplifiers_on(cell.cage().cage()) &&
           cell.cage().now() < downloaded_at + 400 * kMillisecond) {
        cell.pump();
    }
    EXPECT_TRUE(amplifiers_on(cell.cage().cage())) << terminals[0]->seen;

    Terminal& learner = *terminals[hal::index_of(BoardId::kLearner)];
    learner.write("status\r");
    EXPECT_TRUE(pump_until_seen(cell, learner, "state: idle", 100 * kMillisecond)) << learner.seen;
    EXPECT_TRUE(pump_until_seen(cell, learner, "heartbeats ", 20 * kMillisecond)) << learner.seen;
    pump_until_seen(cell, learner, "\n", 20 * kMillisecond);
    EXPECT_GT(learner_heartbeats(learner.seen), 0)
        << learner.seen;  // the servo's, through the DPRAM
    for (const BoardId board : kBoards) {
        EXPECT_EQ(cell.cage().cpu(board).state(), CpuState::kRunning)
            << cell.cage().cpu(board).fault();
        EXPECT_EQ(cell.cage().cage().bus(board).bus_error_count(), 0u);
    }
    const double wall_seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();

    // The learner's `exit` leaves its image for the ROM monitor: the prompt again.
    learner.write("exit\r");
    EXPECT_TRUE(pump_until_seen(cell, learner, "Bug>", 100 * kMillisecond)) << learner.seen;
    EXPECT_TRUE(cell.cage().in_monitor(BoardId::kLearner));
    EXPECT_EQ(cell.cage().cpu(BoardId::kLearner).state(), CpuState::kReturnedToMonitor);
    std::printf("pty cage: downloads done at %.0f ms simulated, %.0f ms simulated in %.2f s wall\n",
                static_cast<double>(downloaded_at) / kMillisecond,
                static_cast<double>(cell.cage().now()) / kMillisecond, wall_seconds);
}

// mitpar-load checks every record before it sends it, so a corrupt file comes as a user
// sends one by hand (`LO 0`, then the file's lines to the pty).
TEST(PtyCage, ACorruptRecordSentByHandLeavesTheBoardInItsMonitorWithItsError) {
    ASSERT_TRUE(images_built());
    PtyCage cell(plant::preset("coke_can"), 1);
    Terminal servo(cell, BoardId::kServo);
    std::ifstream file(image_path(BoardId::kServo));
    std::vector<std::string> lines;
    for (std::string line; std::getline(file, line);) {
        if (!line.empty() && line.back() == '\r') {
            line.pop_back();
        }
        lines.push_back(line);
    }
    ASSERT_GT(lines.size(), 3u);
    // The third record's first data digit: its checksum no longer holds.
    std::string& corrupt = lines[2];
    corrupt[10] = corrupt[10] == '0' ? '1' : '0';

    servo.write("LO 0\r");
    for (const std::string& line : lines) {
        servo.write(line + "\r");
        // Let the monitor take it before the pty's buffer fills.
        for (int i = 0; i < 2; ++i) {
            cell.pump();
        }
        servo.take();
    }
    for (int i = 0; i < 20; ++i) {
        cell.pump();
    }
    servo.take();
    EXPECT_THAT(servo.seen, HasSubstr("checksum"));
    EXPECT_THAT(servo.seen, HasSubstr("nothing loaded"));
    // The rest of the file is passed over up to its termination record, then the prompt.
    EXPECT_THAT(servo.seen, ::testing::EndsWith("Bug>"));
    const RomMonitor& monitor = *cell.cage().monitor(BoardId::kServo);
    EXPECT_THAT(monitor.last_error(), HasSubstr("console:3"));
    EXPECT_EQ(monitor.images_loaded(), 0u);
    // G has nothing to start, and the CPU never ran.
    servo.write("G\r");
    EXPECT_TRUE(pump_until_seen(cell, servo, "nothing loaded to start", 10 * kMillisecond))
        << servo.seen;
    for (int i = 0; i < 200; ++i) {
        cell.pump();
    }
    EXPECT_TRUE(cell.cage().in_monitor(BoardId::kServo));
    EXPECT_EQ(cell.cage().cpu(BoardId::kServo).state(), CpuState::kIdle);
    EXPECT_EQ(cell.cage().cpu(BoardId::kServo).stats().cycles, 0u);
}

}  // namespace
}  // namespace mitpar::emulated
