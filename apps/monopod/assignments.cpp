#include "assignments.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

namespace monopod::cli {

std::string one_line(std::string_view message) {
  std::string s;
  for (const char c : message) s += c == '\n' ? std::string("\\n") : c == '\r' ? std::string("\\r") : std::string(1, c);
  return s;
}

double parse_number(std::string_view word, std::string_view what) {
  double v = 0.0;
  const auto* first = word.data();
  const auto* last = word.data() + word.size();
  const auto [ptr, ec] = std::from_chars(first, last, v);
  if (word.empty() || ec != std::errc{} || ptr != last || !std::isfinite(v))
    throw std::invalid_argument("malformed value " + params::user_text(word) + " for " + std::string(what) +
                                ", should be a finite number");
  return v;
}

std::vector<double> parse_list(std::string_view option, std::string_view text, std::size_t n, std::string_view what) {
  std::vector<double> out;
  std::string_view rest = text;
  while (true) {
    const auto comma = rest.find(',');
    out.push_back(parse_number(rest.substr(0, comma), option));
    if (comma == std::string_view::npos) break;
    if (out.size() > n)  // refused before a long list is read: its length is the user's
      break;
    rest.remove_prefix(comma + 1);
  }
  if (out.size() != n) {
    throw std::invalid_argument(std::string(option) + ": expected " + std::to_string(n) + " comma-separated values (" +
                                std::string(what) + "), got " + (out.size() > n ? "more" : std::to_string(out.size())));
  }
  return out;
}

}  // namespace monopod::cli
