# Any words from the JR3 port.
mitpar_add_fuzz_target(jr3_stream_fuzz SOURCES jr3_stream_fuzz.cpp LIBS mitpar_force_io)
# Any characters at force_io's terminal, the image in the simulation's cage.
mitpar_add_fuzz_target(force_io_console_fuzz SOURCES force_io_console_fuzz.cpp
                       LIBS mitpar_engine $<LINK_ONLY:mitpar_force_io_image>)
