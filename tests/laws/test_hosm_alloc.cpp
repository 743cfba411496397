// Zero heap allocations per HosmObserver update and per SpringForceEstimate evaluation, for
// both discretisations and both regressor models.
#include "support/eigen_no_malloc.hpp"  // first: arms Eigen's own check
#include <doctest/doctest.h>

#include <cmath>

#include <monopod/compose.hpp>
#include <monopod/laws/hosm/observer.hpp>
#include <monopod/robots/dip/presets.hpp>

#include "support/alloc_check.hpp"

using namespace monopod;

namespace {
template <class Observer>
void check_observer() {
  const robots::SpringyDip<double> robot{robots::presets::hosm()};
  const auto chain = as_chain(Observer{robot}) | laws::SpringForceEstimate{};
  bus<double, sig::q<3>, sig::dq<3>, sig::tau3, sig::foot_force, sig::spring_hat, sig::hosm_error, sig::hosm_status,
      sig::tau_s>
      b{};
  auto s = chain.initial_state();
  for (int k = 0; k < 2000; ++k) {
    const double t = k * 1e-3;
    get<sig::q<3>>(b) = Eigen::Vector3d(0.44 + 0.1 * std::sin(t), -0.02 + 0.01 * std::sin(7 * t), -0.44);
    get<sig::dq<3>>(b) = Eigen::Vector3d(0.1 * std::cos(t), 0.07 * std::cos(7 * t), 0.0);
    get<sig::tau3>(b) = 0.5 * std::sin(3 * t);
    get<sig::foot_force>(b) = Eigen::Vector2d(0.0, 26.0);
    CHECK_NO_ALLOC(chain.evaluate(s, b, t); chain.update(s, b, t, 1e-3));
  }
  CHECK(get<sig::spring_hat>(b).allFinite());
  CHECK(std::isfinite(get<sig::tau_s>(b)));
}
}  // namespace

TEST_CASE("HosmObserver updates without allocating") {
  using laws::HosmStep;
  using laws::RegressorModel;
  check_observer<laws::HosmObserver<HosmStep::implicit, RegressorModel::floating>>();
  check_observer<laws::HosmObserver<HosmStep::explicit_euler, RegressorModel::floating>>();
  check_observer<laws::HosmObserver<HosmStep::implicit, RegressorModel::pinned>>();
  check_observer<laws::HosmObserver<HosmStep::explicit_euler, RegressorModel::pinned>>();
}
