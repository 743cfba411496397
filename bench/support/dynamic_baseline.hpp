// The balance controller tick written as a careful user would without monopod's DSL:
// Eigen::MatrixXd / VectorXd everywhere, the five stages chained through std::function,
// every buffer preallocated at construction (so a tick need not allocate), the model's H
// and C computed once per tick and shared by the law and the torque map, and the 4x4
// torque system of ICRA 2021 eq. (21) solved by a preallocated PartialPivLU.
// It reproduces monopod's arithmetic (same formulas, the same preview sweep over cached
// interval coefficients in the same 4 runs, same Tc table values) so that bench_main's startup check can demand the same tau3 to 1e-9.
// Bench-only code: the one place where std::function and Eigen::Dynamic are allowed.
#pragma once

#include <cmath>
#include <functional>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include <monopod/laws/balance/command.hpp>
#include <monopod/laws/balance/preview_filter.hpp>
#include <monopod/robots/dip/springy_dip.hpp>

namespace monopod::bench::baseline {

using Eigen::MatrixXd;
using Eigen::VectorXd;

// A stage reads its input vector and writes its output vector.
using Stage = std::function<void(double t, const VectorXd& in, VectorXd& out)>;

class DynamicBalanceController {
 public:
  template <int M>
  DynamicBalanceController(const robots::SpringyDipParams<double>& p, const laws::TcTable<double, M>& table,
                           const laws::Command<>& command, int window, double tick, double l1, double l2, double l3)
      : p_(p), command_(command), n_(window), h_(tick), l1_(l1), l2_(l2), l3_(l3) {
    values_ = Eigen::Map<const VectorXd>(table.values().data(), M);
    slopes_.resize(M);
    qa_min_ = table.qa_min();
    qa_max_ = table.qa_max();
    step_ = (qa_max_ - qa_min_) / (M - 1);
    for (int i = 0; i < M; ++i) {  // the same central differences as TcTable
      const int lo = i > 0 ? i - 1 : 0, hi = i < M - 1 ? i + 1 : M - 1;
      slopes_(i) = (values_(hi) - values_(lo)) / ((hi - lo) * step_);
    }
    ring_ = VectorXd::Zero(n_);
    decay_ = VectorXd::Zero(n_);
    drive_ = VectorXd::Zero(n_);
    E_ = VectorXd::Zero(4);
    G_ = VectorXd::Zero(4);
    H_ = MatrixXd::Zero(4, 4);
    C_ = VectorXd::Zero(4);
    A_ = MatrixXd::Zero(4, 4);
    rhs_ = VectorXd::Zero(4);
    z_ = VectorXd::Zero(4);
    lu_ = Eigen::PartialPivLU<MatrixXd>(4);
    poly_ = VectorXd::Zero(5);
    x_ = VectorXd::Zero(7);
    cmd_ = VectorXd::Zero(3);
    af_ = VectorXd::Zero(3);
    u_ = VectorXd::Zero(1);
    law_in_ = VectorXd::Zero(7);
    lddd_ = VectorXd::Zero(1);
    tm_in_ = VectorXd::Zero(7);
    tau_ = VectorXd::Zero(1);
    // Held plant coefficients start at the balance point of qa = 0, as BalanceLaw's do.
    Y1_ = Y2_ = Tc_ = 0.0;
    stages_ = {
        [this](double t, const VectorXd&, VectorXd& out) { command_stage(t, out); },
        [this](double t, const VectorXd& in, VectorXd& out) { preview_stage(t, in, out); },
        [this](double, const VectorXd& in, VectorXd& out) { zeros_stage(in, out); },
        [this](double, const VectorXd& in, VectorXd& out) { law_stage(in, out); },
        [this](double, const VectorXd& in, VectorXd& out) { torque_stage(in, out); },
    };
  }

  void set_held(double Y1, double Y2, double Tc) { Y1_ = Y1, Y2_ = Y2, Tc_ = Tc; }

  // Fills the window from the command at t0 (PreviewFilter::primed_state).
  void prime(double t0) {
    for (int i = 0; i < n_; ++i) ring_(i) = command_.value(t0 + h_ * i);
    head_ = 0;
    t_front_ = t0;
    for (int i = 0; i + 1 < n_; ++i) store_interval(i);
    backward_pass();
  }

  // One tick at time t from joint state (q, dq): the outputs, then the discrete update.
  double tick(double t, const VectorXd& q, const VectorXd& dq) {
    x_.head(3) = q;
    x_.segment(3, 3) = dq;
    stages_[0](t, x_, cmd_);
    stages_[1](t, cmd_, af_);
    stages_[2](t, af_, u_);
    law_in_.head(6) = x_.head(6);
    law_in_(6) = u_(0);
    stages_[3](t, law_in_, lddd_);
    tm_in_.head(6) = x_.head(6);
    tm_in_(6) = lddd_(0);
    stages_[4](t, tm_in_, tau_);
    update(t);
    return tau_(0);
  }

 private:
  // ---- Tc table (the same cubic Hermite as TcTable)
  double tc(double qa) const {
    double u = 0.0;
    int i = 0;
    locate(qa, i, u);
    const double u2 = u * u, u3 = u2 * u;
    return (2 * u3 - 3 * u2 + 1) * values_(i) + (u3 - 2 * u2 + u) * step_ * slopes_(i) +
           (3 * u2 - 2 * u3) * values_(i + 1) + (u3 - u2) * step_ * slopes_(i + 1);
  }
  double tc_slope(double qa) const {
    if (!std::isfinite(qa) || qa < qa_min_ || qa > qa_max_) return 0.0;
    double u = 0.0;
    int i = 0;
    locate(qa, i, u);
    const double u2 = u * u;
    return ((6 * u2 - 6 * u) * (values_(i) - values_(i + 1))) / step_ + (3 * u2 - 4 * u + 1) * slopes_(i) +
           (3 * u2 - 2 * u) * slopes_(i + 1);
  }
  void locate(double qa, int& i, double& frac) const {
    const int M = static_cast<int>(values_.size());
    if (qa <= qa_min_) { i = 0; frac = 0.0; return; }
    if (qa >= qa_max_) { i = M - 2; frac = 1.0; return; }
    const double x = (qa - qa_min_) / step_;
    i = static_cast<int>(x);
    if (i > M - 2) i = M - 2;
    frac = x - i;
  }

  // ---- stages
  void command_stage(double t, VectorXd& out) const {
    const auto v = command_.at(t);
    out(0) = v.q;
    out(1) = v.rate;
    out(2) = command_.value(t + h_ * n_);
  }

  double sample(int i) const { return ring_((head_ + i) % n_); }
  // The preview window's interval coefficients, cached per sample as PreviewFilter does.
  struct Interval {
    double e, drive;
  };
  Interval interval(double x_near, double x_far, double d) const {
    if (!(d > 0.0)) return {1.0, 0.0};
    const double T = tc(0.5 * (x_near + x_far));
    const double r = d / T;
    const double e = std::exp(-r);
    const double one_minus_e = -std::expm1(-r);
    return {e, x_near - e * x_far - (x_near - x_far) * one_minus_e / r};
  }
  double backward_step(double y_far, double x_near, double x_far, double d) const {
    const Interval c = interval(x_near, x_far, d);
    return c.e * y_far + c.drive;
  }
  void store_interval(int i) {
    const int k = (head_ + i) % n_;
    const Interval c = interval(ring_(k), sample(i + 1), h_);
    decay_(k) = c.e;
    drive_(k) = c.drive;
  }
  void backward_pass() {
    const int lanes = static_cast<int>(E_.size()), len = (n_ - 2) / lanes;
    const auto slot = [&](int i) {
      const int k = head_ + i;
      return k >= n_ ? k - n_ : k;
    };
    E_.setOnes();
    G_.setZero();
    for (int i = n_ - 2; i >= 1 + lanes * len; --i) {
      const int k = slot(i);
      G_(lanes - 1) = decay_(k) * G_(lanes - 1) + drive_(k);
      E_(lanes - 1) *= decay_(k);
    }
    for (int j = len - 1; j >= 0; --j) {
      for (int c = 0; c < lanes; ++c) {
        const int k = slot(1 + c * len + j);
        G_(c) = decay_(k) * G_(c) + drive_(k);
        E_(c) *= decay_(k);
      }
    }
    double y = sample(n_ - 1);
    for (int c = lanes - 1; c >= 0; --c) y = E_(c) * y + G_(c);
    y1_ = y;
    y0_ = decay_(head_) * y + drive_(head_);
  }
  void preview_stage(double t, const VectorXd& in, VectorXd& out) const {
    const double qc = in(0), rate = in(1);
    double tau = t - t_front_;
    if (tau < 0.0) tau = 0.0;
    if (tau > h_) tau = h_;
    const double w0 = sample(0), w1 = sample(1);
    const double x_t = w0 + (w1 - w0) * (tau / h_);
    const double y = backward_step(y1_, x_t, w1, h_ - tau);
    const double T = tc(qc);
    const double dy = (y - qc) / T;
    const double dT = tc_slope(qc) * rate;
    out(0) = y;
    out(1) = dy;
    out(2) = (dy - rate) / T - dy * dT / T;
  }
  void zeros_stage(const VectorXd& in, VectorXd& out) const {
    out(0) = in(0) - (1 / l2_ + 1 / l3_) * in(1) + (1 / (l2_ * l3_)) * in(2);
  }

  // Eq. (7) H (4x4 over joints 0..3) and C of the pinned robot: the closed form of
  // SpringyDip::fixed_dynamics, into dynamic storage.
  void model(const VectorXd& x) {
    const double q1 = x(0), q2 = x(1), q3 = x(2), dq1 = x(3), dq2 = x(4), dq3 = x(5);
    const double s1 = std::sin(q1), c1 = std::cos(q1), s3 = std::sin(q3), c3 = std::cos(q3);
    const double s13 = s1 * c3 + c1 * s3, c13 = c1 * c3 - s1 * s3;
    const double a2 = p_.l1 + q2 + p_.c2, a3 = p_.l1 + p_.l2 + q2;
    const double mom1 = p_.m1 * p_.c1 + p_.m2 * a2 + p_.m3 * a3;
    const double mc3 = p_.m3 * p_.c3, m23 = p_.m2 + p_.m3, m = p_.m1 + m23;
    const double hx3 = -mc3 * s13, hy3 = mc3 * c13;
    const double hx1 = -mom1 * c1 + hx3, hy1 = -mom1 * s1 + hy3;
    const double H11 = p_.m1 * p_.c1 * p_.c1 + p_.m2 * a2 * a2 + p_.m3 * (a3 * a3 + p_.c3 * p_.c3) +
                       2 * mc3 * a3 * s3 + p_.I1 + p_.I2 + p_.I3;
    H_(0, 0) = m;
    H_(0, 1) = hx1;
    H_(0, 2) = -m23 * s1;
    H_(0, 3) = hx3;
    H_(1, 1) = H11;
    H_(1, 2) = mc3 * c3;
    H_(1, 3) = mc3 * (p_.c3 + a3 * s3) + p_.I3;
    H_(2, 2) = m23;
    H_(2, 3) = mc3 * c3;
    H_(3, 3) = mc3 * p_.c3 + p_.I3;
    for (int i = 1; i < 4; ++i)
      for (int j = 0; j < i; ++j) H_(i, j) = H_(j, i);
    const double w3 = dq1 + dq3, d12 = dq1 * dq2, d11 = dq1 * dq1;
    const double k_e1 = -mom1 * d11, k_n1 = 2 * m23 * d12, k_e3 = -mc3 * w3 * w3;
    C_(0) = -k_e1 * s1 - k_n1 * c1 + k_e3 * c13;
    const double m2a2_m3a3 = p_.m2 * a2 + p_.m3 * a3;
    C_(1) = 2 * d12 * (m2a2_m3a3 + mc3 * s3) + mc3 * a3 * c3 * (w3 * w3 - d11) + p_.g * hy1;
    C_(2) = -m2a2_m3a3 * d11 - mc3 * w3 * w3 * s3 + p_.g * m23 * c1;
    C_(3) = mc3 * (2 * d12 * s3 - a3 * d11 * c3) + p_.g * hy3;
    cx_ = (-mom1 * s1 + mc3 * c13) / m;
    mass_ = m;
  }

  void law_stage(const VectorXd& in, VectorXd& out) {
    model(in);
    const double g = p_.g;
    const double L = H_.row(1).tail(3).dot(in.segment(3, 3));
    const double dL = -mass_ * g * cx_;
    const double ddL = -g * H_.row(0).tail(3).dot(in.segment(3, 3));
    const double qa = in(2);
    // Plant coefficients and the same safety test as laws::plant_ys.
    const double D = H_(0, 1) * H_(1, 3) - H_(1, 1) * H_(0, 3);
    const double scale = std::abs(H_(0, 1) * H_(1, 3)) + std::abs(H_(1, 1) * H_(0, 3));
    double Y1 = Y1_, Y2 = Y2_, Tc = Tc_;
    safe_ = false;
    if (std::abs(D) > 1e-6 * scale && std::isfinite(D)) {
      const double y1 = H_(0, 1) / D, y2 = H_(1, 1) / (g * D), tc2 = -y2 / y1;
      if (std::isfinite(tc2) && std::isfinite(y1) && tc2 >= 1e-6 && tc2 <= 100.0) {
        Y1 = y1, Y2 = y2, Tc = std::sqrt(tc2);
        safe_ = true;
        safe_Y1_ = Y1, safe_Y2_ = Y2, safe_Tc_ = Tc;
      }
    }
    // Characteristic polynomial prod (s - lambda_i), expanded one root at a time.
    const double roots[4] = {l1_, l2_, l3_, -1.0 / Tc};
    poly_.setZero();
    poly_(0) = 1.0;
    for (int k = 0; k < 4; ++k) {
      for (int j = k + 1; j >= 1; --j) poly_(j) = poly_(j - 1) - roots[k] * poly_(j);
      poly_(0) = -roots[k] * poly_(0);
    }
    const double kq = -poly_(0) / Y1;
    const double kdd = -poly_(3), kd = -poly_(2) + poly_(0) * Y2 / Y1, kL = -poly_(1);
    out(0) = kdd * ddL + kd * dL + kL * L + kq * (qa - in(6));
  }

  // Eq. (21) as printed: unknowns (tau3, q1'', q2'', q3''), the H and C of law_stage.
  void torque_stage(const VectorXd& in, VectorXd& out) {
    const double g = p_.g;
    A_.col(0) << 0.0, 0.0, 0.0, -1.0;
    A_.rightCols(3) = H_.rightCols(3);
    const double tau_s = -p_.K * in(1) - p_.D * in(4);
    rhs_ << -in(6) / g - C_(0), -C_(1), tau_s - C_(2), -C_(3);
    lu_.compute(A_);
    z_ = lu_.solve(rhs_);
    out(0) = z_(0);
  }

  void update(double t) {
    ring_(head_) = cmd_(2);  // qc_ahead, from the command stage of this tick
    head_ = (head_ + 1) % n_;
    store_interval(n_ - 2);
    t_front_ = t + h_;
    backward_pass();
    if (safe_) Y1_ = safe_Y1_, Y2_ = safe_Y2_, Tc_ = safe_Tc_;
  }

  robots::SpringyDipParams<double> p_;
  laws::Command<> command_;
  int n_;
  double h_, l1_, l2_, l3_;
  VectorXd values_, slopes_;
  double qa_min_ = 0, qa_max_ = 0, step_ = 0;
  VectorXd ring_, decay_, drive_, E_, G_;
  int head_ = 0;
  double t_front_ = 0, y0_ = 0, y1_ = 0;
  double Y1_, Y2_, Tc_, safe_Y1_ = 0, safe_Y2_ = 0, safe_Tc_ = 0;
  bool safe_ = false;
  MatrixXd H_, A_;
  VectorXd C_, rhs_, z_, poly_;
  double cx_ = 0, mass_ = 0;
  Eigen::PartialPivLU<MatrixXd> lu_;
  VectorXd x_, cmd_, af_, u_, law_in_, lddd_, tm_in_, tau_;
  std::vector<Stage> stages_;
};

}  // namespace monopod::bench::baseline
