// The `mitpar-sim cage` binary as a user runs it: it prints one pseudo-terminal per board,
// the boards' monitors answer there, `mitpar-load` downloads the three images over them
// and the assemblies typed at the learner's console run, and it stops with status 0 after
// --seconds of simulated time or on SIGTERM. Nothing waits on the clock: the test blocks
// on the processes' output and on the ptys until they answer.
#include <fcntl.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <poll.h>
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

// A program with its stdout and stderr on pipes: mitpar-sim unless another is named.
class CageProcess {
  public:
    explicit CageProcess(std::vector<std::string> args, const char* program = MITPAR_SIM_PATH) {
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
        args.insert(args.begin(), program);
        std::vector<char*> argv;
        for (std::string& arg : args) {
            argv.push_back(arg.data());
        }
        argv.push_back(nullptr);
        const int spawned = ::posix_spawn(&pid_, program, &actions, nullptr, argv.data(), environ);
        posix_spawn_file_actions_destroy(&actions);
        ::close(out[1]);
        ::close(err[1]);
        out_ = out[0];
        err_ = err[0];
        if (spawned != 0) {
            throw std::runtime_error(std::string("cannot start ") + program + ": " +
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

    // The next line of stdout or stderr, without its newline; empty at end of file.
    std::string stdout_line() { return line_of(out_); }
    std::string stderr_line() { return line_of(err_); }
    // Reads both pipes to their end (a program that writes more than a pipe holds must
    // not block on a reader that waits for its exit), then waits; the exit status.
    int finish(std::string& output) {
        pollfd fds[2] = {{out_, POLLIN, 0}, {err_, POLLIN, 0}};
        int open = 2;
        char buffer[4096];
        while (open > 0 && ::poll(fds, 2, -1) > 0) {
            for (pollfd& fd : fds) {
                if (fd.fd < 0 || fd.revents == 0) {
                    continue;
                }
                const ssize_t got = ::read(fd.fd, buffer, sizeof buffer);
                if (got <= 0) {
                    fd.fd = -1;
                    --open;
                } else {
                    output.append(buffer, static_cast<std::size_t>(got));
                }
            }
        }
        return wait();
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
    static std::string line_of(int fd) {
        std::string line;
        char c = 0;
        while (::read(fd, &c, 1) == 1 && c != '\n') {
            line += c;
        }
        return line;
    }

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

std::string pty_of(const std::string& board_line) {
    return board_line.substr(board_line.find(' ') + 1);
}

TEST(CageCommand, TheLoaderDownloadsEveryImageAndAssembliesTypedAtTheLearnerRun) {
    // A bound in simulated time: a cage whose assemblies never finish ends, and the test
    // fails on its stderr's end instead of waiting for ever.
    CageProcess cage({"cage", "--speed", "max", "--seconds", "600"});
    const std::vector<std::string> lines = board_lines(cage);
    const char* images[] = {"servo", "force_io", "learner"};
    for (int i = 0; i < 3; ++i) {
        const std::string image =
            std::string(MITPAR_M68K_BUILD_DIR "/firmware/") + images[i] + ".srec";
        CageProcess load({"--port", pty_of(lines[i]), image, "--go"}, MITPAR_LOAD_PATH);
        std::string said;
        ASSERT_EQ(load.finish(said), 0) << images[i] << ": " << said;
    }
    const std::string learner = pty_of(lines[2]);
    const int pty = ::open(learner.c_str(), O_RDWR | O_NOCTTY);
    ASSERT_GE(pty, 0) << learner << ": " << std::strerror(errno);
    ASSERT_EQ(::write(pty, "start 2\r", 8), 8);
    // The host's log reader announces each finished assembly on the cage's stderr.
    std::vector<std::string> assemblies;
    while (assemblies.size() < 2) {
        const std::string line = cage.stderr_line();
        ASSERT_FALSE(line.empty()) << "the cage ended before two assemblies finished";
        // A CPU's state changes are announced; only "running" (each download's G) is good.
        if (line.find(" CPU ") != std::string::npos) {
            ASSERT_THAT(line, HasSubstr(" CPU running at ")) << "a CPU left its image";
        }
        if (line.find("mitpar-sim cage: assembly ") == 0) {
            assemblies.push_back(line);
        }
    }
    ::close(pty);
    EXPECT_THAT(assemblies[0], HasSubstr("assembly 1 "));
    EXPECT_THAT(assemblies[1], HasSubstr("assembly 2 "));
    ASSERT_EQ(::kill(cage.pid(), SIGTERM), 0);
    EXPECT_EQ(cage.wait(), 0);
}

}  // namespace
}  // namespace mitpar::sim
