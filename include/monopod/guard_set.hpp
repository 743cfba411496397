// The guard set of a closed loop: the plant's guards and the loop's time events as one
// indexed table, k = 0 .. count() - 1 (plant guards first, in the order of guards(), then
// the time events in the order they were added).
//
// For each guard k the table answers (hybrid.hpp describes a guard):
//   value(k, t, x, mode)  g_k(t, x); a time event at T is g = t - T
//   watched(k, mode)      tested in this mode (a guard's active(mode); time events always)
//   direction(k)          the crossing that counts (time events: rising)
//   name(k)               for the event log
//   cuts(k)               the integration stops at the crossing: a guard with a reset, a
//                         time event (the controller may switch there), or one declaring
//                         `static constexpr bool cuts = true`; a witness does not
//   reset(k, t, x, mode)  the guard's jump map (none for a witness or a time event)
// and, over one accepted step, which guards crossed (any_crossing, a cheap pre-test on the
// end points) and where (crossings: each located on the step's interpolant, bounded
// iterations, sorted by time).
//
// The plant's guards are built once from the plant; the time events are a small fixed
// table (TimeEvents, at most MaxTimeEvents) kept in the loop's state, so a copied state
// keeps them. No allocation.
#pragma once

#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>

#include <Eigen/Core>

#include <monopod/hybrid.hpp>
#include <monopod/integrators/event.hpp>
#include <monopod/integrators/step_status.hpp>

namespace monopod::sim {

// The loop's time events: guards g = t - T_i.
template <int Max>
struct TimeEvents {
  static constexpr int capacity = Max;
  std::array<TimeEvent, Max> events{};
  int count = 0;

  // Not for the hot loop; throws std::length_error when the table is full.
  void add(const char* name, double t) {
    if (count >= Max)
      throw std::length_error("time events = " + std::to_string(count + 1) + ", should be <= " +
                              std::to_string(Max));
    events[static_cast<std::size_t>(count++)] = TimeEvent{name, t};
  }
  const TimeEvent& operator[](int i) const { return events[static_cast<std::size_t>(i)]; }
};

// One located crossing of guard k at time t, with the state there.
template <class Vector>
struct Crossing {
  int guard = 0;
  double t = 0.0;
  Vector x = Vector::Zero();
};

// P: the plant; N: the size of the integrated vector, whose first P::state_size components
// are the plant's state (the guards read those); MaxTimeEvents: the time-event capacity.
template <class P, int N, int MaxTimeEvents>
class GuardSet {
 public:
  using guards_type = decltype(detail::guards_of(std::declval<const P&>()));
  using scalar = typename P::scalar;
  static constexpr int plant_size = plant_state_size<P>;  // concepts.hpp
  static constexpr int plant_guard_count = static_cast<int>(std::tuple_size_v<guards_type>);
  static constexpr int max_guards = plant_guard_count + MaxTimeEvents;
  using vector = Eigen::Matrix<scalar, N, 1>;
  using plant_vector_type = Eigen::Matrix<scalar, plant_size, 1>;
  using time_events_type = TimeEvents<MaxTimeEvents>;
  using crossing_type = Crossing<vector>;

  explicit GuardSet(const P& plant) : guards_{detail::guards_of(plant)} {}

  int count(const time_events_type& te) const { return plant_guard_count + te.count; }
  static bool is_time_event(int k) { return k >= plant_guard_count; }
  // The index an Event reports: k for a plant guard, -1 - i for the i-th time event.
  static int event_index(int k) { return k < plant_guard_count ? k : -1 - (k - plant_guard_count); }

  double value(int k, double t, const vector& x, int mode, const time_events_type& te) const {
    if (is_time_event(k)) return t - te[k - plant_guard_count].t;
    double v = 0.0;
    const auto on = [&](const plant_vector_type& xp) {
      for_each([&](int i, const auto& g) {
        if (i == k) v = detail::guard_value(g, t, xp, mode);
      });
    };
    if constexpr (N == plant_size) {
      on(x);
    } else {
      on(x.template head<plant_size>());
    }
    return v;
  }

  bool watched(int k, int mode) const {
    if (is_time_event(k)) return true;
    bool on = true;
    for_each([&](int i, const auto& g) {
      if (i == k) on = detail::guard_active(g, mode);
    });
    return on;
  }

  integrators::Direction direction(int k) const {
    if (is_time_event(k)) return integrators::Direction::rising;
    integrators::Direction d = integrators::Direction::either;
    for_each([&](int i, const auto& g) {
      if (i == k) d = std::remove_cvref_t<decltype(g)>::direction;
    });
    return d;
  }

  const char* name(int k, const time_events_type& te) const {
    if (is_time_event(k)) return te[k - plant_guard_count].name;
    const char* n = "";
    for_each([&](int i, const auto& g) {
      if (i == k) n = std::remove_cvref_t<decltype(g)>::name;
    });
    return n;
  }

  // A witness is located and reported and the step stands as taken, so watching costs no
  // accuracy and no extra steps; a guard that cuts stops the integration at its crossing.
  bool cuts(int k) const {
    if (is_time_event(k)) return true;
    bool c = false;
    for_each([&](int i, const auto& g) {
      using G = std::remove_cvref_t<decltype(g)>;
      if (i != k) return;
      if constexpr (requires { G::cuts; }) c = G::cuts;
      if constexpr (requires(plant_vector_type& x, int& m) { g.reset(0.0, x, m); }) c = true;
    });
    return c;
  }

  void reset(int k, double t, plant_vector_type& x, int& mode) const {
    for_each([&](int i, const auto& g) {
      if (i == k) detail::guard_reset(g, t, x, mode);
    });
  }

  // Any watched guard changed sign in its direction between (ta, xa) and (tb, xb).
  bool any_crossing(double ta, const vector& xa, double tb, const vector& xb, int mode,
                    const time_events_type& te) const {
    for (int k = 0; k < count(te); ++k)
      if (watched(k, mode) &&
          detail::crossed(value(k, ta, xa, mode, te), value(k, tb, xb, mode, te), direction(k)))
        return true;
    return false;
  }

  // Every crossing over the step record r, located to within `tolerance` s and sorted by
  // time; returns how many were written to out.
  int crossings(const integrators::StepRecord<N, scalar>& r, int mode, const time_events_type& te,
                double tolerance, std::array<crossing_type, max_guards>& out) const {
    int n = 0;
    for (int k = 0; k < count(te); ++k) {
      if (!watched(k, mode)) continue;
      const double g0 = value(k, r.t0, r.x0, mode, te), g1 = value(k, r.t1, r.x1, mode, te);
      const auto dir = direction(k);
      if (!detail::crossed(g0, g1, dir)) continue;
      const auto hit = integrators::locate_event(
          r, [&](double t, const vector& x) { return value(k, t, x, mode, te); }, dir, tolerance, 64);
      if (!hit.found) continue;
      int i = n++;
      for (; i > 0 && out[static_cast<std::size_t>(i - 1)].t > hit.t; --i)
        out[static_cast<std::size_t>(i)] = out[static_cast<std::size_t>(i - 1)];
      out[static_cast<std::size_t>(i)] = crossing_type{k, hit.t, hit.x};
    }
    return n;
  }

 private:
  template <class F>
  void for_each(F&& f) const {
    if constexpr (plant_guard_count > 0) {
      std::apply([&](const auto&... g) {
        int i = 0;
        (f(i++, g), ...);
      }, guards_);
    }
  }

  guards_type guards_;
};

}  // namespace monopod::sim
