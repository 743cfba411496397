// The frank-step-length scenario, shortened for CI.
#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>

#include <monopod/scenarios/frank_step_length.hpp>

using namespace monopod;

TEST_CASE("frank-step-length: dev run") {
  scenarios::FrankStepLengthParams o;
  o.hops = 36;
  o.raibert_variant = false;
  const auto r = scenarios::simulate_frank_step_length(o);
  const auto s = scenarios::summarize(r, o);
  for (const auto& h : s.planned.hop_list)
    std::printf("td %.3f ref %.3f step %.4f pred %.4f err %.2f%% La0 %.4f ts %.3f u %.2f phi_td %.2f pred %.2f v %.3f\n",
                h.touchdown_s, h.step_ref_m, h.step_m, h.step_predicted_m, h.error_pct, h.La0_m, h.ts_s, h.u_tilde,
                h.phi_td_deg, h.phi_td_predicted_deg, h.speed_mps);
  for (const auto& p : r.planned.plans)
    std::printf("plan t %.3f ev %d it %d ok %d ns %lld empty %d gridS %.4f\n", p.t, p.result.evaluations, p.result.iterations,
                p.result.ok, static_cast<long long>(p.ns), p.result.filtered_empty, p.result.grid_S);
  for (const auto& e : r.planned.events)
    std::printf("%s t %.3f x %.4f th %.4f phi %.4f L %.4f dth %.3f dphi %.3f dL %.3f dx %.3f dy %.3f\n", e.touchdown ? "TD" : "TO", e.t,
                e.x_after(0), e.x_after(2), e.x_after(3), e.x_after(4), e.x_after(8), e.x_after(9), e.x_after(10), e.x_after(6), e.x_after(7));
  for (const auto& p : r.planned.plans) {
    const auto& pr = p.result.prediction;
    std::printf("plan t %.3f S_ref %.3f plan %.4f %.3f %.2f thtd %.4f pred S %.4f phitd %.4f apex %.3f Tst %.3f thto %.4f phito %.4f | td1 T %.3f th %.4f phi %.4f dL %.3f\n",
                p.t, p.S_ref, p.result.plan.La0, p.result.plan.ts, p.result.plan.u_tilde, p.result.theta_td, pr.S, pr.phi_td, pr.apex, pr.t_stance, pr.theta_to, pr.phi_to,
                pr.next.T, pr.next.theta, pr.next.phi, pr.next.v(4));
  }
  std::printf("fell %d faults %u slip %.4f deg body %.3f/%.3f\n", s.planned.fell, s.faults, s.slip_approx_max_error.value_or(NAN),
              s.body_approx_stance_max_error.value_or(NAN), s.body_approx_flight_max_error.value_or(NAN));
}
