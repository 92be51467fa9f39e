# Any text as an S-record file: every line's syntax, then the file's structure.
mitpar_add_fuzz_target(reader_fuzz SOURCES reader_fuzz.cpp LIBS mitpar_srec)
