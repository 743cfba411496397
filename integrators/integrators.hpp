// Umbrella header of the integrators family: fixed-step RK4, the adaptive embedded pairs
// Bogacki-Shampine 3(2) and Dormand-Prince 5(4), the implicit trapezoidal rule, event
// location on the last step, and the compliant ground-contact model (monopod::contact).
#pragma once

#include <monopod/integrators/step_status.hpp>
#include <monopod/integrators/rk4.hpp>
#include <monopod/integrators/embedded_rk.hpp>
#include <monopod/integrators/trapezoidal.hpp>
#include <monopod/integrators/event.hpp>
#include <monopod/integrators/compliant_contact.hpp>
