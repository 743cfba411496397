// Umbrella header of the primitive blocks: small, generic, reusable on any signal.
//   UnitDelay<Sig>        y[k] = x[k-1]           no direct feedthrough   unit_delay.hpp
//   Constant<Sig>         y = value               source                  constant.hpp
//   Saturation<In, Out>   y = clamp(x, lo, hi)    direct feedthrough      saturation.hpp
#pragma once

#include <monopod/laws/primitives/constant.hpp>
#include <monopod/laws/primitives/saturation.hpp>
#include <monopod/laws/primitives/unit_delay.hpp>
