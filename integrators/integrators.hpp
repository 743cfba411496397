// Umbrella header of the integrators family: fixed-step RK4, the adaptive embedded pairs
// Bogacki-Shampine 3(2) and Dormand-Prince 5(4), the implicit trapezoidal rule, the L-stable
// ESDIRK3(2)4L[2]SA pair (Esdirk32), and event
// location on the last step. The compliant ground contact is a robot part:
// <monopod/robots/contact/compliant.hpp>.
#pragma once

#include <monopod/integrators/step_status.hpp>
#include <monopod/integrators/stepper.hpp>
#include <monopod/integrators/rk4.hpp>
#include <monopod/integrators/embedded_rk.hpp>
#include <monopod/integrators/trapezoidal.hpp>
#include <monopod/integrators/esdirk.hpp>
#include <monopod/integrators/event.hpp>
