// Command<S, Cap>: a command generator for the balance controller (no inputs).
//
// A fixed-capacity list of segments, each starting where the previous one ended:
//   hold(duration)                      qc constant
//   ramp(rate, target)                  qc moves to target at |rate| [rad/s]
//   sine(amplitude, frequency, cycles)  qc = q_start + A sin(2 pi f (t - t_start)), whole cycles
// Before the schedule's start time qc is the initial value; after its last segment qc holds
// the final value. qc_accel is 0 where it is undefined (the corners of ramps, where it is an
// impulse: the zero-insertion-after-filter design never needs it there).
// qc_ahead = qc(t + horizon) feeds laws::PreviewFilter: give it horizon =
// PreviewFilter::preview_horizon() (N samples x period).
//
// icra2021_tracking() is our reading of the ICRA 2021 Section VI sequence (see the comment
// there and docs/modeling.md, "Balance laws").
//
// Ports
//   inputs   none (time only)
//   outputs  sig::qc        [rad]
//            sig::qc_rate   [rad/s]
//            sig::qc_accel  [rad/s^2]
//            sig::qc_ahead  [rad]     qc(t + horizon)
//   direct feedthrough: no (outputs depend on t only). Stateless. value(t) is O(Cap).
#pragma once

#include <string_view>

#include <array>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <Eigen/Core>

#include <monopod/block.hpp>
#include <monopod/laws/balance/pole_placement.hpp>
#include <monopod/laws/balance/signals.hpp>

namespace monopod::laws {

enum class SegmentKind { hold, ramp, sine };

// A schedule under construction. Cap segments at most; every call validates its arguments.
template <class S = double, int Cap = 16>
class Schedule {
 public:
  struct Segment {
    SegmentKind kind;
    double t_start, duration;  // [s]
    S q_start, q_end;          // [rad]
    S rate;                    // ramp: signed rate [rad/s]
    S amplitude, omega;        // sine: [rad], [rad/s]
  };

  Schedule(double t_start, S q_initial) : t_start_(t_start), q_initial_(q_initial), t_end_(t_start), q_end_(q_initial) {
    if (!std::isfinite(t_start)) throw std::invalid_argument("t_start = " + detail::number(t_start) + ", should be finite (s)");
    if (!detail::finite(q_initial))
      throw std::invalid_argument("q_initial = " + detail::number(monopod::value_of(q_initial)) + ", should be finite (rad)");
  }

  Schedule& hold(double duration) {
    positive("duration", duration);
    push({SegmentKind::hold, t_end_, duration, q_end_, q_end_, S(0), S(0), S(0)});
    return *this;
  }
  Schedule& ramp(S rate, S target) {
    positive("rate", monopod::value_of(rate));
    if (!detail::finite(target))
      throw std::invalid_argument("target = " + detail::number(monopod::value_of(target)) + ", should be finite (rad)");
    const S dq = target - q_end_;
    const double duration = std::abs(monopod::value_of(dq)) / monopod::value_of(rate);
    if (duration == 0.0) return *this;  // already there
    const S signed_rate = dq > S(0) ? rate : S(-rate);
    push({SegmentKind::ramp, t_end_, duration, q_end_, target, signed_rate, S(0), S(0)});
    return *this;
  }
  Schedule& sine(S amplitude, S frequency, int cycles) {
    if (!detail::finite(amplitude))
      throw std::invalid_argument("amplitude = " + detail::number(monopod::value_of(amplitude)) + ", should be finite (rad)");
    positive("frequency", monopod::value_of(frequency));
    if (cycles < 1) throw std::invalid_argument("cycles = " + std::to_string(cycles) + ", should be >= 1");
    const double duration = cycles / monopod::value_of(frequency);
    push({SegmentKind::sine, t_end_, duration, q_end_, q_end_, S(0), amplitude,
          S(2 * std::numbers::pi) * frequency});
    return *this;
  }

  [[nodiscard]] double t_start() const noexcept { return t_start_; }
  [[nodiscard]] double t_end() const noexcept { return t_end_; }
  [[nodiscard]] S q_initial() const noexcept { return q_initial_; }
  [[nodiscard]] S q_final() const noexcept { return q_end_; }
  [[nodiscard]] int size() const noexcept { return count_; }
  [[nodiscard]] const std::array<Segment, Cap>& segments() const noexcept { return seg_; }

 private:
  static void positive(const char* name, double v) {
    if (!(v > 0.0) || !std::isfinite(v))
      throw std::invalid_argument(std::string(name) + " = " + detail::number(v) + ", should be > 0 and finite");
  }
  void push(const Segment& s) {
    if (count_ >= Cap)
      throw std::invalid_argument("segments = " + std::to_string(count_ + 1) + ", should be <= Cap = " +
                                  std::to_string(Cap));
    seg_[static_cast<std::size_t>(count_++)] = s;
    t_end_ = s.t_start + s.duration;
    q_end_ = s.q_end;
  }

  double t_start_;
  S q_initial_;
  double t_end_;
  S q_end_;
  int count_ = 0;
  std::array<Segment, Cap> seg_{};
};

template <class S = double, int Cap = 16>
struct Command {
  static constexpr std::string_view name = "command";  // chain.named<"command">()
  using scalar = S;
  using inputs = signals<>;
  using outputs = signals<sig::qc, sig::qc_rate, sig::qc_accel, sig::qc_ahead>;
  static constexpr bool direct_feedthrough = false;
  struct state {};

  struct Value {
    S q, rate, accel;
  };

  // horizon [s] >= 0: the lead of sig::qc_ahead.
  Command(const Schedule<S, Cap>& schedule, double horizon) : sched_(schedule), horizon_(horizon) {
    if (!(horizon >= 0.0) || !std::isfinite(horizon))
      throw std::invalid_argument("horizon = " + detail::number(horizon) + ", should be >= 0 and finite (s)");
  }

  state initial_state() const { return {}; }

  [[nodiscard]] Value at(double t) const noexcept {
    using std::cos;
    using std::sin;
    if (!(t >= sched_.t_start())) return {sched_.q_initial(), S(0), S(0)};  // also NaN t
    const auto& seg = sched_.segments();
    for (int i = 0; i < sched_.size(); ++i) {
      const auto& s = seg[static_cast<std::size_t>(i)];
      if (t < s.t_start + s.duration) {
        const S tau = S(t - s.t_start);
        switch (s.kind) {
          case SegmentKind::hold:
            return {s.q_start, S(0), S(0)};
          case SegmentKind::ramp:
            return {s.q_start + s.rate * tau, s.rate, S(0)};
          case SegmentKind::sine: {
            const S ph = s.omega * tau;
            return {s.q_start + s.amplitude * sin(ph), s.amplitude * s.omega * cos(ph),
                    -s.amplitude * s.omega * s.omega * sin(ph)};
          }
        }
      }
    }
    return {sched_.q_final(), S(0), S(0)};
  }
  [[nodiscard]] S value(double t) const noexcept { return at(t).q; }

  template <class In, class Out>
  void output(const state&, const In&, Out& out, double t) const {
    const Value v = at(t);
    get<sig::qc>(out) = v.q;
    get<sig::qc_rate>(out) = v.rate;
    get<sig::qc_accel>(out) = v.accel;
    get<sig::qc_ahead>(out) = value(t + horizon_);
  }

  [[nodiscard]] double horizon() const noexcept { return horizon_; }
  [[nodiscard]] const Schedule<S, Cap>& schedule() const noexcept { return sched_; }

 private:
  Schedule<S, Cap> sched_;
  double horizon_;
};

// Our reading of the ICRA 2021 tracking command (Section VI, Fig. 4). The text says: at
// t = 3.374 s qc switches from 0 to "three ramps between 0 and 1 rad, followed by a long ramp
// from 1 rad to -1 rad, all at a speed of 4 rad/s, followed by two more ramps at speeds of
// 2 rad/s and 1 rad/s, followed by two cycles of a sine wave at 1 Hz". Not stated, chosen:
//   - a hold of `gap` seconds (default 0.5 s) after every ramp, so each ramp's start and end
//     transients are separate (the paper discusses errors "at the beginnings and ends of the
//     ramps");
//   - the 2 rad/s ramp goes -1 -> 1 rad and the 1 rad/s ramp 1 -> 0 rad, which keeps the
//     whole command inside the [-1, 1] rad range the paper's Tc extremes (qa = -1.0087 and
//     1.1343 rad) imply, and brings qc back to 0 for the sine;
//   - the sine has amplitude 0.5 rad about 0, and a final hold of `gap` closes the sequence.
// Segments: 7 ramps/sine + 7 holds = 14 <= 16.
template <class S = double>
[[nodiscard]] Schedule<S, 16> icra2021_tracking(double t0 = 3.374, double gap = 0.5) {
  Schedule<S, 16> s(t0, S(0));
  s.ramp(S(4), S(1)).hold(gap).ramp(S(4), S(0)).hold(gap).ramp(S(4), S(1)).hold(gap);
  s.ramp(S(4), S(-1)).hold(gap).ramp(S(2), S(1)).hold(gap).ramp(S(1), S(0)).hold(gap);
  s.sine(S(0.5), S(1), 2).hold(gap);
  return s;
}

}  // namespace monopod::laws
