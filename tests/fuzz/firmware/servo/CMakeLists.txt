# Any characters at the servo's terminal, the image in the simulation's cage.
mitpar_add_fuzz_target(servo_console_fuzz SOURCES servo_console_fuzz.cpp
                       LIBS mitpar_engine $<LINK_ONLY:mitpar_servo_image>)
