// Shared by the libFuzzer targets: the bad-input contract. Parsing untrusted text may throw
// std::invalid_argument (one line naming what is wrong: exit 2 at the CLI) and nothing
// else; any other exception, a crash, a leak or undefined behaviour is a bug the fuzzer
// reports (built with -fsanitize=fuzzer,address,undefined).
#pragma once

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>
#include <string>

namespace monopod::fuzz {
template <class F>
void expect_clean_refusal(F&& f) {
  try {
    f();
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    if (what.empty() || what.find('\n') != std::string::npos) {
      std::fprintf(stderr, "refusal is not one line: '%s'\n", what.c_str());
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "unexpected exception (should be std::invalid_argument): %s\n", e.what());
    std::abort();
  }
}
}  // namespace monopod::fuzz
