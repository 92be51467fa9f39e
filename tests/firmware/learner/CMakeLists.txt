mitpar_add_gtest(firmware_learner_test
  SOURCES
    learner_service_test.cpp
    learner_probe_test.cpp
    table_store_test.cpp
    learner_console_test.cpp
  LIBS mitpar_learner_image)
