# A project of a monopod user: it finds the installed package and builds one program
# against monopod::monopod alone (no MuJoCo, CLI11, JSON or TOML library, no doctest).
cmake_minimum_required(VERSION 3.22)
project(monopod_consumer LANGUAGES CXX)
find_package(monopod 0.2 REQUIRED)
add_executable(balance_one_second balance_one_second.cpp)
target_link_libraries(balance_one_second PRIVATE monopod::monopod)
