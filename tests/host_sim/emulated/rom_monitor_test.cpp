// The ROM monitor model against the real loader: mitpar-load's DownloadSession on the
// slave side of a pseudo-terminal, the monitor on the master side, driven in lockstep (the
// loader's waiter lets the monitor answer; nothing waits on the clock).
#include "host_sim/emulated/rom_monitor.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <poll.h>
#include <unistd.h>

#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "tests/toolchain/mitpar_load/pty_pair.hpp"
#include "toolchain/mitpar_load/download_session.hpp"
#include "toolchain/mitpar_load/link.hpp"
#include "toolchain/mitpar_load/serial_port.hpp"
#include "toolchain/srec/reader.hpp"
#include "toolchain/srec/writer.hpp"

namespace mitpar::emulated {
namespace {

using ::testing::HasSubstr;

constexpr RomMonitor::LoadableRam kRam{0x10000, 0xE0000};  // above the monitor's 64 KB

// The monitor on the master side of a pty: what the loader wrote goes in, what the
// monitor says goes back, in one write.
class MonitorOnPty : public load::Waiter {
  public:
    MonitorOnPty(int master, RomMonitor& monitor) : master_(master), monitor_(monitor) {}

    void pump() {
        char buffer[512];
        for (;;) {
            pollfd entry{master_, POLLIN, 0};
            if (::poll(&entry, 1, 0) != 1 || (entry.revents & POLLIN) == 0) {
                break;
            }
            const ssize_t got = ::read(master_, buffer, sizeof buffer);
            if (got <= 0) {
                break;
            }
            monitor_.receive(std::string_view(buffer, static_cast<std::size_t>(got)));
        }
        const std::string reply = monitor_.take_output();
        if (!reply.empty() &&
            ::write(master_, reply.data(), reply.size()) != static_cast<ssize_t>(reply.size())) {
            throw std::runtime_error("short write to the pty");
        }
    }
    bool wait(int fd, short events, std::chrono::milliseconds) override {
        pump();
        pollfd entry{fd, events, 0};
        return ::poll(&entry, 1, 0) == 1;
    }

  private:
    int master_;
    RomMonitor& monitor_;
};

srec::Image test_image(std::uint32_t base = 0x10000) {
    srec::Image image;
    std::vector<std::uint8_t> code(300);
    for (std::size_t i = 0; i < code.size(); ++i) {
        code[i] = static_cast<std::uint8_t>(i * 7 + 3);
    }
    image.add(base, code);
    image.add(base + 0x2000, std::vector<std::uint8_t>{0x4E, 0x75});
    image.set_entry(base + 4);
    image.set_header({'s', 'e', 'r', 'v', 'o'});
    return image;
}

class RomMonitorTest : public ::testing::Test {
  protected:
    RomMonitorTest()
        : monitor_({}, kRam,
                   [this](std::uint32_t address, std::span<const std::uint8_t> bytes) {
                       for (std::size_t i = 0; i < bytes.size(); ++i) {
                           ram_[address + static_cast<std::uint32_t>(i)] = bytes[i];
                       }
                   }),
          on_pty_(pty_.master(), monitor_),
          port_(pty_.slave_path(),
                load::SerialSettings{9600, 8, load::Parity::kNone, load::FlowControl::kXonXoff}),
          link_(port_.fd(), on_pty_, std::chrono::milliseconds{2000}) {}

    load::LoadSummary download(const std::string& srec_text, bool go) {
        std::istringstream text(srec_text);
        const srec::SrecFile file = srec::read_records(text, "image.srec");
        load::DownloadSession session(link_, dialogue_, {std::chrono::milliseconds{2000}, go},
                                      progress_);
        return session.run(file);
    }
    std::string download_error(const std::string& srec_text) {
        try {
            download(srec_text, true);
        } catch (const load::LoadError& error) {
            return error.what();
        }
        ADD_FAILURE() << "the download did not fail";
        return {};
    }
    // Types a line at the monitor as a user at a terminal does; returns what it printed.
    std::string type(const std::string& line) {
        monitor_.receive(line + "\r");
        return monitor_.take_output();
    }

    load::MonitorDialogue dialogue_;
    std::map<std::uint32_t, std::uint8_t> ram_;
    RomMonitor monitor_;
    load::PtyPair pty_;
    MonitorOnPty on_pty_;
    load::SerialPort port_;
    load::Link link_;
    std::ostringstream progress_;
};

TEST_F(RomMonitorTest, TheLoaderDownloadsAnImageAndStartsItAtItsEntry) {
    const srec::Image image = test_image();
    const load::LoadSummary summary =
        download(srec::write_srec(image, {srec::AddressWidth::k24, 16}), true);
    EXPECT_EQ(summary.started_at, std::optional<std::uint32_t>(0x10004));
    image.for_each_chunk([&](std::uint32_t address, std::span<const std::uint8_t> bytes) {
        for (std::size_t i = 0; i < bytes.size(); ++i) {
            ASSERT_EQ(ram_[address + static_cast<std::uint32_t>(i)], bytes[i]) << address + i;
        }
    });
    EXPECT_EQ(monitor_.images_loaded(), 1u);
    EXPECT_EQ(monitor_.take_start(), std::optional<std::uint32_t>(0x10004));
    EXPECT_FALSE(monitor_.in_monitor());
}

// mitpar-load checks every record before it sends it, so a corrupt one comes as a user
// sends a file by hand (`cat image.srec > /dev/pts/N` after LO).
TEST_F(RomMonitorTest, ACorruptRecordIsRefusedAndNothingIsWritten) {
    std::string text = srec::write_srec(test_image(), {srec::AddressWidth::k24, 16});
    // The third record's first data digit: its checksum no longer holds.
    std::size_t at = 0;
    for (int line = 0; line < 2; ++line) {
        at = text.find('\n', at) + 1;
    }
    text[at + 10] = text[at + 10] == '0' ? '1' : '0';
    type("LO 0");
    std::string reply;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        reply += type(line);
    }
    EXPECT_THAT(reply, HasSubstr("checksum"));
    EXPECT_THAT(monitor_.last_error(), HasSubstr("nothing loaded"));
    EXPECT_THAT(monitor_.last_error(), HasSubstr("console:3"));
    EXPECT_TRUE(ram_.empty());
    EXPECT_TRUE(monitor_.in_monitor());
    EXPECT_FALSE(monitor_.take_start());
    EXPECT_EQ(monitor_.images_loaded(), 0u);
}

TEST_F(RomMonitorTest, AnImageOutsideRamIsRefusedWithTheRangesNamed) {
    // At 0x8000: in the monitor's own 64 KB.
    const std::string error =
        download_error(srec::write_srec(test_image(0x8000), {srec::AddressWidth::k24, 16}));
    EXPECT_THAT(error, HasSubstr("error"));
    EXPECT_THAT(monitor_.last_error(), HasSubstr("0x00008000"));
    EXPECT_THAT(monitor_.last_error(), HasSubstr("outside the RAM"));
    EXPECT_TRUE(ram_.empty());
    EXPECT_TRUE(monitor_.in_monitor());
}

TEST_F(RomMonitorTest, AtTheTerminalItPromptsEchoesAndExplainsWhatItDoesNotKnow) {
    EXPECT_EQ(type(""), "\r\nBug>");
    const std::string reply = type("HELP");
    EXPECT_THAT(reply, ::testing::StartsWith("HELP\r\n"));
    EXPECT_THAT(reply, HasSubstr("invalid command 'HELP'"));
    EXPECT_THAT(type("G"), HasSubstr("nothing loaded to start"));
    EXPECT_THAT(type("G 10zz"), HasSubstr("invalid address '10zz'"));
    EXPECT_TRUE(monitor_.in_monitor());
    EXPECT_FALSE(monitor_.take_start());
}

TEST_F(RomMonitorTest, AnImageThatReturnsFindsThePromptAndCanBeStartedAgain) {
    download(srec::write_srec(test_image(), {srec::AddressWidth::k24, 16}), false);
    EXPECT_TRUE(monitor_.in_monitor());
    EXPECT_EQ(type("g 10004").substr(0, 9), "g 10004\r\n");
    EXPECT_EQ(monitor_.take_start(), std::optional<std::uint32_t>(0x10004));
    monitor_.receive("ignored while the image runs\r");
    EXPECT_EQ(monitor_.take_output(), "");
    monitor_.reenter();
    EXPECT_THAT(monitor_.take_output(), HasSubstr("Bug>"));
    type("G");
    EXPECT_EQ(monitor_.take_start(), std::optional<std::uint32_t>(0x10004));
}

}  // namespace
}  // namespace mitpar::emulated
