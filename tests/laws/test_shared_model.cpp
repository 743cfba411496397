// FixedModelEvaluation: the eq. (7) model evaluated once per controller evaluation and read
// from the bus by BalanceLaw and TorqueMap (their optional input sig::dip_model). With the
// block the chains must give the same outputs, bit for bit, as without it (the springy and
// rigid robots, both angle choices, the switched chain, a renamed torque map, the HOSM
// chain); the laws must read the published model (a doctored one changes their output) only
// when it was evaluated at their q and dq.
#include <doctest/doctest.h>

#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <monopod/compose.hpp>
#include <monopod/laws/balance.hpp>
#include <monopod/laws/hosm.hpp>
#include <monopod/rename.hpp>
#include <monopod/robots/dip/presets.hpp>
#include <monopod/robots/dip/rigid_dip.hpp>
#include <monopod/robots/dip/static_balance.hpp>
#include <monopod/switch.hpp>

using namespace monopod;
using robots::Angle;

namespace monopod::tag {
MONOPOD_SIGNAL_TAG(tau3_out, "N m", "the torque map's output, renamed");
}

namespace {
const robots::SpringyDip<double>& icra_robot() {
  static const robots::SpringyDip<double> r{robots::presets::icra2021()};
  return r;
}
const robots::RigidDip<double>& rigid_robot() {
  static const robots::RigidDip<double> r{icra_robot(), robots::balance_point(icra_robot(), 0.0, Angle::relative).q(1)};
  return r;
}

template <int n>
struct JointState {
  Eigen::Matrix<double, n, 1> q, dq;
};

// Near-balance states around the robot's balance point at qa = 0, and every 50th state
// non-finite (the fault path must agree too).
template <class Robot>
std::vector<JointState<Robot::fixed_dofs>> states(const Robot& robot, Angle a, int count) {
  constexpr int n = Robot::fixed_dofs;
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  const Eigen::Vector3d b = robots::balance_point(robot, 0.0, a).q;  // (q1, q2, q3)
  Eigen::Matrix<double, n, 1> q0;
  if constexpr (n == 3) {
    q0 = b;
  } else {
    q0 << b(0), b(2);
  }
  std::vector<JointState<n>> out(static_cast<std::size_t>(count));
  for (std::size_t k = 0; k < out.size(); ++k) {
    auto& s = out[k];
    for (int i = 0; i < n; ++i) {
      const double scale = (n == 3 && i == 1) ? 0.002 : 0.1;
      s.q(i) = q0(i) + scale * unit(rng);
      s.dq(i) = 10 * scale * unit(rng);
    }
    if (k % 50 == 49) s.dq(0) = std::numeric_limits<double>::quiet_NaN();
  }
  return out;
}

template <class Chain>
using bus_for = bus_of<double, typename monopod::detail::concat<typename Chain::inputs, typename Chain::outputs>::type>;

// Runs both chains over the same states (evaluate, then update, at 1 kHz) and checks that
// every listed signal is identical at every tick.
template <class Robot, class... Compared, class A, class B>
void check_identical(const Robot& robot, Angle angle, const A& with, const B& without, double h) {
  constexpr int n = Robot::fixed_dofs;
  auto sa = with.initial_state();
  auto sb = without.initial_state();
  bus_for<A> ba{};
  bus_for<B> bb{};
  with.prime(sa, ba, 0.0, h);
  without.prime(sb, bb, 0.0, h);
  const auto js = states(robot, angle, 400);
  int compared = 0;
  for (std::size_t k = 0; k < js.size(); ++k) {
    const double t = static_cast<double>(k) * h;
    get<sig::q<n>>(ba) = js[k].q;
    get<sig::dq<n>>(ba) = js[k].dq;
    get<sig::q<n>>(bb) = js[k].q;
    get<sig::dq<n>>(bb) = js[k].dq;
    with.evaluate(sa, ba, t);
    without.evaluate(sb, bb, t);
    const bool same = ((get<Compared>(ba) == get<Compared>(bb)) && ...);
    if (!same) {
      FAIL_CHECK("tick " << k << ": an output differs with the shared model");
      return;
    }
    ++compared;
    with.update(sa, ba, t, h);
    without.update(sb, bb, t, h);
  }
  CHECK(compared == 400);
}

template <class Robot, Angle A>
void check_plain_chain(const Robot& robot) {
  const laws::BalancePoles<double> poles{-20.0, -20.0, -20.0};
  const double h = 1e-3;
  const laws::Schedule<double, 16> sch(0.0, 0.0);
  const laws::PreviewFilter<64> pf(h, laws::balanced_tc_table<129>(robot, A, -1.3, 1.3));
  const auto front = laws::Command<>(sch, pf.preview_horizon()) | pf | laws::ZeroInsertion<>(-20.0, -20.0);
  const auto with = front | laws::FixedModelEvaluation<double, Robot>{robot} | laws::BalanceLaw<double, A, Robot>(robot, poles) |
                    laws::TorqueMap<double, Robot>(robot);
  const auto without = front | laws::BalanceLaw<double, A, Robot>(robot, poles) | laws::TorqueMap<double, Robot>(robot);
  constexpr int n = Robot::fixed_dofs;
  check_identical<Robot, sig::L, sig::qa, sig::tc, sig::Lddd, sig::law_status, sig::tau3, sig::ddq<n>, sig::torque_status>(
      robot, A, with, without, h);
}
}  // namespace

TEST_CASE("FixedModelEvaluation | BalanceLaw | TorqueMap: the same outputs, bit for bit, as without the shared model") {
  SUBCASE("springy, qa = q3") { check_plain_chain<robots::SpringyDip<double>, Angle::relative>(icra_robot()); }
  SUBCASE("springy, qa = q1 + q3") { check_plain_chain<robots::SpringyDip<double>, Angle::absolute>(icra_robot()); }
  SUBCASE("rigid, qa = q3") { check_plain_chain<robots::RigidDip<double>, Angle::relative>(rigid_robot()); }
}

TEST_CASE("Shared model: through a Switch of balance laws and a renamed torque map (the springy-leg chain)") {
  using Robot = robots::SpringyDip<double>;
  const auto& robot = icra_robot();
  const double h = 1e-3;
  const laws::Schedule<double, 16> sch(0.0, 0.0);
  const laws::PreviewFilter<64> pf(h, laws::balanced_tc_table<129>(robot, Angle::relative, -1.3, 1.3));
  const auto front = laws::Command<>(sch, pf.preview_horizon()) | pf;
  const auto sw = switch_at(0.2, laws::ZeroInsertion<>(-7.0, -7.0) | laws::BalanceLaw<double, Angle::relative>(robot, {-20.0, -7.0, -7.0}),
                            laws::ZeroInsertion<>(-20.0, -20.0) | laws::BalanceLaw<double, Angle::relative>(robot, {-20.0, -20.0, -20.0}));
  const auto tm = rename<sig::tau3, tag::tau3_out>(laws::TorqueMap<double>(robot));
  const auto with = front | laws::FixedModelEvaluation<double, Robot>{robot} | sw | tm;
  const auto without = front | sw | tm;
  check_identical<Robot, sig::L, sig::Lddd, sig::law_status, signal<tag::tau3_out, 1>, sig::ddq<3>, sig::torque_status>(
      robot, Angle::relative, with, without, h);
  // The icra_balance_switched chain carries the model block.
  using Switched = decltype(laws::icra_balance_switched<64>(robot, sch, h, {}, 1.0, {}));
  CHECK(monopod::detail::list_has_tag<tag::dip_model, typename Switched::outputs>::value);
}

TEST_CASE("Shared model: the HOSM chain (absolute angle, spring force from the observer's estimate)") {
  using Robot = robots::SpringyDip<double>;
  const auto& robot = icra_robot();
  const double h = 1e-3;
  const laws::Schedule<double, 16> sch(0.0, 0.0);
  const laws::PreviewFilter<64> pf(h, laws::balanced_tc_table<129>(robot, Angle::absolute, -1.3, 1.3));
  const auto front = laws::Command<>(sch, pf.preview_horizon()) | pf | laws::ZeroInsertion<>(-20.0, -20.0);
  const auto law = laws::BalanceLaw<double, Angle::absolute>(robot, {-20.0, -20.0, -20.0});
  const auto back = laws::SpringForceEstimate{} | laws::TorqueMap<double, Robot, laws::SpringSource::signal>(robot) |
                    laws::HosmObserver<laws::HosmStep::explicit_euler, laws::RegressorModel::floating>{robot, laws::HosmGains{}};
  const auto with = front | laws::FixedModelEvaluation<double, Robot>{robot} | law | back;
  const auto without = front | law | back;
  check_identical<Robot, sig::L, sig::Lddd, sig::law_status, sig::tau3, sig::ddq<3>, sig::torque_status, sig::tau_s>(
      robot, Angle::absolute, with, without, h);
}

namespace {
// Publishes the model of robot at (q, dq), with H(0, 1) and C(0) scaled: a model the laws
// must use when its key (q, dq) matches theirs, and must not use otherwise.
struct DoctoredModel {
  using scalar = double;
  using inputs = signals<sig::q<3>, sig::dq<3>>;
  using outputs = signals<sig::dip_model>;
  static constexpr bool direct_feedthrough = true;
  struct state {};
  robots::SpringyDip<double> robot;
  double q_offset = 0.0;  // added to the key's q1: 0 = a matching key
  state initial_state() const { return {}; }
  template <class In, class Out>
  void output(const state&, const In& in, Out& out, double) const {
    auto m = robots::dip::fixed_model<double>(robot, get<sig::q<3>>(in), get<sig::dq<3>>(in));
    m.H(0, 1) *= 1.5;
    m.H(1, 0) *= 1.5;
    m.C(0) += 1.0;
    m.q(0) += q_offset;
    get<sig::dip_model>(out) = m;
  }
};
}  // namespace

TEST_CASE("BalanceLaw and TorqueMap read the published model only when it was evaluated at their q and dq") {
  const auto& robot = icra_robot();
  const laws::BalanceLaw<double, Angle::relative> law(robot, {-20.0, -20.0, -20.0});
  const laws::TorqueMap<double> tm(robot);
  const auto own = law | tm;
  const auto doctored = DoctoredModel{robot, 0.0} | law | tm;
  const auto stale = DoctoredModel{robot, 1e-9} | law | tm;
  // The same read through a Switch of laws and a renamed torque map.
  const auto wrapped = DoctoredModel{robot, 0.0} | switch_at(1.0, law, law) | rename<sig::tau3, tag::tau3_out>(tm);
  bus_for<decltype(wrapped)> b3{};
  const auto s3 = wrapped.initial_state();
  const auto js = states(robot, Angle::relative, 20);
  bus_for<decltype(own)> b0{};
  bus_for<decltype(doctored)> b1{}, b2{};
  const auto s0 = own.initial_state();
  const auto s1 = doctored.initial_state();
  const auto s2 = stale.initial_state();
  for (int k = 0; k < 10; ++k) {
    const auto& j = js[static_cast<std::size_t>(k)];
    get<sig::q<3>>(b0) = get<sig::q<3>>(b1) = get<sig::q<3>>(b2) = j.q;
    get<sig::dq<3>>(b0) = get<sig::dq<3>>(b1) = get<sig::dq<3>>(b2) = j.dq;
    get<sig::u>(b0) = get<sig::u>(b1) = get<sig::u>(b2) = 0.01;
    own.evaluate(s0, b0, 0.0);
    doctored.evaluate(s1, b1, 0.0);
    stale.evaluate(s2, b2, 0.0);
    get<sig::q<3>>(b3) = j.q;
    get<sig::dq<3>>(b3) = j.dq;
    get<sig::u>(b3) = 0.01;
    wrapped.evaluate(s3, b3, 0.0);
    CHECK(get<sig::L>(b3) == get<sig::L>(b1));
    CHECK(get<signal<tag::tau3_out, 1>>(b3) == get<sig::tau3>(b1));
    CHECK(get<sig::L>(b1)(2) != get<sig::L>(b0)(2));  // L'' = -g H0. dq: the doctored H01 was read
    CHECK(get<sig::tau3>(b1) != get<sig::tau3>(b0));
    CHECK(get<sig::L>(b2) == get<sig::L>(b0));  // another q: evaluated anew
    CHECK(get<sig::Lddd>(b2) == get<sig::Lddd>(b0));
    CHECK(get<sig::tau3>(b2) == get<sig::tau3>(b0));
  }
}

TEST_CASE("FixedModelEvaluation: non-finite or implausible joints are not evaluated (valid = false, zeros)") {
  const laws::FixedModelEvaluation<double> block{icra_robot()};
  const auto c = as_chain(block);
  bus_for<decltype(c)> b{};
  const auto s = c.initial_state();
  get<sig::q<3>>(b) = Eigen::Vector3d(0.5, 0.0, 0.1);
  get<sig::dq<3>>(b) = Eigen::Vector3d(0.0, 0.0, 0.0);
  c.evaluate(s, b, 0.0);
  CHECK(get<sig::dip_model>(b).valid);
  CHECK(get<sig::dip_model>(b).H(0, 0) == doctest::Approx(icra_robot().total_mass()));
  get<sig::dq<3>>(b)(2) = std::numeric_limits<double>::infinity();
  c.evaluate(s, b, 0.0);
  CHECK_FALSE(get<sig::dip_model>(b).valid);
  CHECK(get<sig::dip_model>(b).H.isZero(0.0));
  get<sig::dq<3>>(b)(2) = 2e6;
  c.evaluate(s, b, 0.0);
  CHECK_FALSE(get<sig::dip_model>(b).valid);
}

// The law multiplies 1/Y1 in and takes lambda4 = -sqrt(-Y1/Y2) (a shorter chain of
// divisions than -a0/Y1, a0 Y2/Y1 and -1/Tc): the gains agree with the reference formulas
// to rounding (a few units in the last place), no longer bit for bit.
TEST_CASE("BalanceLaw: its gains equal eq. (17)-(18) from characteristic_coefficients, to rounding") {
  const auto& robot = icra_robot();
  const laws::BalancePoles<double> poles{-20.0, -7.0, -9.5};
  const laws::BalanceLaw<double, Angle::relative> law(robot, poles);
  const auto s = law.initial_state();
  const auto js = states(robot, Angle::relative, 49);  // finite states only
  for (const auto& j : js) {
    const auto e = law.evaluate(s, j.q, j.dq, 0.02);
    REQUIRE(e.ys.safe);
    const auto a = laws::characteristic_coefficients(poles.lambda1, poles.lambda2, poles.lambda3, -1.0 / e.Tc);
    const auto k = laws::balance_gains(a, e.ys.Y1, e.ys.Y2);
    const double ulps = 8 * std::numeric_limits<double>::epsilon();
    CHECK(e.gains.kdd == doctest::Approx(k.kdd).epsilon(ulps));
    CHECK(e.gains.kd == doctest::Approx(k.kd).epsilon(ulps));
    CHECK(e.gains.kL == doctest::Approx(k.kL).epsilon(ulps));
    CHECK(e.gains.kq == doctest::Approx(k.kq).epsilon(ulps));
  }
}

// Chain::evaluate_plant_dependent (what sim::ClosedLoop runs at RK4's third stage, at the
// second stage's time): after an evaluate() at time t, a second evaluation at the same t with
// other joint states, the time-only blocks skipped, leaves the bus exactly as a full
// evaluate() on a fresh bus does.
TEST_CASE("Chain::evaluate_plant_dependent after evaluate at the same t equals a full evaluate, bit for bit") {
  const auto& robot = icra_robot();
  const double h = 1e-3;
  const auto chain = laws::icra_balance<64>(robot, laws::icra2021_tracking<double>(0.2), h);
  using Chain = std::remove_const_t<decltype(chain)>;
  // The command, the preview filter and the zero insertion read nothing from outside.
  CHECK(Chain::time_only[0]);
  CHECK(Chain::time_only[1]);
  CHECK(Chain::time_only[2]);
  CHECK_FALSE(Chain::time_only[3]);
  CHECK_FALSE(Chain::time_only[4]);
  CHECK_FALSE(Chain::time_only[5]);
  auto s = chain.initial_state();
  bus_for<Chain> b{};
  chain.prime(s, b, 0.0, h);
  const auto js = states(robot, Angle::relative, 200);
  int compared = 0;
  for (std::size_t k = 0; k + 1 < js.size(); k += 2) {
    const double t = 3.3 + 0.37e-3 * static_cast<double>(k);  // inside the ramps, between ticks
    get<sig::q<3>>(b) = js[k].q;
    get<sig::dq<3>>(b) = js[k].dq;
    chain.evaluate(s, b, t);
    get<sig::q<3>>(b) = js[k + 1].q;
    get<sig::dq<3>>(b) = js[k + 1].dq;
    chain.evaluate_plant_dependent(s, b, t);
    bus_for<Chain> fresh{};
    get<sig::q<3>>(fresh) = js[k + 1].q;
    get<sig::dq<3>>(fresh) = js[k + 1].dq;
    chain.evaluate(s, fresh, t);
    const bool same = get<sig::qc>(b) == get<sig::qc>(fresh) && get<sig::af>(b) == get<sig::af>(fresh) &&
                      get<sig::u>(b) == get<sig::u>(fresh) && get<sig::L>(b) == get<sig::L>(fresh) &&
                      get<sig::tc>(b) == get<sig::tc>(fresh) && get<sig::Lddd>(b) == get<sig::Lddd>(fresh) &&
                      get<sig::tau3>(b) == get<sig::tau3>(fresh) && get<sig::ddq<3>>(b) == get<sig::ddq<3>>(fresh) &&
                      get<sig::law_status>(b) == get<sig::law_status>(fresh) &&
                      get<sig::torque_status>(b) == get<sig::torque_status>(fresh);
    if (!same) {
      FAIL_CHECK("state " << k << ": the plant-dependent evaluation differs from a full one");
      return;
    }
    ++compared;
  }
  CHECK(compared == 100);
}

// The laws screen their inputs with detail::screen_inputs (one branch-free pass for the common
// case): the same faults as input_faults for usable, implausible and non-finite values.
TEST_CASE("laws::detail::screen_inputs gives input_faults' result") {
  const double inf = std::numeric_limits<double>::infinity(), nan = std::numeric_limits<double>::quiet_NaN();
  const double values[] = {0.0, -1.5, 3e5, sensor_limit, -sensor_limit, 1.0000001 * sensor_limit, -2e7, inf, -inf, nan};
  for (const double a : values)
    for (const double b : values) {
      const Eigen::Vector3d v(0.1, a, -0.2);
      CHECK(laws::detail::screen_inputs(v, b) == input_faults(v, b));
      CHECK(laws::detail::screen_inputs(a) == input_faults(a));
    }
}

// TcTable::value_and_slope (the preview filter's one cell lookup per output) returns what
// operator() and slope() return, bit for bit, inside, at and outside the table's range.
TEST_CASE("TcTable::value_and_slope equals operator() and slope()") {
  const auto table = laws::balanced_tc_table<129>(icra_robot(), Angle::relative, -1.3, 1.3);
  int n = 0;
  for (double qa = -1.6; qa <= 1.6; qa += 0.00137) {
    const auto vs = table.value_and_slope(qa);
    CHECK(vs.value == table(qa));
    CHECK(vs.slope == table.slope(qa));
    ++n;
  }
  for (const double qa : {-1.3, 1.3, std::numeric_limits<double>::quiet_NaN()}) {
    const auto vs = table.value_and_slope(qa);
    CHECK(((vs.value == table(qa)) || (std::isnan(vs.value) && std::isnan(table(qa)))));
    CHECK(vs.slope == table.slope(qa));
  }
  CHECK(n > 2000);
}
