# The cell's protocol: the message catalogue and its serialisation (messages.hpp), the
# channel plan of the shared blocks (cell_channels.hpp). hal/messaging carries it.
mitpar_firmware_library(mitpar_protocol messages.cpp)
target_link_libraries(mitpar_protocol PUBLIC mitpar_messaging mitpar_hal)
