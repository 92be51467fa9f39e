#include "toolchain/mitpar_load/serial_port.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

namespace mitpar::load {

namespace {

struct BaudRate {
    unsigned baud;
    speed_t constant;
};

constexpr BaudRate kBaudRates[] = {{300, B300},       {600, B600},      {1200, B1200},
                                   {2400, B2400},     {4800, B4800},    {9600, B9600},
                                   {19200, B19200},   {38400, B38400},  {57600, B57600},
                                   {115200, B115200}, {230400, B230400}};

[[noreturn]] void fail_errno(const std::string& what, const std::string& path) {
    throw std::system_error(errno, std::generic_category(), fmt::format("{}: {}", path, what));
}

}  // namespace

speed_t baud_constant(unsigned baud) {
    std::string known;
    for (const BaudRate& rate : kBaudRates) {
        if (rate.baud == baud)
            return rate.constant;
        known += (known.empty() ? "" : ", ") + std::to_string(rate.baud);
    }
    throw std::invalid_argument(
        fmt::format("unsupported baud rate {} (use one of {})", baud, known));
}

termios serial_termios(termios tio, const SerialSettings& settings) {
    if (settings.data_bits != 7 && settings.data_bits != 8)
        throw std::invalid_argument(fmt::format("data bits {} (use 7 or 8)", settings.data_bits));
    cfmakeraw(&tio);
    tio.c_cflag |= CLOCAL | CREAD;
    tio.c_cflag &= ~static_cast<tcflag_t>(CSIZE | CSTOPB | PARENB | PARODD | CRTSCTS);
    tio.c_cflag |= settings.data_bits == 7 ? CS7 : CS8;
    tio.c_iflag &= ~static_cast<tcflag_t>(IXON | IXOFF | IXANY | INPCK | ISTRIP);
    if (settings.parity != Parity::kNone) {
        tio.c_cflag |= PARENB;
        if (settings.parity == Parity::kOdd)
            tio.c_cflag |= PARODD;
        tio.c_iflag |= INPCK;
    }
    if (settings.flow == FlowControl::kRtsCts)
        tio.c_cflag |= CRTSCTS;
    if (settings.flow == FlowControl::kXonXoff)
        tio.c_iflag |= IXON | IXOFF;
    tio.c_cc[VMIN] = 0;
    tio.c_cc[VTIME] = 0;
    const speed_t speed = baud_constant(settings.baud);
    cfsetispeed(&tio, speed);
    cfsetospeed(&tio, speed);
    return tio;
}

void configure_serial(int fd, const SerialSettings& settings, const std::string& path) {
    termios tio{};
    if (tcgetattr(fd, &tio) != 0)
        fail_errno("tcgetattr", path);
    try {
        tio = serial_termios(tio, settings);
    } catch (const std::invalid_argument& error) {
        throw std::invalid_argument(fmt::format("{}: {}", path, error.what()));
    }
    if (tcsetattr(fd, TCSANOW, &tio) != 0)
        fail_errno("tcsetattr", path);
    tcflush(fd, TCIOFLUSH);  // drop anything left over from before we owned the line
}

SerialPort::SerialPort(const std::string& path, const SerialSettings& settings) {
    fd_ = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
    if (fd_ < 0)
        fail_errno("cannot open serial port", path);
    if (tcgetattr(fd_, &saved_) != 0) {
        const int saved_errno = errno;
        ::close(fd_);
        errno = saved_errno;
        fail_errno("not a terminal", path);
    }
    try {
        configure_serial(fd_, settings, path);
    } catch (...) {
        ::close(fd_);
        throw;
    }
}

SerialPort::~SerialPort() {
    tcdrain(fd_);
    tcsetattr(fd_, TCSANOW, &saved_);
    ::close(fd_);
}

}  // namespace mitpar::load
