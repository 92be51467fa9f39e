# MITPAR_VERSION_STRING: 'git describe' of the tree being built, for the image banners.
execute_process(
  COMMAND git describe --always --dirty --tags
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  OUTPUT_VARIABLE MITPAR_VERSION_STRING
  OUTPUT_STRIP_TRAILING_WHITESPACE
  ERROR_QUIET)
if(NOT MITPAR_VERSION_STRING)
  set(MITPAR_VERSION_STRING "${PROJECT_VERSION}-unknown")
endif()
