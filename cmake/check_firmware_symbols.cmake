# cmake -DNM=<nm> -DARCHIVE=<lib.a> -P check_firmware_symbols.cmake
# Fails if the archive's objects reference allocation, exceptions or RTTI.
execute_process(COMMAND ${NM} -u ${ARCHIVE} OUTPUT_VARIABLE undefined RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${NM} failed on ${ARCHIVE}")
endif()
execute_process(COMMAND ${NM} ${ARCHIVE} OUTPUT_VARIABLE all)
set(bad "")
string(REGEX MATCHALL "[^\n]*U _?(malloc|calloc|realloc|free|_Znw[jm]|_Zna[jm]|_ZdlPv[^\n]*|_ZdaPv[^\n]*|_ZnwjRKSt9nothrow_t|_ZnwmRKSt9nothrow_t|__cxa_throw|__cxa_allocate_exception|__cxa_begin_catch|__gxx_personality_v0|_Unwind_Resume)\n" hits "${undefined}\n")
list(APPEND bad ${hits})
# typeinfo objects or names, defined or referenced: RTTI is off for firmware code.
string(REGEX MATCHALL "[^\n]* _ZT[IS][^\n]*" rtti "${all}")
list(APPEND bad ${rtti})
if(bad)
  message(FATAL_ERROR "firmware objects reference forbidden symbols:\n${bad}")
endif()
message(STATUS "no heap, exception or RTTI symbols in ${ARCHIVE}")
