# Precompiled headers for the programs, libraries and tests built in this tree (never
# imposed on the library's users: the INTERFACE target carries none).
#
# Every translation unit here parses the standard library, Eigen and the core headers
# (<monopod/monopod.hpp>) before its own code. monopod_apply_pch() (called once, at the end
# of the top-level CMakeLists.txt) gives every C++ target of the tree a precompiled header
# of those, shared by all targets compiled alike: one variant per set of options GCC's
# header must be built with (a variant is compiled once, about 10 CPU s):
#   - position-independent targets (the scenario and CLI libraries the Python module
#     links) get a -fPIC variant: GCC rejects a header precompiled with another setting;
#   - a target's property MONOPOD_PCH_OPTIONS lists compile options that change what the
#     header means; the variant is precompiled with them and the target compiled with them:
#     the allocation tests' -UNDEBUG -DEIGEN_RUNTIME_NO_MALLOC (Eigen's malloc check armed,
#     tests/support/eigen_no_malloc.hpp), the CLI's -O1 (apps/monopod/CMakeLists.txt:
#     functions GCC reads from a header precompiled at -O3 keep -O3, which made run.cpp
#     compile in 65.9 CPU s instead of 34.1 s).
# Not given one: the examples (they show what a user's build costs), the fuzz targets and
# targets with the property MONOPOD_NO_PCH. -Winvalid-pch turns a header GCC cannot use
# into a warning instead of a silent full parse.
#
# Measured (CPU s of one compile, the same command with and without the header, on the
# loaded build machine): frank_hopping/simulation.cpp 24.6 against 29.1,
# springy_leg/simulation.cpp 32.8 / 34.2, tests/scenario/test_balance_loop_alloc.cpp
# 12.4 / 16.3, bench/bench_closed_loop.cpp 11.8 / 12.9, frank_step_length/test.cpp
# 17.5 / 18.1.
option(MONOPOD_PCH "Precompile the standard library, Eigen and the core headers for the targets built here" ON)

set(MONOPOD_PCH_HEADERS
    <algorithm> <array> <cmath> <cstdio> <functional> <limits> <optional> <string> <string_view>
    <tuple> <type_traits> <utility> <vector>
    <Eigen/Core> <Eigen/LU> <Eigen/Cholesky>
    <monopod/monopod.hpp>)

# The variant `name`: PIC or not, compiled with `options`.
function(monopod_pch_variant name pic options)
  if(TARGET ${name})
    return()
  endif()
  file(WRITE ${CMAKE_BINARY_DIR}/monopod_pch/${name}.cpp "// the precompiled header's own translation unit\n")
  add_library(${name} OBJECT ${CMAKE_BINARY_DIR}/monopod_pch/${name}.cpp)
  # -Wpedantic changes the predefined macros (__cpp_runtime_arrays): the same warnings as
  # the targets that use it.
  target_link_libraries(${name} PRIVATE monopod::monopod monopod_warnings)
  target_precompile_headers(${name} PRIVATE ${MONOPOD_PCH_HEADERS})
  set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ${pic})
  target_compile_options(${name} PRIVATE ${options})
endfunction()

function(monopod_pch_collect dir out)
  get_property(targets DIRECTORY ${dir} PROPERTY BUILDSYSTEM_TARGETS)
  get_property(subdirs DIRECTORY ${dir} PROPERTY SUBDIRECTORIES)
  foreach(sub IN LISTS subdirs)
    monopod_pch_collect(${sub} more)
    list(APPEND targets ${more})
  endforeach()
  set(${out} ${targets} PARENT_SCOPE)
endfunction()

function(monopod_apply_pch)
  if(NOT MONOPOD_PCH OR MONOPOD_FUZZ)
    return()
  endif()
  monopod_pch_collect(${PROJECT_SOURCE_DIR} targets)
  foreach(t IN LISTS targets)
    get_target_property(type ${t} TYPE)
    if(NOT type MATCHES "^(EXECUTABLE|STATIC_LIBRARY|SHARED_LIBRARY|MODULE_LIBRARY|OBJECT_LIBRARY)$")
      continue()
    endif()
    get_target_property(dir ${t} SOURCE_DIR)
    get_target_property(skip ${t} MONOPOD_NO_PCH)
    if(skip OR dir MATCHES "^${PROJECT_SOURCE_DIR}/examples" OR t MATCHES "^monopod_pch")
      continue()
    endif()
    get_target_property(pic ${t} POSITION_INDEPENDENT_CODE)
    if(pic OR type MATCHES "^(SHARED|MODULE)_LIBRARY$")
      set(pic ON)
    else()
      set(pic OFF)
    endif()
    get_target_property(options ${t} MONOPOD_PCH_OPTIONS)
    if(NOT options)
      set(options "")
    endif()
    string(MD5 key "${pic};${options}")
    string(SUBSTRING ${key} 0 8 key)
    set(pch monopod_pch_${key})
    monopod_pch_variant(${pch} ${pic} "${options}")
    get_target_property(own ${t} COMPILE_OPTIONS)
    foreach(o IN LISTS options)
      if(NOT o IN_LIST own)
        target_compile_options(${t} PRIVATE ${o})
      endif()
    endforeach()
    target_precompile_headers(${t} REUSE_FROM ${pch})
    target_compile_options(${t} PRIVATE -Winvalid-pch)
  endforeach()
endfunction()
