cmake_minimum_required(VERSION 3.22)
project(monopod VERSION 0.2.0 LANGUAGES CXX
        DESCRIPTION "Compile-time block-diagram control DSL for springy-leg balancing and hopping robots")

option(MONOPOD_BUILD_TESTS "Build the doctest suites" ON)
option(MONOPOD_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(MONOPOD_BUILD_EXAMPLES "Build the example programs" ON)
option(MONOPOD_BUILD_APPS "Build the monopod CLI" ON)
option(MONOPOD_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(MONOPOD_FUZZ "Build the libFuzzer targets (needs clang: -DCMAKE_CXX_COMPILER=clang++-14)" OFF)
# Opt-in: compile everything built here for the build machine's CPU (-march=native: AVX2,
# FMA, ... where present). The default stays portable (any x86-64). With FMA, GCC contracts
# a * b + c into one rounding (-std=gnu++20: -ffp-contract=fast), so results differ from
# the portable build by rounding; bench/README.md gives the speed both ways.
option(MONOPOD_NATIVE "Build the programs here with -march=native (not portable to other CPUs)" OFF)
# `monopod sweep --mpi` (sweeps across machines under mpirun): ON by default when an MPI
# (OpenMPI: libopenmpi-dev) is found; OFF builds the CLI without MPI.
if(MONOPOD_BUILD_APPS)
  find_package(MPI QUIET COMPONENTS CXX)
endif()
option(MONOPOD_MPI "Build monopod sweep --mpi (needs MPI; default ON when MPI is found)" ${MPI_CXX_FOUND})
# The Python module (`import monopod`, python/): ON by default when pybind11 (pybind11-dev)
# and Python's headers (python3-dev) are found; Debian's python3 first, the one that has
# numpy (python3-numpy). It links the CLI's objects, so it needs the CLI's build.
set(monopod_python_default OFF)
if(MONOPOD_BUILD_APPS)
  if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python3_EXECUTABLE /usr/bin/python3)
  endif()
  find_package(Python3 3.9 QUIET COMPONENTS Interpreter Development.Module)
  if(Python3_FOUND)
    find_package(pybind11 2.10 CONFIG QUIET)
    if(pybind11_FOUND)
      set(monopod_python_default ON)
    endif()
  endif()
endif()
option(MONOPOD_PYTHON "Build the Python module (needs pybind11 and Python's headers; default ON when found)"
       ${monopod_python_default})

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
# UBSan's null and alignment checks instrument every reference and member access of the
# Eigen expression templates: they make a test translation unit 1.6x slower to compile
# (test_balance_torque.cpp at -O1: 51.6 s CPU with them, 32.3 s without, 17.9 s with no
# sanitizer) and find nothing ASan does not: a null dereference is a SEGV ASan reports
# with its stack, and a misaligned vector load faults on x86-64. The other UBSan checks
# (integer overflow, shifts, float-to-int overflow, bounds, enum and bool values, ...) stay.
set(MONOPOD_SANITIZER_FLAGS -fsanitize=address,undefined -fno-sanitize=null,alignment -fno-sanitize-recover=all
    -fno-omit-frame-pointer)
if(MONOPOD_SANITIZE)
  # Every target built here, and the tests' own runs: a report is an error, not a warning.
  add_compile_options(${MONOPOD_SANITIZER_FLAGS})
  add_link_options(-fsanitize=address,undefined)
endif()
if(MONOPOD_NATIVE)
  # Targets built here only: the INTERFACE library imposes no CPU on its users.
  add_compile_options(-march=native)
endif()
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)
list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)

# Header-only library. Every public header is reached as <monopod/...>: the core lives in
# include/monopod/, and include/monopod/{robots,laws,integrators} are symbolic links to the
# layer folders at the top of the tree (each holding one folder per family), so one include
# directory serves the build tree, editors and the installed tree alike.
add_library(monopod INTERFACE)
add_library(monopod::monopod ALIAS monopod)
target_compile_features(monopod INTERFACE cxx_std_20)
target_include_directories(monopod INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:include>)
target_link_libraries(monopod INTERFACE Eigen3::Eigen Boost::headers)

# Warnings for everything built here (not imposed on users of the INTERFACE target).
add_library(monopod_warnings INTERFACE)
target_compile_options(monopod_warnings INTERFACE -Wall -Wextra -Wpedantic)

include(GNUInstallDirs)
install(DIRECTORY include/monopod/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/monopod
        PATTERN robots EXCLUDE PATTERN laws EXCLUDE PATTERN integrators EXCLUDE)
foreach(family robots laws integrators)
  install(DIRECTORY ${family}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/monopod/${family}
          FILES_MATCHING PATTERN "*.hpp")
endforeach()
install(TARGETS monopod EXPORT monopodTargets)

# The config component, monopod::config: reflected parameter sets to and from JSON and TOML
# files (<monopod/config/json.hpp>, <monopod/config/toml.hpp>). It needs nlohmann-json
# (and toml11 for reading TOML, header-only); the core library does not. Defined when
# nlohmann-json is found; find_package(monopod COMPONENTS config) asks for it.
find_package(nlohmann_json 3.10 QUIET)
if(nlohmann_json_FOUND)
  add_library(monopod_config INTERFACE)
  add_library(monopod::config ALIAS monopod_config)
  set_target_properties(monopod_config PROPERTIES EXPORT_NAME config)
  target_link_libraries(monopod_config INTERFACE monopod nlohmann_json::nlohmann_json)
  install(TARGETS monopod_config EXPORT monopodConfigTargets)
  install(EXPORT monopodConfigTargets NAMESPACE monopod:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/monopod)
endif()
# The CMake package (find_package(monopod 0.2)) and a pkg-config file. The library target
# asks for Eigen and the Boost headers only: the CLI's, the tests' and the benchmarks'
# dependencies (MuJoCo, CLI11, doctest, Google Benchmark) stay theirs; the config component
# (monopod::config) asks for nlohmann-json.
include(CMakePackageConfigHelpers)
set(monopod_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/monopod)
install(EXPORT monopodTargets NAMESPACE monopod:: DESTINATION ${monopod_cmake_dir})
configure_package_config_file(cmake/monopodConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/monopodConfig.cmake
                              INSTALL_DESTINATION ${monopod_cmake_dir})
# Header-only: the package fits any architecture (ARCH_INDEPENDENT), and a 0.x minor
# release is not compatible with the next one.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/monopodConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/monopodConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/monopodConfigVersion.cmake
        DESTINATION ${monopod_cmake_dir})
configure_file(cmake/monopod.pc.in ${CMAKE_CURRENT_BINARY_DIR}/monopod.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/monopod.pc DESTINATION ${CMAKE_INSTALL_DATADIR}/pkgconfig)

# Shared by tests and benchmarks (the MJCF writer, the benchmark robot and controller, the
# MuJoCo loop): reached as <monopod_support/...>; neither includes the other's folders.
add_library(monopod_support INTERFACE)
target_include_directories(monopod_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(monopod_support INTERFACE monopod::monopod)

# The paper experiments (scenarios/<name>/): a static library the CLI, the tests and the
# benchmarks link; not installed (the CLI is).
if(MONOPOD_BUILD_APPS OR MONOPOD_BUILD_TESTS OR MONOPOD_BUILD_BENCHMARKS)
  add_subdirectory(scenarios)
endif()
if(MONOPOD_BUILD_APPS)
  add_subdirectory(apps/monopod)
endif()
if(MONOPOD_PYTHON)
  if(NOT MONOPOD_BUILD_APPS)
    message(FATAL_ERROR "MONOPOD_PYTHON=ON needs MONOPOD_BUILD_APPS=ON (the module links the CLI's objects)")
  endif()
  add_subdirectory(python)
endif()
if(MONOPOD_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(MONOPOD_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(MONOPOD_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(MONOPOD_FUZZ)
  enable_testing()
  add_subdirectory(tests/fuzz)
endif()
# The API reference (doxygen): the docs target, and the test docs:no_warnings.
include(MonopodDocs)
# One precompiled header for every target defined above (cmake/MonopodPch.cmake).
include(MonopodPch)
monopod_apply_pch()
