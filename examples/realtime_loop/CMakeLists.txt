# realtime_loop: the balance controller in a clock_nanosleep-driven periodic loop, sampled
# at 1 kHz (held, and the sampled design with a faster inner rate) against the simulated
# plant (see the header of realtime_loop.cpp).
find_package(CLI11 REQUIRED)
add_executable(realtime_loop realtime_loop.cpp)
target_link_libraries(realtime_loop PRIVATE monopod::monopod monopod_warnings CLI11::CLI11)
