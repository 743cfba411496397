// Umbrella header of the HOSM family: the high-order sliding-mode observer of the spring's
// stiffness and damping and of the absolute torso angle, and the measured spring force
// that feeds the torque map once the spring has failed. See docs/modeling.md, "HOSM".
#pragma once
#include <monopod/laws/hosm/observer.hpp>
#include <monopod/laws/hosm/measured_spring.hpp>
