#pragma once

#include <termios.h>

#include <string>

namespace mitpar::load {

enum class Parity { kNone, kEven, kOdd };
enum class FlowControl { kNone, kRtsCts, kXonXoff };

struct SerialSettings {
    unsigned baud = 9600;
    unsigned data_bits = 8;  // 7 or 8
    Parity parity = Parity::kNone;
    FlowControl flow = FlowControl::kNone;
};

// termios speed constant for a baud rate; throws std::invalid_argument naming it.
speed_t baud_constant(unsigned baud);

// `base` changed to raw mode with the given line settings.
termios serial_termios(termios base, const SerialSettings& settings);

// Raw-mode termios for the monitor dialogue (no echo, no line editing, no CR/LF mapping).
void configure_serial(int fd, const SerialSettings& settings, const std::string& path);

// An open serial port (non-blocking; the link waits with poll). Restores the previous
// termios settings and closes on destruction.
class SerialPort {
  public:
    SerialPort(const std::string& path, const SerialSettings& settings);
    ~SerialPort();
    SerialPort(const SerialPort&) = delete;
    SerialPort& operator=(const SerialPort&) = delete;

    int fd() const { return fd_; }

  private:
    int fd_ = -1;
    termios saved_{};
};

}  // namespace mitpar::load
