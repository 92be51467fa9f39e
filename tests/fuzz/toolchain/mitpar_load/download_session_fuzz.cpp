// mitpar-load's monitor-reply matcher on any monitor: a download of a three-record image
// over a socket pair whose far end answers with the fuzz input. The first byte picks the
// dialogue's variant (echoes, acknowledgement, load-done reply, go); the rest is what the
// monitor sends, a 0 byte ending each answer (what arrives in one read). Every outcome is
// a summary or a LoadError (LinkError), and a download it calls good sent every record.
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <sstream>
#include <string>
#include <string_view>

#include "tests/fuzz/fuzz_check.hpp"
#include "toolchain/mitpar_load/download_session.hpp"
#include "toolchain/mitpar_load/link.hpp"
#include "toolchain/srec/reader.hpp"

namespace load = mitpar::load;
namespace srec = mitpar::srec;

namespace {

// S0 "fuzz", 4 bytes at 0x10400, entry 0x10400.
constexpr const char* kImage =
    "S007000066757A7A29\n"
    "S2080104004E714E7570\n"
    "S804010400F6\n";

// The monitor's end: on each wait it takes what the loader wrote and, when the loader
// waits for an answer, sends the next one. No answer left stands for the timeout.
class ScriptedMonitor : public load::Waiter {
  public:
    ScriptedMonitor(int fd, std::string_view answers) : fd_(fd), answers_(answers) {}

    bool wait(int fd, short events, std::chrono::milliseconds) override {
        drain();
        if ((events & POLLIN) != 0 && !readable(fd) && at_ <= answers_.size()) {
            std::size_t end = answers_.find('\0', at_);
            if (end == std::string_view::npos)
                end = answers_.size();
            const std::string_view answer = answers_.substr(at_, end - at_);
            at_ = end + 1;
            if (!answer.empty())
                MITPAR_FUZZ_CHECK(::write(fd_, answer.data(), answer.size()) ==
                                  static_cast<ssize_t>(answer.size()));
        }
        return (events & POLLOUT) != 0 || readable(fd);
    }

  private:
    static bool readable(int fd) {
        pollfd entry{fd, POLLIN, 0};
        return ::poll(&entry, 1, 0) == 1;
    }
    void drain() {
        char buffer[4096];
        ssize_t got = 0;
        while ((got = ::read(fd_, buffer, sizeof buffer)) > 0) {
        }
    }

    int fd_;
    std::string_view answers_;
    std::size_t at_ = 0;
};

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0 || size > 8192)
        return 0;
    const std::uint8_t variant = data[0];
    load::MonitorDialogue dialogue;
    dialogue.command_echo = (variant & 1) != 0;
    dialogue.record_echo = (variant & 2) != 0;
    if ((variant & 4) != 0)
        dialogue.record_ack = "OK";
    if ((variant & 8) != 0)
        dialogue.load_done.clear();
    const bool go = (variant & 16) != 0;
    if ((variant & 32) != 0)
        dialogue.go_command = "G {entry}";

    int ends[2];
    MITPAR_FUZZ_CHECK(::socketpair(AF_UNIX, SOCK_STREAM | SOCK_NONBLOCK, 0, ends) == 0);
    {
        std::istringstream text(kImage);
        const srec::SrecFile file = srec::read_records(text, "fuzz.srec");
        ScriptedMonitor monitor(
            ends[1], std::string_view(reinterpret_cast<const char*>(data) + 1, size - 1));
        load::Link link(ends[0], monitor, std::chrono::milliseconds{2000});
        std::ostringstream progress;
        load::DownloadSession session(link, dialogue, {std::chrono::milliseconds{2000}, go, 4096},
                                      progress);
        try {
            const load::LoadSummary summary = session.run(file);
            MITPAR_FUZZ_CHECK(summary.records == file.records.size());
            MITPAR_FUZZ_CHECK(!go || summary.started_at == 0x10400u);
        } catch (const load::LoadError&) {
        } catch (const load::LinkError&) {
        }
    }
    ::close(ends[0]);
    ::close(ends[1]);
    return 0;
}
