// Umbrella header of FRANK's hopping laws (Terry, Piovan & Byl): the stance leg-length
// reference, the hip PFL (eq. 19), HOPFL (eqs. 5-11), Raibert's touchdown law (eq. 22), the
// flight law and the current limit (see docs/modeling.md, "FRANK"). Kept apart from
// laws.hpp (the ICRA balance chain) so that neither family compiles the other's dual-number
// jets.
#pragma once

#include <monopod/laws/frank_law_params.hpp>
#include <monopod/laws/frank_stance_jets.hpp>
#include <monopod/laws/leg_length_reference.hpp>
#include <monopod/laws/hip_pfl.hpp>
#include <monopod/laws/hopfl.hpp>
#include <monopod/laws/raibert_touchdown.hpp>
#include <monopod/laws/frank_flight_law.hpp>
#include <monopod/laws/frank_currents.hpp>
