// libFuzzer: the config-file reader (TOML and JSON text) into every scenario's parameters,
// then validation. The first byte picks the format.
#include <cstddef>
#include <cstdint>
#include <string>

#include <monopod/config/toml.hpp>
#include <scenarios/registry.hpp>

#include "fuzz_common.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const bool toml = data[0] % 2 == 0;
  const std::string text(reinterpret_cast<const char*>(data) + 1, size - 1);
  monopod::fuzz::expect_clean_refusal([&] {
    const auto entries = toml ? monopod::params::read_toml(text, "fuzz.toml")
                              : monopod::params::read_json_text(text, "fuzz.json");
    monopod::scenarios::all::for_each([&](auto s) {
      using S = typename decltype(s)::type;
      monopod::fuzz::expect_clean_refusal([&] {
        typename S::params p{};
        monopod::params::Spelling spelling;
        monopod::params::apply_entries(p, entries, &spelling);
        monopod::params::validate(p, &spelling);
      });
    });
  });
  return 0;
}
