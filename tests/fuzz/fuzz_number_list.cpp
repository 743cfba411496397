// libFuzzer: the comma-separated number lists of `monopod inspect --q/--dq` (exactly n
// finite numbers). The first byte picks n in 0..15.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "apps/monopod/assignments.hpp"
#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::size_t n = data[0] % 16;
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  monopod::fuzz::expect_clean_refusal([&] {
    const auto v = monopod::cli::parse_list("--q", text, n, "fuzz");
    if (v.size() != n) std::abort();
    for (const double x : v)
      if (!std::isfinite(x)) std::abort();
  });
  return 0;
}
