// A board's terminal for the console fuzz targets: the fuzz input is what the operator
// types, the image's replies are kept (the last kKept characters) for the target to check.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "hal/console.hpp"

namespace mitpar::fuzz {

class ScriptedConsole final : public hal::Console {
  public:
    static constexpr std::size_t kKept = 1 << 16;
    static constexpr std::size_t kRoom = 1 << 16;

    explicit ScriptedConsole(std::string_view typed) : typed_(typed) {}

    void write(const char* text, std::size_t length) override {
        written_ += length;
        output_.append(text, length);
        if (output_.size() > 2 * kKept)
            output_.erase(0, output_.size() - kKept);
    }
    // The line takes everything at once.
    std::size_t room() const override { return kRoom; }
    void service() override {}
    std::uint32_t dropped() const override { return 0; }
    bool drained() const override { return true; }
    bool read_char(char& c) override {
        if (at_ == typed_.size())
            return false;
        c = typed_[at_++];
        return true;
    }

    bool typed_all() const { return at_ == typed_.size(); }
    const std::string& output() const { return output_; }
    std::size_t written() const { return written_; }

  private:
    std::string_view typed_;
    std::size_t at_ = 0;
    std::string output_;
    std::size_t written_ = 0;
};

inline std::string_view as_text(const std::uint8_t* data, std::size_t size) {
    return {reinterpret_cast<const char*>(data), size};
}

}  // namespace mitpar::fuzz
