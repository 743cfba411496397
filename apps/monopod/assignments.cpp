#include "assignments.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace monopod::cli {

double parse_number(std::string_view word, std::string_view what) {
  double v = 0.0;
  const auto* first = word.data();
  const auto* last = word.data() + word.size();
  const auto [ptr, ec] = std::from_chars(first, last, v);
  if (word.empty() || ec != std::errc{} || ptr != last || !std::isfinite(v))
    throw std::invalid_argument("malformed value '" + std::string(word) + "' for " + std::string(what) +
                                ", should be a finite number");
  return v;
}

}  // namespace monopod::cli
