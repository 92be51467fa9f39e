# Any verified envelope's contents as each of the cell's messages.
mitpar_add_fuzz_target(messages_fuzz SOURCES messages_fuzz.cpp LIBS mitpar_protocol)
