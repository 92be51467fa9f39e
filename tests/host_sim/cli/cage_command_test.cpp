// The `mitpar-sim cage` binary as a user runs it: it prints one pseudo-terminal per board,
// the boards' monitors answer there, and it stops with status 0 after --seconds of
// simulated time or on SIGTERM. Nothing waits on the clock: the test blocks on the
// process's output and on the pty until they answer.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstring>
#include <regex>
#include <set>
#include <string>
#include <vector>

extern char** environ;

namespace mitpar::sim {
namespace {

using ::testing::HasSubstr;

// mitpar-sim with its stdout and stderr on pipes.
class CageProcess {
  public:
    explicit CageProcess(std::vector<std::string> args) {
        int out[2];
        int err[2];
        if (::pipe(out) != 0 || ::pipe(err) != 0) {
            throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
        }
        posix_spawn_file_actions_t actions;
        posix_spawn_file_actions_init(&actions);
        posix_spawn_file_actions_adddup2(&actions, out[1], STDOUT_FILENO);
        posix_spawn_file_actions_adddup2(&actions, err[1], STDERR_FILENO);
        posix_spawn_file_actions_addclose(&actions, out[0]);
        posix_spawn_file_actions_addclose(&actions, err[0]);
        args.insert(args.begin(), MITPAR_SIM_PATH);
        std::vector<char*> argv;
        for (std::string& arg : args) {
            argv.push_back(arg.data());
        }
        argv.push_back(nullptr);
        const int spawned =
            ::posix_spawn(&pid_, MITPAR_SIM_PATH, &actions, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&actions);
        ::close(out[1]);
        ::close(err[1]);
        out_ = out[0];
        err_ = err[0];
        if (spawned != 0) {
            throw std::runtime_error(std::string("cannot start " MITPAR_SIM_PATH ": ") +
                                     std::strerror(spawned));
        }
    }
    ~CageProcess() {
        if (pid_ > 0) {
            ::kill(pid_, SIGKILL);
            ::waitpid(pid_, nullptr, 0);
        }
        ::close(out_);
        ::close(err_);
    }

    // The next line of stdout, without its newline; empty at end of file.
    std::string stdout_line() {
        std::string line;
        char c = 0;
        while (::read(out_, &c, 1) == 1 && c != '\n') {
            line += c;
        }
        return line;
    }
    // Waits for the exit; the exit status, or -1 if it did not exit normally.
    int wait() {
        int status = 0;
        ::waitpid(pid_, &status, 0);
        pid_ = -1;
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    }
    std::string all_stderr() {
        std::string text;
        char buffer[512];
        for (ssize_t got; (got = ::read(err_, buffer, sizeof buffer)) > 0;) {
            text.append(buffer, static_cast<std::size_t>(got));
        }
        return text;
    }
    pid_t pid() const { return pid_; }

  private:
    pid_t pid_ = -1;
    int out_ = -1;
    int err_ = -1;
};

std::vector<std::string> board_lines(CageProcess& cage) {
    std::vector<std::string> lines;
    for (int i = 0; i < 3; ++i) {
        lines.push_back(cage.stdout_line());
    }
    return lines;
}

TEST(CageCommand, PrintsAPtyPerBoardAndStopsAfterItsSimulatedSeconds) {
    CageProcess cage({"cage", "--speed", "max", "--seconds", "1"});
    const std::vector<std::string> lines = board_lines(cage);
    const char* names[] = {"servo", "force_io", "learner"};
    std::set<std::string> paths;
    for (int i = 0; i < 3; ++i) {
        std::smatch match;
        ASSERT_TRUE(std::regex_match(lines[i], match, std::regex("([a-z_]+) (/dev/pts/[0-9]+)")))
            << lines[i];
        EXPECT_EQ(match[1].str(), names[i]);
        paths.insert(match[2].str());
    }
    EXPECT_EQ(paths.size(), 3u);
    EXPECT_EQ(cage.wait(), 0);
    EXPECT_THAT(cage.all_stderr(), HasSubstr("ran 1 s simulated"));
}

TEST(CageCommand, TheMonitorAnswersOnItsPtyAndSigtermStopsItWithStatusZero) {
    CageProcess cage({"cage", "--speed", "max"});
    const std::vector<std::string> lines = board_lines(cage);
    const std::string learner = lines[2].substr(lines[2].find(' ') + 1);
    const int pty = ::open(learner.c_str(), O_RDWR | O_NOCTTY);
    ASSERT_GE(pty, 0) << learner << ": " << std::strerror(errno);
    ASSERT_EQ(::write(pty, "\r", 1), 1);
    std::string seen;
    char c = 0;
    while (seen.find("Bug>") == std::string::npos && ::read(pty, &c, 1) == 1) {
        seen += c;
    }
    ::close(pty);
    EXPECT_THAT(seen, HasSubstr("Bug>"));
    ASSERT_EQ(::kill(cage.pid(), SIGTERM), 0);
    EXPECT_EQ(cage.wait(), 0);
    EXPECT_THAT(cage.all_stderr(), HasSubstr("stopped by SIGTERM"));
}

}  // namespace
}  // namespace mitpar::sim
