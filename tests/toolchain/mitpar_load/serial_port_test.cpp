#include "toolchain/mitpar_load/serial_port.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <system_error>

#include "tests/toolchain/mitpar_load/pty_pair.hpp"

namespace mitpar::load {
namespace {

using ::testing::HasSubstr;

TEST(SerialPort, LineSettingsBecomeRawTermios) {
    termios cooked{};
    cooked.c_lflag = ECHO | ICANON | ISIG;
    cooked.c_iflag = ICRNL | IXON;
    cooked.c_oflag = OPOST | ONLCR;
    termios tio = serial_termios(cooked, {19200, 7, Parity::kOdd, FlowControl::kRtsCts});
    EXPECT_EQ(cfgetospeed(&tio), B19200);
    EXPECT_EQ(cfgetispeed(&tio), B19200);
    EXPECT_EQ(tio.c_cflag & CSIZE, static_cast<tcflag_t>(CS7));
    EXPECT_TRUE(tio.c_cflag & PARENB);
    EXPECT_TRUE(tio.c_cflag & PARODD);
    EXPECT_TRUE(tio.c_iflag & INPCK);
    EXPECT_TRUE(tio.c_cflag & CRTSCTS);
    EXPECT_TRUE(tio.c_cflag & CLOCAL);  // no modem control lines needed to open
    EXPECT_FALSE(tio.c_iflag & (IXON | ICRNL));
    EXPECT_FALSE(tio.c_lflag & (ECHO | ICANON | ISIG));  // the monitor, not the tty, echoes
    EXPECT_FALSE(tio.c_oflag & OPOST);                   // records go out byte for byte

    tio = serial_termios(tio, {9600, 8, Parity::kEven, FlowControl::kXonXoff});
    EXPECT_EQ(tio.c_cflag & CSIZE, static_cast<tcflag_t>(CS8));
    EXPECT_TRUE(tio.c_cflag & PARENB);
    EXPECT_FALSE(tio.c_cflag & (PARODD | CRTSCTS));
    EXPECT_TRUE(tio.c_iflag & IXON);
    EXPECT_TRUE(tio.c_iflag & IXOFF);
    EXPECT_THROW(serial_termios(tio, {9600, 6}), std::invalid_argument);
}

// A pty forces 8 data bits and no parity, so only speed, flow and raw mode show here.
TEST(SerialPort, ConfiguresAnOpenTerminal) {
    PtyPair pty;
    SerialPort port(pty.slave_path(), {38400, 8, Parity::kNone, FlowControl::kXonXoff});
    termios tio{};
    ASSERT_EQ(tcgetattr(port.fd(), &tio), 0);
    EXPECT_EQ(cfgetospeed(&tio), B38400);
    EXPECT_TRUE(tio.c_iflag & IXON);
    EXPECT_FALSE(tio.c_lflag & (ECHO | ICANON));
}

TEST(SerialPort, BadSettingsAndPathsAreNamed) {
    try {
        baud_constant(12345);
        FAIL();
    } catch (const std::invalid_argument& error) {
        EXPECT_THAT(error.what(), HasSubstr("unsupported baud rate 12345 (use one of 300, 600"));
    }
    try {
        SerialPort port("/nonexistent/ttyS9", {});
        FAIL();
    } catch (const std::system_error& error) {
        EXPECT_THAT(error.what(), HasSubstr("/nonexistent/ttyS9: cannot open serial port"));
    }
    EXPECT_THROW(SerialPort("/dev/null", {}), std::system_error);  // not a terminal
}

}  // namespace
}  // namespace mitpar::load
