// Umbrella header of every law family: balance (ICRA 2021), HOSM, FRANK and its step-length
// planner. A program that needs one family includes that family's header (it compiles less).
#pragma once
#include <monopod/laws/balance.hpp>
#include <monopod/laws/hosm.hpp>
#include <monopod/laws/frank.hpp>
#include <monopod/laws/frank/step_planner.hpp>
