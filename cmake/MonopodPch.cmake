# Precompiled headers for the programs, libraries and tests built in this tree (never
# imposed on the library's users: the INTERFACE target carries none).
#
# Every translation unit here parses the standard library, Eigen and the core headers
# (<monopod/monopod.hpp>) before its own code. monopod_apply_pch() (called once, at the end
# of the top-level CMakeLists.txt) gives every C++ target of the tree one shared
# precompiled header of those, compiled once per variant:
#   monopod_pch       the default;
#   monopod_pch_pic   for position-independent targets (the scenario and CLI libraries
#                     the Python module links): GCC rejects a header precompiled with
#                     another -fPIC setting;
#   monopod_pch_alloc for the allocation tests (label alloc), which arm Eigen's run-time
#                     malloc check and keep assertions on (tests/support/eigen_no_malloc.hpp):
#                     the header is precompiled with the same -UNDEBUG and
#                     EIGEN_RUNTIME_NO_MALLOC, and the tests compile with them.
# Not given one: the examples (they show what a user's build costs), the fuzz targets and
# targets marked with the property MONOPOD_NO_PCH. -Winvalid-pch makes a header GCC cannot
# use a warning instead of a silent full parse.
#
# Measured (bench/README.md, "Compile time per translation unit"): with the core in the
# header, scenarios/springy_leg/simulation.cpp compiles in 35.7 CPU s instead of 45.8 s
# on the loaded build machine (Eigen and the standard library alone: 39.7 s).
option(MONOPOD_PCH "Precompile the standard library, Eigen and the core headers for the targets built here" ON)

set(MONOPOD_PCH_HEADERS
    <algorithm> <array> <cmath> <cstdio> <functional> <limits> <optional> <string> <string_view>
    <tuple> <type_traits> <utility> <vector>
    <Eigen/Core> <Eigen/LU> <Eigen/Cholesky>
    <monopod/monopod.hpp>)

# The options a variant's users compile with (and the header itself).
set(monopod_pch_alloc_options -UNDEBUG -DEIGEN_RUNTIME_NO_MALLOC)

function(monopod_pch_variant name)
  if(TARGET ${name})
    return()
  endif()
  file(WRITE ${CMAKE_BINARY_DIR}/monopod_pch/${name}.cpp "// the precompiled header's own translation unit\n")
  add_library(${name} OBJECT ${CMAKE_BINARY_DIR}/monopod_pch/${name}.cpp)
  # -Wpedantic changes the predefined macros (__cpp_runtime_arrays): the same warnings as
  # the targets that use it.
  target_link_libraries(${name} PRIVATE monopod::monopod monopod_warnings)
  target_precompile_headers(${name} PRIVATE ${MONOPOD_PCH_HEADERS})
  if(name STREQUAL "monopod_pch_pic")
    set_target_properties(${name} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  elseif(name STREQUAL "monopod_pch_alloc")
    target_compile_options(${name} PRIVATE ${monopod_pch_alloc_options})
  endif()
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
    get_target_property(variant ${t} MONOPOD_PCH_VARIANT)
    if(variant STREQUAL "alloc")
      set(pch monopod_pch_alloc)
      target_compile_options(${t} PRIVATE ${monopod_pch_alloc_options})
    elseif(pic OR type MATCHES "^(SHARED|MODULE)_LIBRARY$")
      set(pch monopod_pch_pic)
    else()
      set(pch monopod_pch)
    endif()
    monopod_pch_variant(${pch})
    target_precompile_headers(${t} REUSE_FROM ${pch})
    target_compile_options(${t} PRIVATE -Winvalid-pch)
  endforeach()
endfunction()
