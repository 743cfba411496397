// Umbrella header of the monopod core: signals and type lists, the concepts, blocks,
// composition and port renaming, the embeddable Controller, the hybrid closed-loop runner
// (its guard set and wiring checks) and the logger. Families have their own:
// <monopod/robots/robots.hpp>, <monopod/laws/laws.hpp> (the primitive blocks UnitDelay,
// Constant, Saturation: <monopod/laws/primitives.hpp>), <monopod/integrators/integrators.hpp>.
#pragma once

#include <monopod/block.hpp>
#include <monopod/bus.hpp>
#include <monopod/closed_loop.hpp>
#include <monopod/compose.hpp>
#include <monopod/concepts.hpp>
#include <monopod/controller.hpp>
#include <monopod/guard_set.hpp>
#include <monopod/hybrid.hpp>
#include <monopod/logger.hpp>
#include <monopod/plant.hpp>
#include <monopod/rename.hpp>
#include <monopod/signal.hpp>
#include <monopod/switch.hpp>
#include <monopod/type_list.hpp>
#include <monopod/types.hpp>
#include <monopod/wiring.hpp>
