// libFuzzer: --set NAME=VALUE assignments (one per input line) onto every scenario's
// parameters, then validation, as `monopod run SCENARIO --set ...` does.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <scenarios/registry.hpp>

#include "apps/monopod/assignments.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> sets;
  std::size_t start = 0;
  while (start <= text.size()) {
    const auto nl = text.find('\n', start);
    sets.push_back(text.substr(start, nl == std::string::npos ? std::string::npos : nl - start));
    if (nl == std::string::npos) break;
    start = nl + 1;
  }
  monopod::scenarios::all::for_each([&](auto s) {
    using S = typename decltype(s)::type;
    monopod::fuzz::expect_clean_refusal([&] {
      typename S::params p{};
      monopod::params::Spelling spelling;
      monopod::cli::apply_assignments(p, sets, spelling);
      monopod::params::validate(p, &spelling);
    });
  });
  return 0;
}
