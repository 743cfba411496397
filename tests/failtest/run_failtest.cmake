# Runs one compile-fail test: SRC must compile cleanly as written and must fail to compile
# with -DMONOPOD_FAILTEST, with exactly one error whose text matches EXPECT and whose
# note names NAMES (the offending block and signal).
separate_arguments(flags UNIX_COMMAND "${FLAGS}")
execute_process(COMMAND ${CXX} -std=c++20 -fsyntax-only ${flags} ${SRC}
                RESULT_VARIABLE ok_rc ERROR_VARIABLE ok_err)
if(NOT ok_rc EQUAL 0)
  message(FATAL_ERROR "control build of ${SRC} (without MONOPOD_FAILTEST) failed:\n${ok_err}")
endif()
execute_process(COMMAND ${CXX} -std=c++20 -fsyntax-only ${flags} -DMONOPOD_FAILTEST ${SRC}
                RESULT_VARIABLE rc ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "${SRC} compiled with MONOPOD_FAILTEST but must not")
endif()
string(REPLACE ";" "," err_no_semicolons "${err}")  # a ; would split the CMake list
string(REGEX MATCHALL "error: [^\n]*" errors "${err_no_semicolons}")
list(LENGTH errors n_errors)
if(NOT n_errors EQUAL 1)
  message(FATAL_ERROR "expected exactly one error, got ${n_errors}: ${errors}\n${err}")
endif()
list(GET errors 0 the_error)
if(NOT the_error MATCHES "${EXPECT}")
  message(FATAL_ERROR "the error is not the intended one.\nexpected: ${EXPECT}\ngot: ${the_error}")
endif()
foreach(name IN LISTS NAMES)
  string(FIND "${err}" "${name}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "the diagnostic does not name ${name}:\n${err}")
  endif()
endforeach()
message(STATUS "${the_error}")
