# srecord's srec_cat cross-checks the writer; the test skips if it is missing.
find_program(MITPAR_SREC_CAT srec_cat)
mitpar_add_gtest(mitpar_srec_test
  SOURCES record_test.cpp reader_test.cpp writer_test.cpp
  LIBS mitpar_srec)
target_compile_definitions(mitpar_srec_test PRIVATE
  MITPAR_SREC_CAT="$<IF:$<BOOL:${MITPAR_SREC_CAT}>,${MITPAR_SREC_CAT},>")
