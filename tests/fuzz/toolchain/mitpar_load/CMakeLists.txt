# What a ROM monitor answers, as any bytes: the loader's prompt, echo and reply matching.
mitpar_add_fuzz_target(download_session_fuzz SOURCES download_session_fuzz.cpp
                       LIBS mitpar_load_core)
