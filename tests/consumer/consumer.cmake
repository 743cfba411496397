# Installs this build tree to a scratch prefix, then builds and runs tests/consumer against
# the installed package with find_package(monopod 0.2), and compiles a file with the flags
# of the installed pkg-config file. Fails with one line saying which step failed.
# -DBUILD=<build tree> -DSRC=<tests/consumer> -DWORK=<scratch dir> -DCXX=<compiler>
file(REMOVE_RECURSE ${WORK})
set(prefix ${WORK}/prefix)
function(step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "consumer: ${what} failed (${rc}):\n${out}${err}")
  endif()
  message(STATUS "${what}: ${out}")
endfunction()
step("install" ${CMAKE_COMMAND} --install ${BUILD} --prefix ${prefix})
foreach(f include/monopod/monopod.hpp include/monopod/laws/balance/icra_balance.hpp lib/cmake/monopod/monopodConfig.cmake
          lib/cmake/monopod/monopodConfigVersion.cmake share/pkgconfig/monopod.pc bin/monopod)
  if(NOT EXISTS ${prefix}/${f})
    message(FATAL_ERROR "consumer: ${f} is not installed")
  endif()
endforeach()
# The library target needs Eigen and the Boost headers, nothing else.
file(READ ${prefix}/lib/cmake/monopod/monopodTargets.cmake targets)
string(REGEX MATCH "INTERFACE_LINK_LIBRARIES \"([^\"]*)\"" _ "${targets}")
string(REPLACE ";" " " links "${CMAKE_MATCH_1}")
if(NOT links STREQUAL "Eigen3::Eigen Boost::headers")
  message(FATAL_ERROR "consumer: monopod::monopod links '${links}', should be 'Eigen3::Eigen Boost::headers' only")
endif()
step("configure" ${CMAKE_COMMAND} -S ${SRC} -B ${WORK}/build -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH=${prefix})
step("build" ${CMAKE_COMMAND} --build ${WORK}/build)
step("run" ${WORK}/build/balance_one_second)
# A version the package does not offer must be refused.
file(WRITE ${WORK}/v9/CMakeLists.txt "cmake_minimum_required(VERSION 3.22)\nproject(v LANGUAGES CXX)\nfind_package(monopod 9.0 REQUIRED)\n")
execute_process(COMMAND ${CMAKE_COMMAND} -S ${WORK}/v9 -B ${WORK}/v9/build -DCMAKE_PREFIX_PATH=${prefix}
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
if(rc EQUAL 0)
  message(FATAL_ERROR "consumer: find_package(monopod 9.0) succeeded against version 0.2")
endif()
set(ENV{PKG_CONFIG_PATH} ${prefix}/share/pkgconfig)
execute_process(COMMAND pkg-config --cflags monopod RESULT_VARIABLE rc OUTPUT_VARIABLE cflags OUTPUT_STRIP_TRAILING_WHITESPACE)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "consumer: pkg-config --cflags monopod failed")
endif()
separate_arguments(cflags UNIX_COMMAND "${cflags}")
step("pkg-config compile" ${CXX} ${cflags} -fsyntax-only ${SRC}/pkgconfig_check.cpp)
