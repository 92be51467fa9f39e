# boot_check: a test image for the boot smoke test. It exercises newlib's maths and
# printf on the 68881, then executes an ILLEGAL instruction for the default handler.
mitpar_add_image(boot_check SOURCES boot_check_main.cpp)
