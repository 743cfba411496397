// `monopod blocks [--markdown]`: every public block and plant with its ports, read from the
// types' own declarations (`inputs`, `outputs`: tag, size, per-component names and units,
// signal.hpp), so the list cannot drift from the code. --markdown prints the README's
// table (tests/cli checks that README.md's section between its markers is this output).
// The list of blocks is `catalog` below: one line per block, with the header it lives in.
#include <cstdio>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>

#include <monopod/block.hpp>
#include <monopod/robots/contact/compliant.hpp>
#include <monopod/laws/frank.hpp>
#include <monopod/laws/balance.hpp>
#include <monopod/laws/hosm.hpp>
#include <monopod/laws/hosm/measured_spring.hpp>
#include <monopod/robots/contact/contact_plant.hpp>
#include <monopod/robots/frank/plant.hpp>
#include <monopod/robots/dip/passive_failure.hpp>
#include <monopod/robots/dip/rigid_dip.hpp>
#include <monopod/robots/dip/springy_dip.hpp>

#include "commands.hpp"

namespace monopod::cli {

namespace {

template <class T>
struct entry {
  using type = T;
  std::string_view name, header, what;
};

// The blocks, in the order the README lists them (plants first, then the laws by family).
template <class F>
void catalog(F&& f) {
  using robots::Angle;
  f(entry<robots::ContactPlant<robots::SpringyDip<double>>>{
      "ContactPlant<SpringyDip>", "robots/contact/contact_plant.hpp", "springy-leg DIP on compliant ground (plant)"});
  f(entry<robots::ContactPlant<robots::RigidDip<double>>>{
      "ContactPlant<RigidDip>", "robots/contact/contact_plant.hpp", "rigid-leg DIP, joint 2 locked (plant)"});
  f(entry<robots::PassiveFailurePlant<robots::SpringyDip<double>>>{
      "PassiveFailurePlant<SpringyDip>", "robots/dip/passive_failure.hpp", "the springy DIP whose spring can fail (plant)"});
  f(entry<robots::FrankPlant<double>>{"FrankPlant", "robots/frank/plant.hpp", "FRANK, stance and flight (plant)"});
  f(entry<laws::Command<double>>{"Command", "laws/balance/command.hpp", "the command schedule qc and its look-ahead"});
  f(entry<laws::PreviewFilter<2048>>{"PreviewFilter", "laws/balance/preview_filter.hpp", "acausal preview filter"});
  f(entry<laws::ZeroInsertion<double>>{"ZeroInsertion", "laws/balance/zero_insertion.hpp", "zeros of the closed loop"});
  f(entry<laws::BalanceLaw<double, Angle::relative>>{"BalanceLaw (springy)", "laws/balance/balance_law.hpp",
                                                      "pole-placement balance law, n = 3"});
  f(entry<laws::BalanceLaw<double, Angle::relative, robots::RigidDip<double>>>{
      "BalanceLaw (rigid)", "laws/balance/balance_law.hpp", "the same on the rigid leg, n = 2"});
  f(entry<laws::TorqueMap<double>>{"TorqueMap", "laws/balance/torque_map.hpp", "L''' to the hip torque tau3"});
  f(entry<laws::LagReference>{"LagReference", "laws/balance/lag_reference.hpp", "linear theory's response q_t"});
  f(entry<laws::HosmObserver<>>{"HosmObserver", "laws/hosm/observer.hpp", "spring stiffness and damping estimate"});
  f(entry<laws::SpringForceEstimate>{"SpringForceEstimate", "laws/hosm/observer.hpp",
                                     "spring force from the estimate"});
  f(entry<laws::MeasuredSpringForce>{"MeasuredSpringForce", "laws/hosm/measured_spring.hpp", "spring force as measured"});
  f(entry<laws::SampledTorque<double>>{"SampledTorque", "laws/balance/sampled_torque.hpp", "the 1 kHz sampled torque"});
  f(entry<laws::Hopfl>{"Hopfl", "laws/frank/hopfl.hpp", "FRANK's leg-length feedback linearisation"});
  f(entry<laws::HipPfl>{"HipPfl", "laws/frank/hip_pfl.hpp", "FRANK's hip partial feedback linearisation"});
  f(entry<laws::PlannedHip>{"PlannedHip", "laws/frank/hip_pfl.hpp", "eq. (19) with u~ from a signal"});
  f(entry<laws::BodyTrim>{"BodyTrim", "laws/frank/hip_pfl.hpp", "integral action on the body angle into u~"});
  f(entry<laws::LegLengthReference>{"LegLengthReference", "laws/frank/leg_length_reference.hpp",
                                    "FRANK's leg-length reference"});
  f(entry<laws::RaibertTouchdown>{"RaibertTouchdown", "laws/frank/raibert_touchdown.hpp", "touchdown leg angle"});
  f(entry<laws::FrankFlightLaw>{"FrankFlightLaw", "laws/frank/flight_law.hpp", "FRANK's leg placement in flight"});
  f(entry<laws::FrankCurrents>{"FrankCurrents", "laws/frank/currents.hpp", "FRANK's motor currents and limit"});
}

// "q[3]: q1 rad, q2 m, q3 rad"; a signal without declared parts: "tc[1]: s".
template <class Sig>
std::string port_text() {
  std::string s = std::string(Sig::tag::label);
  if (Sig::size > 1) s += "[" + std::to_string(Sig::size) + "]";
  s += " (";
  if constexpr (declares_parts<Sig>) {
    for (int i = 0; i < Sig::size; ++i) {
      const part p = part_of<Sig>(i);
      s += (i ? ", " : "") + std::string(p.name) + " " + p.unit;
    }
  } else {
    s += std::string(Sig::tag::unit);
  }
  return s + ")";
}

template <class... Sigs>
std::string ports_text(signals<Sigs...>, [[maybe_unused]] std::string_view sep) {
  std::string s;
  ((s += (s.empty() ? "" : std::string(sep)) + port_text<Sigs>()), ...);
  return s.empty() ? "-" : s;
}

std::string cell(std::string s) {
  std::string out;
  for (char c : s) out += (c == '|') ? std::string("\\|") : std::string(1, c);
  return out;
}

}  // namespace

void add_blocks(CLI::App& app) {
  auto markdown = std::make_shared<bool>(false);
  auto* cmd = app.add_subcommand("blocks", "List every block and plant with its ports (names, sizes, units)");
  cmd->add_flag("--markdown", *markdown, "Print the table as Markdown (the README's block list)");
  cmd->callback([markdown] {
    if (*markdown) {
      std::printf("| block | header | what | inputs | outputs |\n|---|---|---|---|---|\n");
      catalog([](auto e) {
        using B = typename decltype(e)::type;
        std::printf("| `%s` | `%s` | %s | %s | %s |\n", std::string(e.name).c_str(), std::string(e.header).c_str(),
                    std::string(e.what).c_str(), cell(ports_text(typename B::inputs{}, "<br>")).c_str(),
                    cell(ports_text(typename B::outputs{}, "<br>")).c_str());
      });
      return;
    }
    catalog([](auto e) {
      using B = typename decltype(e)::type;
      std::printf("%s  (%s): %s\n  in   %s\n  out  %s\n", std::string(e.name).c_str(), std::string(e.header).c_str(),
                  std::string(e.what).c_str(), ports_text(typename B::inputs{}, "\n       ").c_str(),
                  ports_text(typename B::outputs{}, "\n       ").c_str());
    });
  });
}

}  // namespace monopod::cli
