#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>

namespace mitpar::srec {

// Bad S-record input. what() reads "file:line: problem" so editors can jump to it.
class SrecError : public std::runtime_error {
  public:
    SrecError(std::string file, std::size_t line, const std::string& problem)
        : std::runtime_error(file + ":" + std::to_string(line) + ": " + problem),
          file_(std::move(file)),
          line_(line),
          problem_(problem) {}

    const std::string& file() const { return file_; }
    std::size_t line() const { return line_; }
    const std::string& problem() const { return problem_; }

  private:
    std::string file_;
    std::size_t line_;
    std::string problem_;
};

}  // namespace mitpar::srec
