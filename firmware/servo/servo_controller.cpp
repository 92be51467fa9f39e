#include "firmware/servo/servo_controller.hpp"

#include "firmware/servo/servo_controller_impl.hpp"

namespace mitpar::firmware::servo {

template class BasicServoController<hal::EncoderBank, hal::AnalogOutput, hal::DigitalIo>;

}  // namespace mitpar::firmware::servo
