// Zero heap allocations per tick: each laws block, and the composed balance controller.
#include "support/eigen_no_malloc.hpp"  // first: arms Eigen's own check
#include <doctest/doctest.h>

#include <cmath>

#include <monopod/compose.hpp>
#include <monopod/laws/balance.hpp>
#include <monopod/robots/dip/presets.hpp>
#include <monopod/robots/dip/rigid_dip.hpp>

#include "support/alloc_check.hpp"

using namespace monopod;
using robots::Angle;

namespace {
constexpr int N = 512;
const robots::SpringyDip<double>& icra_robot() {
  static const robots::SpringyDip<double> r{robots::presets::icra2021()};
  return r;
}
}  // namespace

TEST_CASE("each laws block evaluates and updates without allocating") {
  const auto& robot = icra_robot();
  const laws::BalancePoles<double> poles{-20.0, -20.0, -20.0};
  const auto bp = robots::balance_point(robot, 0.2, Angle::relative);
  bus<double, sig::qc, sig::qc_rate, sig::qc_accel, sig::qc_ahead, sig::af, sig::preview_status, sig::u,
      sig::zeros_status, sig::q<3>, sig::dq<3>, sig::L, sig::qa, sig::tc, sig::Lddd, sig::law_status, sig::tau3,
      sig::ddq<3>, sig::torque_status, sig::tau_s>
      b{};
  get<sig::q<3>>(b) = bp.q;
  get<sig::dq<3>>(b) = Eigen::Vector3d(0.1, 0.01, -0.2);

  const auto cmd = as_chain(laws::Command<>(laws::icra2021_tracking(0.0), 0.5));
  const auto pf = as_chain(laws::PreviewFilter<N>(1e-3, laws::balanced_tc_table<129>(robot, Angle::relative, -1.5, 1.5)));
  const auto zi = as_chain(laws::ZeroInsertion<>(poles));
  const auto law = as_chain(laws::BalanceLaw<double, Angle::relative>(robot, poles));
  const auto lawa = as_chain(laws::BalanceLaw<double, Angle::absolute>(robot, poles));
  const auto tm = as_chain(laws::TorqueMap<double>(robot));
  const auto tms = as_chain(laws::TorqueMap<double, robots::SpringyDip<double>, laws::SpringSource::signal>(robot));
  auto s_cmd = cmd.initial_state();
  auto s_pf = pf.initial_state();
  const auto pfa = as_chain(
      laws::PreviewFilter<N, double, 129, 7>(1e-3, laws::balanced_tc_table<129>(robot, Angle::relative, -1.5, 1.5), 7));
  auto s_pfa = pfa.initial_state();
  auto s_zi = zi.initial_state();
  auto s_law = law.initial_state();
  auto s_lawa = lawa.initial_state();
  auto s_tm = tm.initial_state();
  auto s_tms = tms.initial_state();
  for (int k = 0; k < 2 * N; ++k) {  // through underrun into full-window operation
    const double t = k * 1e-3;
    CHECK_NO_ALLOC(cmd.evaluate(s_cmd, b, t); cmd.update(s_cmd, b, t, 1e-3));
    CHECK_NO_ALLOC(pf.evaluate(s_pf, b, t); pf.update(s_pf, b, t, 1e-3));
    // With lookahead: the update's O(L) pass, and outputs read L ticks past the front.
    CHECK_NO_ALLOC(pfa.evaluate(s_pfa, b, t + 6.5e-3); pfa.update(s_pfa, b, t, 1e-3));
    CHECK_NO_ALLOC(zi.evaluate(s_zi, b, t));
    CHECK_NO_ALLOC(law.evaluate(s_law, b, t); law.update(s_law, b, t, 1e-3));
    CHECK_NO_ALLOC(lawa.evaluate(s_lawa, b, t); lawa.update(s_lawa, b, t, 1e-3));
    CHECK_NO_ALLOC(tm.evaluate(s_tm, b, t));
    CHECK_NO_ALLOC(tms.evaluate(s_tms, b, t));
  }
  CHECK(get<sig::preview_status>(b) == Fault::none);
  CHECK(std::isfinite(get<sig::tau3>(b)));
}

TEST_CASE("the composed chain preview | zeros | law | torque_map (and with the command) does not allocate") {
  const auto& robot = icra_robot();
  const laws::BalancePoles<double> poles{-20.0, -7.0, -7.0};
  const laws::PreviewFilter<N> pf(1e-3, laws::balanced_tc_table<129>(robot, Angle::relative, -1.5, 1.5));
  const laws::Command<> command(laws::icra2021_tracking(0.2), pf.preview_horizon());
  auto c = pf | laws::ZeroInsertion<>(poles) | laws::BalanceLaw<double, Angle::relative>(robot, poles) |
           laws::TorqueMap<double>(robot);
  auto s = c.initial_state();
  std::get<0>(s.blocks) = pf.primed_state([&](double t) { return command.value(t); }, 0.0);
  bus<double, sig::qc, sig::qc_rate, sig::qc_ahead, sig::af, sig::preview_status, sig::u, sig::zeros_status,
      sig::q<3>, sig::dq<3>, sig::L, sig::qa, sig::tc, sig::Lddd, sig::law_status, sig::tau3, sig::ddq<3>,
      sig::torque_status>
      b{};
  get<sig::q<3>>(b) = robots::balance_point(robot, 0.0, Angle::relative).q;
  get<sig::dq<3>>(b).setZero();
  for (int k = 0; k < 1000; ++k) {
    const double t = k * 1e-3;
    const auto v = command.at(t);
    get<sig::qc>(b) = v.q;
    get<sig::qc_rate>(b) = v.rate;
    get<sig::qc_ahead>(b) = command.value(t + pf.preview_horizon());
    CHECK_NO_ALLOC(c.evaluate(s, b, t); c.update(s, b, t, 1e-3));
  }
  CHECK(get<sig::preview_status>(b) == Fault::none);
  CHECK(get<sig::torque_status>(b) == Fault::none);

  // The whole controller including the command generator, on the rigid robot too.
  const robots::RigidDip<double> rigid(robot, robots::balance_point(robot, 0.0, Angle::relative).q(1));
  auto full = command | pf | laws::ZeroInsertion<>(poles) |
              laws::BalanceLaw<double, Angle::relative, robots::RigidDip<double>>(rigid, poles) |
              laws::TorqueMap<double, robots::RigidDip<double>>(rigid);
  auto fs = full.initial_state();
  bus<double, sig::qc, sig::qc_rate, sig::qc_accel, sig::qc_ahead, sig::af, sig::preview_status, sig::u,
      sig::zeros_status, sig::q<2>, sig::dq<2>, sig::L, sig::qa, sig::tc, sig::Lddd, sig::law_status, sig::tau3,
      sig::ddq<2>, sig::torque_status>
      fb{};
  get<sig::q<2>>(fb) = Eigen::Vector2d(0.3, 0.0);
  for (int k = 0; k < 1000; ++k) {
    const double t = k * 1e-3;
    CHECK_NO_ALLOC(full.evaluate(fs, fb, t); full.update(fs, fb, t, 1e-3));
  }
  CHECK(std::isfinite(get<sig::tau3>(fb)));
}
