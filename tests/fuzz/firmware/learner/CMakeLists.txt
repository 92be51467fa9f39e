# Any characters at the learner's terminal: its commands, `set`, `table load`.
mitpar_add_fuzz_target(learner_console_fuzz SOURCES learner_console_fuzz.cpp
                       LIBS mitpar_learner_image)
# Any lines as `table load` rows.
mitpar_add_fuzz_target(table_loader_fuzz SOURCES table_loader_fuzz.cpp LIBS mitpar_learner_image)
# Any words as the memory board's table copies (the learner's restore at boot).
mitpar_add_fuzz_target(table_store_fuzz SOURCES table_store_fuzz.cpp LIBS mitpar_learner_image)
