# isr_check: a test image for the boot smoke test. It runs the servo's tick (the MVME340
# timer) through both interrupt entries while the background holds values in the 68881,
# then takes a breakpoint through the safe-state chain to the monitor.
mitpar_add_image(isr_check SOURCES isr_check_main.cpp LIBS mitpar_mvme340_drivers)
