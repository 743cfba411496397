# catalog_headers.cmake fails on a catalog row whose header does not define its type: the
# catalog as `monopod blocks --markdown` prints it, with ActiveSlip's header changed to
# FRANK's, must fail the check, naming the type and the header.
# -DCLI=<monopod> -DROOT=<source tree> -DINCLUDE=<include/monopod> -DOUT=<folder>
cmake_minimum_required(VERSION 3.20)
execute_process(COMMAND ${CLI} blocks --markdown OUTPUT_VARIABLE table RESULT_VARIABLE rc)
string(REPLACE "`robots/slip/active_slip.hpp`" "`robots/frank/frank.hpp`" moved "${table}")
if(NOT rc EQUAL 0 OR moved STREQUAL table)
  message(FATAL_ERROR "monopod blocks --markdown has no row with robots/slip/active_slip.hpp to move")
endif()
file(WRITE ${OUT}/moved_header.md "${moved}")
execute_process(COMMAND ${CMAKE_COMMAND} -DTABLE=${OUT}/moved_header.md -DROOT=${ROOT} -DINCLUDE=${INCLUDE}
                        -P ${CMAKE_CURRENT_LIST_DIR}/catalog_headers.cmake
                RESULT_VARIABLE rc ERROR_VARIABLE err)
string(REGEX REPLACE "[ \n]+" " " err "${err}")
if(rc EQUAL 0 OR NOT err MATCHES "the catalog lists ActiveSlip in robots/frank/frank.hpp, which does not define it")
  message(FATAL_ERROR "a row with the wrong header passed the catalog check (exit ${rc}): ${err}")
endif()
message(STATUS "a row with the wrong header fails the catalog check")
