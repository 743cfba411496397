// Umbrella header of FRANK's hopping laws (Terry, Piovan & Byl): the stance leg-length
// reference, the hip PFL (eq. 19), HOPFL (eqs. 5-11), Raibert's touchdown law (eq. 22), the
// flight law and the current limit (see docs/modeling.md, "FRANK"). The step-length planner
// (Section V) has its own: <monopod/laws/frank/step_planner.hpp>.
#pragma once

#include <monopod/laws/frank/params.hpp>
#include <monopod/laws/frank/stance_jets.hpp>
#include <monopod/laws/frank/leg_length_reference.hpp>
#include <monopod/laws/frank/hip_pfl.hpp>
#include <monopod/laws/frank/hopfl.hpp>
#include <monopod/laws/frank/raibert_touchdown.hpp>
#include <monopod/laws/frank/flight_law.hpp>
#include <monopod/laws/frank/currents.hpp>
