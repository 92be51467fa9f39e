mitpar_add_gtest(whedco_encoder_drivers_test SOURCES encoder_card_test.cpp
                 LIBS mitpar_whedco_encoder_drivers mitpar_devices)
