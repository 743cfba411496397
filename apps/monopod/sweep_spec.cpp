// See sweep_spec.hpp.
#include "sweep_spec.hpp"

#include <cmath>
#include <cstdio>
#include <random>
#include <stdexcept>

#include <monopod/params.hpp>

#include "assignments.hpp"

namespace monopod::cli {

std::vector<Axis> parse_axes(const std::vector<std::string>& specs, bool grid) {
  const std::string opt = grid ? "--grid" : "--random";
  const std::string form = grid ? "NAME=LO:HI:N" : "NAME=LO:HI";
  std::vector<Axis> axes;
  for (const auto& spec : specs) {
    const auto malformed = [&] {
      return std::invalid_argument("malformed " + opt + " " + params::user_text(spec) + ", should be " + form);
    };
    const auto eq = spec.find('=');
    if (eq == std::string::npos || eq == 0) throw malformed();
    Axis a;
    a.spec = spec;
    a.name = spec.substr(0, eq);
    const std::string_view rest = std::string_view(spec).substr(eq + 1);
    std::vector<std::string_view> parts;
    for (std::size_t from = 0;;) {
      const auto colon = rest.find(':', from);
      parts.push_back(rest.substr(from, colon == std::string_view::npos ? std::string_view::npos : colon - from));
      if (colon == std::string_view::npos || parts.size() > 3) break;
      from = colon + 1;
    }
    if (parts.size() != (grid ? 3u : 2u)) throw malformed();
    const std::string what = opt + " " + params::user_text(a.name);
    a.lo = parse_number(parts[0], what + " LO");
    a.hi = parse_number(parts[1], what + " HI");
    if (grid) {
      const double n = parse_number(parts[2], what + " N");
      if (!(n >= 1 && n <= max_grid_points && n == std::floor(n)))
        throw std::invalid_argument(what + ": N = " + params::user_text(parts[2]) + ", should be a whole number in [1, " +
                                    params::format_number(max_grid_points) + "]");
      const auto count = static_cast<std::size_t>(n);
      a.values.reserve(count);
      for (std::size_t i = 0; i < count; ++i)
        a.values.push_back(count == 1 ? a.lo : a.lo + (a.hi - a.lo) * static_cast<double>(i) / (n - 1));
      for (const double v : a.values)
        if (!std::isfinite(v))  // LO and HI finite, but HI - LO may overflow
          throw std::invalid_argument(what + ": the values from LO to HI are not all finite numbers, should be");
    } else if (!(a.hi >= a.lo) || !std::isfinite(a.hi - a.lo)) {
      throw std::invalid_argument(what + ": HI = " + params::user_text(parts[1]) + ", should be >= LO = " +
                                  params::user_text(parts[0]) + " and HI - LO finite");
    }
    axes.push_back(std::move(a));
  }
  return axes;
}

std::size_t count_runs(const std::vector<Axis>& grid, bool random, long samples) {
  double n = 1;
  std::string how;
  for (const auto& ax : grid) {
    n *= static_cast<double>(ax.values.size());
    how += (how.empty() ? "" : " x ") + std::to_string(ax.values.size());
  }
  if (random) {
    n *= static_cast<double>(samples);
    how += (how.empty() ? "" : " x ") + std::to_string(samples) + " samples";
  }
  if (!(n <= max_sweep_runs))
    throw std::invalid_argument("sweep: " + how + " = " + params::format_number(n) + " runs, should be at most " +
                                params::format_number(max_sweep_runs));
  return static_cast<std::size_t>(n);
}

namespace {
std::uint64_t splitmix64(std::uint64_t x) {
  x += 0x9e3779b97f4a7c15ull;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ull;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebull;
  return x ^ (x >> 31);
}
}  // namespace

std::vector<double> run_values(const std::vector<Axis>& grid, const std::vector<Axis>& random, std::size_t samples,
                               std::uint64_t seed, std::size_t index) {
  std::vector<double> v(grid.size());
  std::size_t rest = random.empty() ? index : index / samples;
  for (std::size_t i = grid.size(); i-- > 0;) {
    const std::size_t n = grid[i].values.size();
    v[i] = grid[i].values[rest % n];
    rest /= n;
  }
  if (!random.empty()) {
    std::mt19937_64 rng{splitmix64(seed ^ splitmix64(index))};
    for (const auto& ax : random) v.push_back(std::uniform_real_distribution<double>(ax.lo, ax.hi)(rng));
  }
  return v;
}

std::string row_checksum(std::string_view row) {
  std::uint32_t h = 2166136261u;  // FNV-1a
  for (const char c : row) h = (h ^ static_cast<unsigned char>(c)) * 16777619u;
  char buf[16];
  std::snprintf(buf, sizeof buf, ",#%08x", h);
  return buf;
}

std::optional<std::vector<std::string>> csv_fields(std::string_view line) {
  std::vector<std::string> out;
  std::string field;
  bool quoted = false, in_quotes = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (in_quotes) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        in_quotes = false;
      } else {
        field += c;
      }
    } else if (c == '"' && field.empty() && !quoted) {
      quoted = in_quotes = true;
    } else if (c == ',') {
      out.push_back(std::move(field));
      field.clear();
      quoted = false;
    } else if (c == '"' || c == '\n' || c == '\r') {
      return std::nullopt;  // a quote inside an unquoted field, or a line break: not a row
    } else {
      if (quoted) return std::nullopt;  // text after a closing quote
      field += c;
    }
  }
  if (in_quotes) return std::nullopt;
  out.push_back(std::move(field));
  return out;
}

std::optional<std::size_t> RowCheck::index_of(std::string& line, bool with_checksum) const {
  if (with_checksum) {
    constexpr std::size_t n = 10;  // ",#" and 8 hex digits
    if (line.size() < n) return std::nullopt;
    const std::string_view row = std::string_view(line).substr(0, line.size() - n);
    if (row_checksum(row) != std::string_view(line).substr(line.size() - n)) return std::nullopt;
    line.resize(line.size() - n);
  }
  const auto f = csv_fields(line);
  if (!f || f->size() != fields || class_field >= fields) return std::nullopt;
  const std::string& first = (*f)[0];
  if (first.empty() || first.size() > 18 || first.find_first_not_of("0123456789") != std::string::npos ||
      (first.size() > 1 && first[0] == '0'))
    return std::nullopt;
  const std::size_t idx = std::stoull(first);
  if (idx >= runs) return std::nullopt;
  const std::string& cls = (*f)[class_field];
  if (cls != "survived" && cls != "fell" && cls != "failed") return std::nullopt;
  if (values) {
    const std::string expected = first + "," + values(idx) + ",";
    if (line.compare(0, expected.size(), expected) != 0) return std::nullopt;
  }
  return idx;
}

}  // namespace monopod::cli
