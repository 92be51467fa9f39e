# hal/: interfaces (time, analog, encoder, digital I/O, parallel port, mailbox, shared
# windows, console, interrupts) and inter-board messaging. Includes nothing of the
# project but itself (the layer rules: docs/architecture.md).
mitpar_firmware_library(mitpar_hal status.cpp board_id.cpp)
add_subdirectory(messaging)
