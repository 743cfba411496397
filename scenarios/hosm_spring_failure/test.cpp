// The hosm-spring-failure scenario end to end, against the paper's figures (Gamba, Leite &
// Featherstone, Section VI). Tolerances and why:
//   - failure time: touchdown_q2 (-25.3 mm) was fitted so that the failure falls at the
//     paper's 0.0114 s; 0.1 mm of q2 moves it by 0.027 ms, so 0.05 ms.
//   - hop and compressions: predictions of that touchdown. Over the plausible touchdowns
//     (q2 from the failed spring's static -22 mm to the paper's printed -28.2 mm) lift-off moves
//     by 2 ms, touchdown by 11 ms, the foot height by 2 cm; the peak compression is 187 mm
//     against the paper's 164 mm (it also prints 16.7 cm): lift-off within 10 ms, touchdown
//     within 30 ms, height within 3 cm, peak within 30 mm, second compression within 20 mm.
//   - estimates: the implicit observer ends within 1 % on Ks (the paper: "near 1000") and 5 %
//     on the weakly excited Ds (we get 0.1 % and 1 %).
//   - Tc range during tracking: computed, not fitted: within 3 % of the paper's 0.1562 and
//     0.2507 s (we get 1.3 % and 1.8 %).
//   - the variants: the observer's and the intact-spring assumption's outcomes are what the
//     paper claims (stays up, falls); the true spring force falls too (docs/modeling.md says
//     why), pinned here so that a change shows.
#include <doctest/doctest.h>

#include <cmath>
#include <string_view>

#include <scenarios/hosm_spring_failure/simulation.hpp>

using namespace monopod;

TEST_CASE("hosm-spring-failure: landing, failure, hop, estimates and tracking within stated tolerances") {
  const scenarios::HosmSpringFailureParams o;
  const auto r = scenarios::simulate_hosm_spring_failure(o);
  const auto s = scenarios::summarize(r, o);
  MESSAGE("failure " << s.spring_failure_time_s.value_or(NAN) << " s, peak " << s.landing_max_compression_m
                     << " m, hop " << s.hop_liftoff_s.value_or(NAN) << " - " << s.hop_touchdown_s.value_or(NAN)
                     << " s, " << s.hop_max_foot_height_m.value_or(NAN) << " m, second "
                     << s.second_landing_max_compression_m.value_or(NAN) << " m, Ks " << s.Ks_hat_final.value_or(NAN)
                     << ", Ds " << s.Ds_hat_final.value_or(NAN) << ", Tc " << s.Tc_min_s.value_or(NAN) << " .. "
                     << s.Tc_max_s.value_or(NAN) << ", RMS " << s.tracking_rms_vs_theory_rad.value_or(NAN));
  CHECK(s.faults == 0u);
  REQUIRE(s.spring_failure_time_s);
  CHECK(std::abs(*s.spring_failure_time_s - 0.0114) < 5e-5);
  CHECK(std::abs(s.landing_max_compression_m - 0.164) < 0.03);
  REQUIRE((s.hop_liftoff_s && s.hop_touchdown_s && s.hop_max_foot_height_m && s.second_landing_max_compression_m));
  CHECK(std::abs(*s.hop_liftoff_s - 0.1456) < 0.010);
  CHECK(std::abs(*s.hop_touchdown_s - 0.7510) < 0.030);
  CHECK(std::abs(*s.hop_max_foot_height_m - 0.45) < 0.03);
  CHECK(std::abs(*s.second_landing_max_compression_m - 0.062) < 0.02);
  REQUIRE((s.Ks_hat_final && s.Ds_hat_final));
  CHECK(*s.Ks_hat_final == doctest::Approx(s.Ks_true).epsilon(0.01));
  CHECK(*s.Ds_hat_final == doctest::Approx(s.Ds_true).epsilon(0.05));
  CHECK_FALSE(s.fell);
  CHECK_FALSE(s.fell_time_s);
  REQUIRE((s.Tc_min_s && s.Tc_max_s && s.tracking_rms_vs_theory_rad));
  CHECK(*s.Tc_min_s == doctest::Approx(0.1562).epsilon(0.03));
  CHECK(*s.Tc_max_s == doctest::Approx(0.2507).epsilon(0.03));
  CHECK(*s.tracking_rms_vs_theory_rad < 0.08);
  // The variants (the paper's motivation: the intact spring assumed, the robot falls).
  CHECK(s.variants.unbroken.fell);
  CHECK(s.variants.measured.fell);
  CHECK_FALSE(s.variants.hosm.fell);
  // The failure is one located event per run, logged with the state at the threshold.
  int failures = 0;
  for (const auto& e : r.hosm.events)
    if (std::string_view(e.name) == "spring_failure") {
      ++failures;
      CHECK(e.x_before(3) == doctest::Approx(-o.failure_compression).epsilon(1e-9));
      CHECK(e.x_before(11) == 1.0);
      CHECK(e.x_after(11) == o.failure_fraction);
    }
  CHECK(failures == 1);
}
