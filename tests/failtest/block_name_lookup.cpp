// Asking a chain for a block name it does not hold.
#include <monopod/robots/toy/damped_oscillator.hpp>

namespace failtest {
struct NamedLaw : toy::PdLaw {
  static constexpr std::string_view name = "pd";
};
}  // namespace failtest

int main() {
  using namespace monopod;
  auto chain = as_chain(failtest::NamedLaw{});
#ifdef MONOPOD_FAILTEST
  const auto& b = chain.named<"preview_filter">();
#else
  const auto& b = chain.named<"pd">();
#endif
  (void)b;
  return 0;
}
