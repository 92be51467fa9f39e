# The three images as applications, each alone in the engine's cage with the test
# standing in for the other boards. The images are linked only (their firmware compile
# rules are not the host test's), as the engine links the drivers.
mitpar_add_gtest(cell_images_test
  SOURCES servo_image_test.cpp force_io_image_test.cpp learner_image_test.cpp
  LIBS mitpar_engine $<LINK_ONLY:mitpar_servo_image> $<LINK_ONLY:mitpar_force_io_image>
       $<LINK_ONLY:mitpar_learner_image>)
