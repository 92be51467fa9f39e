#include "toolchain/mitpar_load/download_session.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <memory>
#include <sstream>

#include "tests/toolchain/mitpar_load/fake_monitor.hpp"
#include "tests/toolchain/mitpar_load/pty_pair.hpp"
#include "toolchain/mitpar_load/serial_port.hpp"
#include "toolchain/srec/writer.hpp"

namespace mitpar::load {
namespace {

using ::testing::HasSubstr;
using ::testing::StartsWith;

srec::Image test_image() {
    srec::Image image;
    std::vector<std::uint8_t> code(70);
    for (std::size_t i = 0; i < code.size(); ++i)
        code[i] = static_cast<std::uint8_t>(i * 13 + 1);
    image.add(0x4000, code);
    image.add(0x6000, std::vector<std::uint8_t>{0x4E, 0x75});
    image.set_entry(0x4004);
    image.set_header({'s', 'e', 'r', 'v', 'o'});
    return image;
}

// A download over a real pty and the real termios/poll code, driven in lockstep with
// an in-process fake monitor.
class DownloadSessionTest : public ::testing::Test {
  protected:
    void start(FakeMonitorScript script, const MonitorDialogue& dialogue = {}) {
        dialogue_ = dialogue;
        monitor_ = std::make_unique<FakeMonitor>(pty_.master(), std::move(script));
        waiter_ = std::make_unique<PumpingWaiter>(*monitor_);
        port_ = std::make_unique<SerialPort>(
            pty_.slave_path(), SerialSettings{9600, 8, Parity::kNone, FlowControl::kXonXoff});
        link_ = std::make_unique<Link>(port_->fd(), *waiter_, std::chrono::milliseconds{2000});
        // A leading blank line makes file lines differ from record numbers.
        std::istringstream text("\n" + srec::write_srec(image_, {srec::AddressWidth::k24, 16}));
        file_ = srec::read_records(text, "image.srec");
    }

    LoadSummary run(bool go = false) {
        DownloadSession session(*link_, dialogue_, {std::chrono::milliseconds{2000}, go},
                                progress_);
        return session.run(file_);
    }

    std::string error_of_run() {
        try {
            run();
        } catch (const LoadError& error) {
            return error.what();
        }
        ADD_FAILURE() << "the download did not fail";
        return {};
    }

    std::string record_where(std::size_t number) const {
        return "image.srec:" + std::to_string(file_.records[number - 1].line) + ": record " +
               std::to_string(number) + " of " + std::to_string(file_.records.size());
    }

    const srec::Image image_ = test_image();
    PtyPair pty_;
    MonitorDialogue dialogue_;
    std::unique_ptr<FakeMonitor> monitor_;
    std::unique_ptr<PumpingWaiter> waiter_;
    std::unique_ptr<SerialPort> port_;
    std::unique_ptr<Link> link_;
    srec::SrecFile file_;
    std::ostringstream progress_;
};

TEST_F(DownloadSessionTest, FullDownloadLoadsTheImageAndStartsIt) {
    start({});
    const LoadSummary summary = run(/*go=*/true);
    EXPECT_EQ(summary.records, file_.records.size());
    EXPECT_EQ(summary.data_bytes, image_.size_bytes());
    EXPECT_EQ(summary.started_at, 0x4004u);
    EXPECT_EQ(monitor_->memory(), [&] {
        srec::Image loaded = image_;
        loaded.set_header({});  // the fake monitor ignores S0
        return loaded;
    }());
    EXPECT_EQ(monitor_->go_command(), "G");
    EXPECT_EQ(waiter_->timeouts(), 0);  // paced by echoes, never by waiting out a timeout
    const std::string total = std::to_string(file_.records.size());
    EXPECT_THAT(progress_.str(), HasSubstr(total + "/" + total + " records, 72/72 bytes\n"));
}

TEST_F(DownloadSessionTest, MonitorChecksumErrorStopsTheTransfer) {
    FakeMonitorScript script;
    script.reject_record = 3;
    start(script);
    EXPECT_EQ(error_of_run(),
              record_where(3) + ": the monitor replied \"S-Record Checksum Error\"");
    EXPECT_EQ(monitor_->records_received(), 3u);
    EXPECT_TRUE(monitor_->lines_after_rejection().empty());
    EXPECT_FALSE(monitor_->go_command());
}

TEST_F(DownloadSessionTest, MonitorThatNeverPromptsTimesOutClearly) {
    FakeMonitorScript script;
    script.silent = true;
    start(script);
    EXPECT_EQ(error_of_run(),
              "no prompt: the monitor sent nothing within 2000 ms of each of 3 wake-ups (expected "
              "\"Bug>\"); check the port, cable, baud rate and that the board is in its monitor");
    EXPECT_EQ(monitor_->wake_ups(), 3);
    EXPECT_EQ(waiter_->timeouts(), 3);
    EXPECT_EQ(monitor_->records_received(), 0u);
}

TEST_F(DownloadSessionTest, WrongPromptIsReportedAndNothingIsLoaded) {
    FakeMonitorScript script;
    script.prompt = "IRONICS> ";
    start(script);
    const std::string error = error_of_run();
    EXPECT_THAT(error, StartsWith("wrong prompt: expected \"Bug>\", the monitor sent "
                                  "\"\\r\\nIRONICS> "));
    EXPECT_THAT(error, HasSubstr("set 'prompt' in a --monitor file"));
    EXPECT_EQ(monitor_->records_received(), 0u);
}

TEST_F(DownloadSessionTest, GarbledEchoIsReportedWithTheRecordLine) {
    FakeMonitorScript script;
    script.garble_echo = 2;
    start(script);
    EXPECT_THAT(error_of_run(), StartsWith(record_where(2) + ": echo mismatch: sent \"S2"));
    EXPECT_EQ(monitor_->records_received(), 2u);
    EXPECT_TRUE(monitor_->lines_after_rejection().empty());
}

TEST_F(DownloadSessionTest, MonitorSilentAfterTheLastRecordIsReported) {
    FakeMonitorScript script;
    MonitorDialogue dialogue;
    dialogue.load_done = "LOADED";  // the fake only prints its prompt
    start(script, dialogue);
    EXPECT_THAT(
        error_of_run(),
        HasSubstr(": after the last record: no load-done reply (\"LOADED\") within 2000 ms"));
}

// Another monitor style, as a lab engineer would describe it in a --monitor file:
// no echo, an explicit acknowledgement per record, a go command taking the entry.
TEST_F(DownloadSessionTest, AcknowledgementPacedDialogueFromTomlTable) {
    const MonitorDialogue dialogue = parse_dialogue(R"(
        name = "ack-monitor"
        prompt = "IRONICS>"
        load_command = "LO 0"
        go_command = "GO {entry}"
        record_echo = false
        record_ack = "+\r\n"
        load_done = "IRONICS>"
    )",
                                                    "ack.toml");
    FakeMonitorScript script;
    script.prompt = "IRONICS>";
    script.echo = false;
    script.record_ack = "+\r\n";
    start(script, dialogue);
    EXPECT_EQ(run(/*go=*/true).records, file_.records.size());
    EXPECT_EQ(monitor_->go_command(), "GO 4004");
    EXPECT_EQ(monitor_->memory().size_bytes(), image_.size_bytes());
}

TEST_F(DownloadSessionTest, AcknowledgementPacedRejectionStopsAtOnce) {
    MonitorDialogue dialogue;
    dialogue.record_echo = false;
    dialogue.record_ack = "+";
    FakeMonitorScript script;
    script.echo = false;
    script.record_ack = "+";
    script.reject_record = 1;
    start(script, dialogue);
    EXPECT_EQ(error_of_run(),
              record_where(1) + ": the monitor replied \"S-Record Checksum Error\"");
    EXPECT_EQ(monitor_->records_received(), 1u);
    EXPECT_TRUE(monitor_->lines_after_rejection().empty());
}

TEST(ExpandCommand, ReplacesEntryPlaceholder) {
    EXPECT_EQ(expand_command("G", std::nullopt), "G");
    EXPECT_EQ(expand_command("GO {entry}", 0x80001000u), "GO 80001000");
    EXPECT_THROW(expand_command("GO {entry}", std::nullopt), LoadError);
}

}  // namespace
}  // namespace mitpar::load
