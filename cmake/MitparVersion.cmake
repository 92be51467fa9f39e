# MITPAR_VERSION_STRING: 'git describe' of the tree being built, for the image banners
# and S-record headers. Given (-D), it is taken as it is: a copy of the tree without its
# git history is built as the version it was copied from.
if(NOT MITPAR_VERSION_STRING)
  execute_process(
    COMMAND git describe --always --dirty --tags
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
    OUTPUT_VARIABLE MITPAR_VERSION_STRING
    OUTPUT_STRIP_TRAILING_WHITESPACE
    ERROR_QUIET)
endif()
if(NOT MITPAR_VERSION_STRING)
  set(MITPAR_VERSION_STRING "${PROJECT_VERSION}-unknown")
endif()
