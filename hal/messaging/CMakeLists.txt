# Inter-board messaging over shared windows (docs/architecture.md): envelopes with CRC, SPSC
# rings, latest-value topics, the shared block directory, doorbell channels. What the
# cell sends over them is firmware/protocol's.
mitpar_firmware_library(mitpar_messaging
  crc32.cpp
  envelope.cpp
  ring.cpp
  topic.cpp
  shared_block.cpp
  channel.cpp)
target_link_libraries(mitpar_messaging PUBLIC mitpar_hal)
