# Any text as Figure 2.5 rows; any bytes as the binary table.
mitpar_add_fuzz_target(table_text_format_fuzz SOURCES table_text_format_fuzz.cpp LIBS mitpar_learner)
mitpar_add_fuzz_target(table_binary_format_fuzz SOURCES table_binary_format_fuzz.cpp
                       LIBS mitpar_learner)
