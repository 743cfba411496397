// The closed loop of BM_ClosedLoopStepRK4 rebuilt on MuJoCo 2.2.2, for BM_MuJoCoStepRK4.
//
// Same model (tests/support/springy_dip_mjcf.hpp with the leg spring-damper on joint 2),
// MuJoCo's integrator mjINT_RK4, MuJoCo's own contact disabled, and monopod's compliant
// contact and controller plugged in through MuJoCo's callbacks, so that only the rigid-body
// part differs between the two benchmarks:
//   mjcb_passive  adds the compliant contact force of the foot point (x/z slide joints,
//                 contact::Compliant::force) to qfrc_passive[0..1];
//   mjcb_act_dyn  returns the contact's u' for the tangential deformation u, which lives in
//                 act[0] of a zero-gain "user"-dynamics actuator, so RK4 integrates it with
//                 qpos/qvel exactly as monopod integrates x(10);
//   mjcb_control  evaluates the monopod controller chain at the stage's state (plant
//                 outputs, then the chain) and writes tau3 to qfrc_applied[4]: the
//                 ControllerEvaluation::continuous controller, evaluated at each of the 4 RK4 stages.
// Once per step, as sim::ClosedLoop does per tick: the tick-start evaluation and the
// controller's discrete update (the preview window advance).
// MuJoCo's callbacks are process-wide function pointers, so the active loop is a global.
#pragma once

#include <mujoco/mujoco.h>

#include <string>

#include <monopod_support/balance_setup.hpp>
#include <monopod_support/springy_dip_mjcf.hpp>

namespace monopod::bench {

template <class Chain>
class MujocoLoop {
 public:
  using Loop = sim::ClosedLoop<Plant, Chain, integrators::Rk4<NX>>;
  using bus_type = typename Loop::bus_type;

  MujocoLoop(const Chain& chain, double tick) : chain_(chain), tick_(tick) {
    testing::MjcfOptions o;
    o.integrator = "RK4";
    o.timestep = tick;
    o.leg_spring = true;
    o.contact_state = true;
    std::string err;
    m_ = testing::load_mjcf(testing::springy_dip_mjcf(icra_robot().params(), o), err);
    if (!m_) fail(("MuJoCo refused the model: " + err).c_str());
    if (m_->nv != 5 || m_->na != 1 || m_->opt.integrator != mjINT_RK4) fail("unexpected MuJoCo model layout");
    d_.reset(mj_makeData(m_.get()));
  }
  MujocoLoop(const MujocoLoop&) = delete;
  MujocoLoop& operator=(const MujocoLoop&) = delete;
  ~MujocoLoop() { uninstall(); }

  // Points MuJoCo's callbacks at this loop.
  void install() {
    active() = this;
    mjcb_passive = &passive;
    mjcb_act_dyn = &act_dyn;
    mjcb_control = &control;
  }
  static void uninstall() {
    mjcb_passive = nullptr;
    mjcb_act_dyn = nullptr;
    mjcb_control = nullptr;
    active() = nullptr;
  }

  void reset(double t0, const Plant::vector& x0, const typename Chain::state& cs) {
    mj_resetData(m_.get(), d_.get());
    d_->time = t0;
    for (int i = 0; i < 5; ++i) {
      d_->qpos[i] = x0(i);
      d_->qvel[i] = x0(5 + i);
    }
    d_->act[0] = x0(10);
    cs_ = cs;
    evaluations_ = 0;
  }

  // One tick = one mj_step (timestep == tick).
  void step() {
    const double t = d_->time;
    evaluate(tick_bus_, t, state());
    mj_step(m_.get(), d_.get());
    chain_.update(cs_, tick_bus_, t, tick_);
  }

  Plant::vector state() const {
    Plant::vector x;
    for (int i = 0; i < 5; ++i) {
      x(i) = d_->qpos[i];
      x(5 + i) = d_->qvel[i];
    }
    x(10) = d_->act[0];
    return x;
  }
  double time() const { return d_->time; }
  long evaluations() const { return evaluations_; }
  const bus_type& bus() const { return tick_bus_; }

 private:
  static MujocoLoop*& active() {
    static MujocoLoop* p = nullptr;
    return p;
  }

  // As sim::ClosedLoop::evaluate_on: plant outputs, the chain, a non-finite tau3 -> 0.
  void evaluate(bus_type& b, double t, const Plant::vector& x) const {
    get<sig::t>(b) = t;
    const port_view<Plant, bus_type, typename Plant::outputs, true> y{b};
    plant().output(t, x, y);
    chain_.evaluate(cs_, b, t);
    if (!std::isfinite(get<sig::tau3>(b))) get<sig::tau3>(b) = 0.0;
  }

  static void passive(const mjModel*, mjData* d) {
    const auto f = plant().ground().force(d->qpos[1], d->qvel[0], d->qvel[1], d->act[0]);
    d->qfrc_passive[0] += f.fx;
    d->qfrc_passive[1] += f.fy;
  }
  static mjtNum act_dyn(const mjModel*, const mjData* d, int) {
    return plant().ground().force(d->qpos[1], d->qvel[0], d->qvel[1], d->act[0]).du;
  }
  static void control(const mjModel*, mjData* d) {
    MujocoLoop& L = *active();
    Plant::vector x;
    for (int i = 0; i < 5; ++i) {
      x(i) = d->qpos[i];
      x(5 + i) = d->qvel[i];
    }
    x(10) = d->act[0];
    L.evaluate(L.scratch_, d->time, x);
    d->qfrc_applied[4] = get<sig::tau3>(L.scratch_);
    ++L.evaluations_;
  }

  Chain chain_;
  double tick_;
  testing::MjModelPtr m_;
  testing::MjDataPtr d_;
  typename Chain::state cs_{};
  bus_type tick_bus_{}, scratch_{};
  long evaluations_ = 0;
};

}  // namespace monopod::bench
