# Any characters at a board's terminal: the line reader and the command console.
mitpar_add_fuzz_target(command_console_fuzz SOURCES command_console_fuzz.cpp
                       LIBS mitpar_firmware_common)
