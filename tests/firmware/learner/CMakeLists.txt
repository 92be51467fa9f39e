mitpar_add_gtest(firmware_learner_test
  SOURCES
    learner_service_test.cpp
    learner_probe_test.cpp
    table_store_test.cpp
    learner_console_test.cpp
  LIBS mitpar_learner_image)

# The image alone in the engine's cage (tests/firmware/image_rig.hpp), linked only.
mitpar_add_gtest(learner_image_test SOURCES learner_image_test.cpp
                 LIBS mitpar_engine $<LINK_ONLY:mitpar_learner_image>)
