# The binding benchmark (docs/python.md): one module per binding library with the call
# shapes of monopod._monopod, built apart from monopod:
#   cmake -S python/binding_bench -B build-bench -DCMAKE_BUILD_TYPE=Release [-DNANOBIND_DIR=<nanobind source>]
#   cmake --build build-bench -j1 && PYTHONPATH=build-bench /usr/bin/python3 python/binding_bench/bench.py
# pybind11 from Debian (pybind11-dev); nanobind from its source tree when given (it is not
# in Debian 12 and the package index is not reachable from CI).
cmake_minimum_required(VERSION 3.22)
project(binding_bench LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)
pybind11_add_module(bench_pybind11 MODULE bench_pybind11.cpp)
if(NANOBIND_DIR)
  set(Python_EXECUTABLE ${Python3_EXECUTABLE})
  find_package(Python REQUIRED COMPONENTS Interpreter Development.Module)  # nanobind's targets use Python::Module
  add_subdirectory(${NANOBIND_DIR} nanobind EXCLUDE_FROM_ALL)
  nanobind_add_module(bench_nanobind bench_nanobind.cpp)
endif()
