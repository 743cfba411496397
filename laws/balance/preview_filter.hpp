// PreviewFilter<N, S, M>: the acausal filter AF = 1/(1 - Tc s) of the balance controller,
// run backwards in time over a preview window of N future command samples.
//
// Gamba & Featherstone, ICRA 2021, Section V (eq. 19 and the text after it); Featherstone,
// "A simple model of balancing in the plane and a simple preview balance controller" [3].
//
// What it computes. The filter ODE is y - Tc y' = qc, i.e. y(t) = (1/Tc) int_t^inf
// exp(-(tau - t)/Tc) qc(tau) dtau for constant Tc (a low-pass filter running backwards).
// Tc varies with the balanced configuration at each future instant: Tc(qc(tau)) is read
// from a TcTable (C1 cubic interpolation in a table precomputed at construction by the static
// balance, see balanced_tc_table() in balance_law.hpp), so the hot loop has no Newton solve.
// The window w_i = qc(t_k + i h), i = 0..N-1 (horizon (N-1) h), is integrated backwards from
// the terminal condition y(t_k + (N-1) h) = w_{N-1} with the exact exponential solution for
// an input that is linear between samples and a Tc held at the interval's midpoint value:
//     e = exp(-h/T),   y_i = e y_{i+1} + w_i - e w_{i+1} - T (w_i - w_{i+1}) (1 - e) / h.
// The error of the finite window is exp(-(N-1) h / Tc) |y - qc| at the far end: choose the
// horizon several Tc long (8 Tc gives 3e-4 of the lead, 16 Tc 1e-7).
// Outputs (exact relations of the ODE, which avoid differentiating the command twice):
//     y' = (y - qc) / Tc,    y'' = (y' - qc') / Tc - y' Tc' / Tc,   Tc' = dTc/dqa(qc) qc'
// (the last term vanishes for constant Tc; it is the derivative of Tc(qc(t)) along the
// command, continuous because the table is C1).
//
// Timing. update(t_k, h) runs once per tick, after the outputs of tick k: it drops w_0 and
// appends sig::qc_ahead, which must be qc(t_k + N h) = the far end of the NEXT window
// (preview_horizon() = N h; give the same horizon to laws::Command). It then recomputes the
// backward pass and stores y(t_{k+1}) and y(t_{k+2}). output(t) for t in [t_{k+1}, t_{k+2}]
// (a continuous-mode runner evaluates inside the tick) propagates y exactly from
// y(t_{k+2}) back to t over the first interval, so output() is O(1).
//
// Cost: each interval's coefficients (e, and the input part of y_i) depend only on its two
// samples, so they are computed once, when the far sample is appended, and kept beside the
// window. y(t_{k+1}) = (intervals 1..N-2 composed)(w_{N-1}) is the composition of the last
// N - 2 interval maps: an AffineWindow (laws/balance/affine_window.hpp) keeps it with a worst-case
// constant cost per tick (block-wise prefix and suffix compositions, the suffixes built in
// the background, no O(N) flip on any tick) and without inverses, so rounding does not
// accumulate over ticks. An interval's map needs 1 - e = -expm1(-h/T) (accurate for the
// small h/T of a tick) and e itself, taken as 1 - (1 - e) (within 2 ulp of exp(-h/T) for
// h/T <= 1/2; exp beyond): one transcendental call. update() is one table lookup and one
// expm1, plus about 10 multiply-adds whatever N; output() one cell lookup for Tc and
// dTc/dqa and, inside the first interval, one more lookup and expm1; at the window's
// front t_{k+1} (a tick start) y is the stored y(t_{k+1}) (the first interval's
// coefficients were computed when its far sample was appended): one expm1 per tick for a
// sampled controller. State: 5 N scalars.
// The composition is the O(N) backward sweep's, reassociated: the outputs agree with the
// sweep to rounding (tests/laws/test_preview_window.cpp keeps the sweep as the reference).
//
// Lookahead (PreviewFilter<N, S, M, Ahead>, constructed with lookahead L in [0, Ahead]): the
// outputs can be read up to L ticks past the window's front, as the state L ticks on would
// give them (to rounding), for a runner whose steps run across ticks (sim::LoopOptions::
// ticks_per_step). The state keeps L more samples (qc_ahead leads by (N + L) h), so the
// windows m = 1..L ticks on are all in the ring; at each update the y1 of window m is
//     y1_m = Y_0(m + 1) + Phi(m + 1, N - 1) (Y_m(N - 1) - w_{N-1}),
// indices counting samples from the front: Y_0 the front window's solution continued
// forward over the intervals 1..m (y_{i+1} = (y_i - drive_i) / decay_i), Phi(i, j) the
// product of the decays of the intervals i..j-1 (the solutions of the same linear ODE differ
// only by their far-end values, carried back by Phi), Y_m(N - 1) - w_{N-1} summed over the
// intervals beyond the front window. O(L) per update; output() then steps from y1_m as it
// does from y1. Window m's output at a tick differs from window m - 1's by
// Phi(m, N - 1 + m - 1) (Y_m(N - 2 + m) - w_{N-2+m}) ~ exp(-(N - 2) h / Tc) h qc'(far end):
// the jump a tick makes in the outputs (tests/laws/test_preview_filter.cpp measures it on the
// ICRA command). With L = 0 (the default) the filter is the one described above, bit for bit.
//
// Start. initial_state() has an empty window: output is y = qc, y' = y'' = 0 with
// Fault::preview_underrun until N samples have been pushed. primed_state(qc_at, t0)
// fills the window from a callable (for example laws::Command::value) and is valid at once.
//
// Ports
//   inputs   sig::qc        [rad]    1   command now (direct feedthrough: y', y'')
//            sig::qc_rate   [rad/s]  1   its derivative now
//            sig::qc_ahead  [rad]    1   qc(t + N h), read by update() only
//   outputs  sig::af        [rad, rad/s, rad/s^2]  3   (y, y', y'')
//            sig::preview_status     fault bits: preview_underrun (window not full, or ticks
//                                    of the wrong length), nonfinite_input (a non-finite
//                                    sample, replaced by the previous one, is in the window,
//                                    or qc/qc_rate are not finite), nonfinite_output
//   direct feedthrough: yes (qc, qc_rate).
#pragma once

#include <string_view>

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include <monopod/block.hpp>
#include <monopod/laws/balance/affine_window.hpp>
#include <monopod/laws/balance/pole_placement.hpp>
#include <monopod/laws/balance/signals.hpp>

namespace monopod::laws {

// Tc [s] against qa [rad] on a uniform grid of M nodes over [qa_min, qa_max]; cubic Hermite
// interpolation with central-difference node slopes (one-sided at the ends), clamped (slope 0)
// outside the range.
// Why cubic and not linear: the filter's y'' contains Tc' = dTc/dqa qc'; with linear
// interpolation dTc/dqa jumps at every node, so u would jump each time the command crosses a
// node (about every 0.02 rad with 129 nodes over 3 rad). The Hermite table is C1: Tc and
// dTc/dqa are continuous, and its error is O(step^3) instead of O(step^2).
template <class S, int M = 129>
class TcTable {
  static_assert(M >= 2, "monopod: a TcTable needs at least 2 nodes");

 public:
  static constexpr int nodes = M;

  // Samples tc_of_qa(qa) at the M nodes (construction time only: may be expensive).
  template <class F>
  TcTable(S qa_min, S qa_max, F&& tc_of_qa) : qa_min_(qa_min), qa_max_(qa_max) {
    if (!(monopod::value_of(qa_max) > monopod::value_of(qa_min)) || !detail::finite(qa_min) ||
        !detail::finite(qa_max))
      throw std::invalid_argument("qa_max = " + detail::number(monopod::value_of(qa_max)) +
                                  ", should be finite and > qa_min = " +
                                  detail::number(monopod::value_of(qa_min)));
    step_ = (qa_max_ - qa_min_) / S(M - 1);
    inv_step_ = S(M - 1) / (qa_max_ - qa_min_);
    for (int i = 0; i < M; ++i) {
      const S qa = qa_min_ + S(i) * step_;
      values_[idx(i)] = S(tc_of_qa(qa));
      const double v = monopod::value_of(values_[idx(i)]);
      if (!(v > 0.0) || !std::isfinite(v))
        throw std::invalid_argument("Tc(qa = " + detail::number(monopod::value_of(qa)) +
                                    ") = " + detail::number(v) + ", should be > 0 and finite (s)");
    }
    for (int i = 0; i < M; ++i) {
      const int lo = i > 0 ? i - 1 : 0, hi = i < M - 1 ? i + 1 : M - 1;
      slopes_[idx(i)] = (values_[idx(hi)] - values_[idx(lo)]) / (S(hi - lo) * step_);
    }
  }

  // A table whose value is Tc everywhere (linear-plant tests, fixed designs).
  static TcTable constant(S Tc) {
    return TcTable(S(-1), S(1), [Tc](S) { return Tc; });
  }

  [[nodiscard]] S operator()(const S& qa) const noexcept {
    const Where w = locate(qa);
    const S u = w.frac, u2 = u * u, u3 = u2 * u;
    return (S(2) * u3 - S(3) * u2 + S(1)) * values_[w.i] + (u3 - S(2) * u2 + u) * step_ * slopes_[w.i] +
           (S(3) * u2 - S(2) * u3) * values_[w.i + 1] + (u3 - u2) * step_ * slopes_[w.i + 1];
  }
  // dTc/dqa [s/rad], continuous inside the table, 0 outside.
  [[nodiscard]] S slope(const S& qa) const noexcept {
    if (!detail::finite(qa) || qa < qa_min_ || qa > qa_max_) return S(0);
    const Where w = locate(qa);
    const S u = w.frac, u2 = u * u;
    return ((S(6) * u2 - S(6) * u) * (values_[w.i] - values_[w.i + 1])) * inv_step_ +
           (S(3) * u2 - S(4) * u + S(1)) * slopes_[w.i] + (S(3) * u2 - S(2) * u) * slopes_[w.i + 1];
  }
  // Tc and dTc/dqa from one cell lookup: the same numbers as operator() and slope().
  struct ValueAndSlope {
    S value, slope;
  };
  [[nodiscard]] ValueAndSlope value_and_slope(const S& qa) const noexcept {
    const Where w = locate(qa);
    const S u = w.frac, u2 = u * u, u3 = u2 * u;
    const S v = (S(2) * u3 - S(3) * u2 + S(1)) * values_[w.i] + (u3 - S(2) * u2 + u) * step_ * slopes_[w.i] +
                (S(3) * u2 - S(2) * u3) * values_[w.i + 1] + (u3 - u2) * step_ * slopes_[w.i + 1];
    if (!detail::finite(qa) || qa < qa_min_ || qa > qa_max_) return {v, S(0)};
    const S d = ((S(6) * u2 - S(6) * u) * (values_[w.i] - values_[w.i + 1])) * inv_step_ +
                (S(3) * u2 - S(4) * u + S(1)) * slopes_[w.i] + (S(3) * u2 - S(2) * u) * slopes_[w.i + 1];
    return {v, d};
  }
  [[nodiscard]] S qa_min() const noexcept { return qa_min_; }
  [[nodiscard]] S qa_max() const noexcept { return qa_max_; }
  [[nodiscard]] const std::array<S, M>& values() const noexcept { return values_; }

 private:
  static constexpr std::size_t idx(int i) noexcept { return static_cast<std::size_t>(i); }
  struct Where {
    std::size_t i;
    S frac;
  };
  [[nodiscard]] Where locate(const S& qa) const noexcept {
    if (!detail::finite(qa)) return {idx((M - 1) / 2), S(0)};
    if (qa <= qa_min_) return {0, S(0)};
    if (qa >= qa_max_) return {idx(M - 2), S(1)};
    const S x = (qa - qa_min_) * inv_step_;  // the cell and the fraction in it, without a division
    int i = static_cast<int>(monopod::value_of(x));  // the cell index has no derivative
    if (i > M - 2) i = M - 2;
    if (i < 0) i = 0;
    return {idx(i), x - S(i)};
  }

  S qa_min_, qa_max_, step_, inv_step_;
  std::array<S, M> values_{};
  std::array<S, M> slopes_{};
};

template <int N, class S = double, int M = 129, int Ahead = 0>
struct PreviewFilter {
  static constexpr std::string_view name = "preview_filter";  // chain.named<"preview_filter">()
  static_assert(N >= 2, "monopod: PreviewFilter needs a window of at least 2 samples");
  static_assert(Ahead >= 0 && (Ahead == 0 || Ahead <= N - 3),
                "monopod: PreviewFilter's lookahead capacity must be in [0, N - 3]");

  using scalar = S;
  using inputs = signals<sig::qc, sig::qc_rate, sig::qc_ahead>;
  using outputs = signals<sig::af, sig::preview_status>;
  static constexpr bool direct_feedthrough = true;
  static constexpr int window = N;
  static constexpr int max_lookahead = Ahead;  // ticks of lookahead the state has room for
  static constexpr int capacity = N + Ahead;   // ring slots

  // The intervals 1..N-2 that the window aggregates (interval 0 is applied on its own).
  static constexpr int aggregated = N - 2;
  static constexpr bool uses_window = aggregated >= 2;
  using window_type = AffineWindow<S, uses_window ? aggregated : 2>;

  struct state {
    std::array<S, capacity> ring{};  // w_i = ring[(head + i) % capacity]
    // Interval from w_i to w_{i+1}, stored in w_i's slot: y_i = decay y_{i+1} + drive.
    std::array<S, capacity> decay{}, drive{};
    window_type intervals{};  // composition of the intervals 1 .. N - 2 of the window at the front
    int head = 0;
    int count = 0;            // samples pushed so far, saturates at N + lookahead
    int bad_ticks = 0;        // ticks for which a substituted (non-finite) sample stays in the window
    int mistimed_ticks = 0;   // ticks for which a wrong-length tick corrupts the window
    double t_front = 0.0;     // time of w_0 [s]
    S y0 = S(0), y1 = S(0);   // y(t_front), y(t_front + h)
    // Lookahead: ahead[m - 1] = y(t_front + (m + 1) h) of the window m ticks on, for m from 1
    // to the lookahead: the y1 that update() will store m ticks from now.
    std::array<S, Ahead> ahead{};
  };

  // h: sample period of the window [s] = the controller tick; table: Tc(qa); lookahead: ticks
  // the outputs can be read ahead of the window's front (0 .. Ahead; see "Lookahead").
  PreviewFilter(S sample_period, TcTable<S, M> table, int lookahead = 0)
      : h_(sample_period), table_(std::move(table)), lookahead_(lookahead) {
    const double h = monopod::value_of(sample_period);
    if (!(h > 0.0) || !std::isfinite(h))
      throw std::invalid_argument("sample_period = " + detail::number(h) +
                                  ", should be > 0 and finite (s)");
    if (lookahead < 0 || lookahead > Ahead)
      throw std::invalid_argument("lookahead = " + std::to_string(lookahead) + ", should be in [0, " +
                                  std::to_string(Ahead) + "] (ticks, the capacity Ahead)");
  }
  // Constant Tc [s].
  PreviewFilter(S sample_period, S Tc, int lookahead = 0)
      : PreviewFilter(sample_period, TcTable<S, M>::constant(Tc), lookahead) {}

  [[nodiscard]] S sample_period() const noexcept { return h_; }
  // The lead that sig::qc_ahead must have: qc_ahead(t) = qc(t + preview_horizon()).
  [[nodiscard]] double preview_horizon() const noexcept { return monopod::value_of(h_) * (N + lookahead_); }
  // Ticks the outputs can be read past the window's front tick (0: only inside it).
  [[nodiscard]] int lookahead() const noexcept { return lookahead_; }
  // Span of one window, (N - 1) h [s].
  [[nodiscard]] double window_span() const noexcept { return monopod::value_of(h_) * (N - 1); }
  [[nodiscard]] const TcTable<S, M>& tc_table() const noexcept { return table_; }
  // Ticks of warm-up that fill the window (Chain::prime runs them before t0).
  [[nodiscard]] int preroll_ticks() const noexcept { return N + lookahead_; }

  state initial_state() const { return state{}; }

  // A full window w_i = qc_at(t0 + i h), valid from the first output at t0.
  template <class F>
  state primed_state(F&& qc_at, double t0) const {
    state s{};
    for (int i = 0; i < samples(); ++i) {
      const S w = S(qc_at(t0 + monopod::value_of(h_) * i));
      s.ring[static_cast<std::size_t>(i)] = detail::finite(w) ? w : (i > 0 ? s.ring[static_cast<std::size_t>(i - 1)] : S(0));
      if (!detail::finite(w)) s.bad_ticks = i + 1;
      s.count = i + 1;
      if (s.count >= 2) append_interval(s, false);
    }
    s.t_front = t0;
    backward_pass(s);
    return s;
  }

  template <class In, class Out>
  void output(const state& s, const In& in, Out& out, double t) const {
    const S qc = get<sig::qc>(in);
    const S rate = get<sig::qc_rate>(in);
    Fault f = Fault::none;
    if (s.bad_ticks > 0) f |= Fault::nonfinite_input;
    if (s.mistimed_ticks > 0) f |= Fault::preview_underrun;
    auto& af = get<sig::af>(out);
    if (!detail::finite(qc) || !detail::finite(rate)) {
      af << (detail::finite(qc) ? qc : S(0)), S(0), S(0);
      get<sig::preview_status>(out) = f | Fault::nonfinite_input;
      return;
    }
    if (s.count < samples()) {
      af << qc, S(0), S(0);
      get<sig::preview_status>(out) = f | Fault::preview_underrun;
      return;
    }
    const S y = value_at(s, t);
    const auto tc = table_.value_and_slope(qc);
    // One reciprocal for the three divisions by Tc (rounding differs from dividing by
    // at most an ulp or two).
    const S inv_T = S(1) / tc.value;
    const S dy = (y - qc) * inv_T;
    const S dT = tc.slope * rate;
    const S ddy = (dy - rate - dy * dT) * inv_T;
    af << y, dy, ddy;
    if (!detail::all_finite(af)) {
      af << qc, S(0), S(0);
      f |= Fault::nonfinite_output;
    }
    get<sig::preview_status>(out) = f;
  }

  template <class In>
  void update(state& s, const In& in, double t, double dt) const {
    S w = get<sig::qc_ahead>(in);
    if (s.bad_ticks > 0) --s.bad_ticks;
    if (s.mistimed_ticks > 0) --s.mistimed_ticks;
    if (!detail::finite(w)) {
      w = s.count > 0 ? far_end(s) : S(0);
      s.bad_ticks = samples();
    }
    const double h = monopod::value_of(h_);
    if (!(std::abs(dt - h) <= 1e-9 * h)) s.mistimed_ticks = samples();
    bool slid = false;
    if (s.count < samples()) {
      s.ring[static_cast<std::size_t>((s.head + s.count) % capacity)] = w;
      ++s.count;
    } else {
      s.ring[static_cast<std::size_t>((s.head + s.count) % capacity)] = w;  // the slot of w_0 when full to capacity
      s.head = (s.head + 1) % capacity;
      slid = true;
    }
    if (s.count >= 2) append_interval(s, slid);  // the interval that ends at w
    s.t_front = t + dt;
    if (s.count == samples()) backward_pass(s);
  }

  // The window's sample i (0 = now), for inspection and tests.
  [[nodiscard]] S sample(const state& s, int i) const noexcept {
    return s.ring[static_cast<std::size_t>((s.head + i) % capacity)];
  }

 private:
  // Samples held: the window's N and the lookahead's.
  [[nodiscard]] int samples() const noexcept { return N + lookahead_; }
  [[nodiscard]] S far_end(const state& s) const noexcept {
    return s.ring[static_cast<std::size_t>((s.head + s.count - 1) % capacity)];
  }

  // One interval of the exact backward solution, of length d [s] with input linear from
  // x_near to x_far: y_near = e y_far + drive.
  struct Interval {
    S e, drive;
  };
  [[nodiscard]] Interval interval(const S& x_near, const S& x_far, const S& d) const noexcept {
    if (!(d > S(0))) return {S(1), S(0)};
    const S T = table_(S(0.5) * (x_near + x_far));
    const S r = d / T;
    // 1 - e from expm1 (accurate where e is near 1), and e = 1 - (1 - e): its relative
    // error is half an ulp plus (1 - e)/e times that of expm1, under 2 ulp for r <= 1/2
    // (e >= 0.6; a tick of h = Tc/100 gives r = 0.01). So one transcendental call serves
    // both; a longer interval takes exp itself.
    using std::exp;
    const S one_minus_e = -monopod::expm1_of(S(-r));
    const S e = r <= S(0.5) ? S(S(1) - one_minus_e) : S(exp(-r));
    return {e, x_near - e * x_far - (x_near - x_far) * one_minus_e / r};
  }
  [[nodiscard]] S backward_step(const S& y_far, const S& x_near, const S& x_far, const S& d) const noexcept {
    const Interval c = interval(x_near, x_far, d);
    return c.e * y_far + c.drive;
  }
  // Coefficients of the interval from window sample i to i + 1, kept in sample i's slot.
  void store_interval(state& s, int i) const noexcept {
    const auto k = static_cast<std::size_t>((s.head + i) % capacity);
    const Interval c = interval(s.ring[k], sample(s, i + 1), h_);
    s.decay[k] = c.e;
    s.drive[k] = c.drive;
  }

  // Stores the interval that ends at the newest sample, and pushes into the window the
  // interval that has just become the front window's last (N - 2 -> N - 1): the newest one
  // without lookahead; with lookahead the one stored `lookahead` ticks ago, and none while
  // the lookahead samples beyond the front window are being filled in. slid: the front moved.
  void append_interval(state& s, bool slid) const noexcept {
    const int newest = s.count - 2;
    store_interval(s, newest);
    if constexpr (uses_window) {
      const int last = slid ? N - 2 : newest;
      if (last > N - 2) return;
      const auto k = static_cast<std::size_t>((s.head + last) % capacity);
      s.intervals.push({s.decay[k], s.drive[k]}, [&](int d) {
        const int i = last - d;  // window index of the interval d pushes back
        if (i < 0) return AffineMap<S>{};
        const auto j = static_cast<std::size_t>((s.head + i) % capacity);
        return AffineMap<S>{s.decay[j], s.drive[j]};
      });
    }
  }

  // y1 = the intervals 1..N-2 composed, applied to w_{N-1}; y0 one interval nearer.
  void backward_pass(state& s) const noexcept {
    S y = sample(s, N - 1);
    if constexpr (uses_window) {
      y = s.intervals.apply(y);
    } else {
      for (int i = N - 2; i >= 1; --i) {
        const auto k = static_cast<std::size_t>((s.head + i) % capacity);
        y = s.decay[k] * y + s.drive[k];
      }
    }
    const auto k0 = static_cast<std::size_t>(s.head);
    s.y1 = y;
    s.y0 = s.decay[k0] * y + s.drive[k0];
    if constexpr (Ahead > 0) {
      if (lookahead_ > 0) look_ahead(s);
    }
  }

  // The y1 of the windows 1 .. lookahead ticks on (see "Lookahead" in the header): the
  // front window's solution Y_0 continued forward, y_{i+1} = (y_i - drive_i) / decay_i, plus
  // the difference the later far ends make, Phi(m + 1, N - 1) (Y_m(N - 1) - w_{N-1}), with
  // Y_m(N - 1) - w_{N-1} accumulated over the intervals beyond the front window.
  void look_ahead(state& s) const noexcept {
    auto slot = [&](int i) { return static_cast<std::size_t>((s.head + i) % capacity); };
    S a0;  // Phi(1, N - 1): the product of the decays of the intervals 1 .. N - 2
    if constexpr (uses_window) {
      a0 = s.intervals.aggregate().e;
    } else {
      a0 = S(1);
      for (int i = 1; i <= N - 2; ++i) a0 *= s.decay[slot(i)];
    }
    S y = s.y1, P = S(1), Q = S(1), D = S(0);
    for (int m = 1; m <= lookahead_; ++m) {
      const auto km = slot(m);
      y = (y - s.drive[km]) / s.decay[km];  // Y_0(m + 1)
      P *= s.decay[km];                     // Phi(1, m + 1)
      const auto kf = slot(N - 2 + m);      // the interval from w_{N-2+m} to w_{N-1+m}
      D += Q * (s.decay[kf] * sample(s, N - 1 + m) + s.drive[kf] - sample(s, N - 2 + m));
      Q *= s.decay[kf];                     // Phi(N - 1, N - 1 + m)
      s.ahead[static_cast<std::size_t>(m - 1)] = y + (a0 / P) * D;
    }
  }

  // y(t) inside the first interval [t_front, t_front + h]: the exact step from y1 back to t;
  // with lookahead, inside interval m (t_front + m h, t_front + (m + 1) h], m <= lookahead,
  // the same step from the y1 of the window m ticks on.
  [[nodiscard]] S value_at(const state& s, double t) const noexcept {
    const double h = monopod::value_of(h_);
    double tau = t - s.t_front;  // position inside the first interval
    // At the window's front (the tick start, up to the rounding of t) the step is the
    // stored first interval: y0, with no exp or expm1.
    if (tau <= 8.0 * std::numeric_limits<double>::epsilon() * std::abs(s.t_front)) return s.y0;
    int m = 0;
    if constexpr (Ahead > 0) {
      if (tau > h && lookahead_ > 0) {
        // A t on a later tick (up to 1e-9 of a tick past it, the rounding of t) is the end
        // of the window before it, as t_{k+1} is the end of window k in a step per tick.
        m = static_cast<int>(std::ceil(tau / h - 1e-9)) - 1;
        if (m > lookahead_) m = lookahead_;
        tau -= m * h;
        if (tau < 0.0) tau = 0.0;
      }
    }
    if (tau > h) tau = h;
    const S w0 = sample(s, m);
    const S w1 = sample(s, m + 1);
    const S x_t = w0 + (w1 - w0) * S(tau / h);
    const S y1 = m == 0 ? s.y1 : s.ahead[static_cast<std::size_t>(m - 1)];
    return backward_step(y1, x_t, w1, S(h - tau));
  }

  S h_;
  TcTable<S, M> table_;
  int lookahead_ = 0;
};

}  // namespace monopod::laws
