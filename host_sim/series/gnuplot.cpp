#include "host_sim/series/gnuplot.hpp"

#include <spawn.h>
#include <sys/wait.h>

#include <cerrno>
#include <cstring>

extern char** environ;

namespace mitpar::series {

int run_gnuplot(const std::vector<std::string>& args) {
    std::vector<char*> argv;
    std::string name = "gnuplot";
    argv.push_back(name.data());
    std::vector<std::string> copies = args;
    for (std::string& a : copies) {
        argv.push_back(a.data());
    }
    argv.push_back(nullptr);
    pid_t pid = 0;
    const int err = posix_spawnp(&pid, "gnuplot", nullptr, nullptr, argv.data(), environ);
    if (err != 0) {
        errno = err;
        return -1;
    }
    int status = 0;
    while (waitpid(pid, &status, 0) < 0) {
        if (errno != EINTR) {
            return -1;
        }
    }
    return WIFEXITED(status) ? WEXITSTATUS(status) : 128;
}

bool gnuplot_available() {
    return run_gnuplot({"-e", "exit"}) == 0;
}

std::string gnuplot_quoted(const std::string& text) {
    std::string out = "'";
    for (char c : text) {
        out += c == '\'' ? "''" : std::string(1, c);
    }
    return out + "'";
}

std::string png_terminal(int width, int height) {
    const std::string size = std::to_string(width) + "," + std::to_string(height);
    return "if (strstrt(GPVAL_TERMINALS, \"pngcairo\") > 0) {\n"
           "    set terminal pngcairo size " +
           size +
           "\n"
           "} else {\n"
           "    set terminal png size " +
           size + "\n}\n";
}

void run_gnuplot_script(const std::filesystem::path& script) {
    const int status = run_gnuplot({script.string()});
    if (status < 0) {
        throw PlotError(std::string("cannot run gnuplot (") + std::strerror(errno) +
                        "); install gnuplot-nox, or the CSV files hold the same data");
    }
    if (status != 0) {
        throw PlotError("gnuplot failed on " + script.string() + " (exit " +
                        std::to_string(status) + ")");
    }
}

}  // namespace mitpar::series
