// Reflected parameter sets (<monopod/params.hpp>) to and from JSON (nlohmann_json) and
// to TOML, generated from the one field declaration. Reading TOML needs toml11, which
// costs about 15 s of compile time per translation unit: it is in <monopod/config/toml.hpp>
// (read_toml, from_toml, load_config), for one translation unit of a program to include.
//
//   to_json(p)             in declaration order: {"integrator": "trapezoidal", "robot": {"K": 2000, ...}, ...};
//                          an absent optional is null
//   to_toml(p, heading)    every value, with its unit and description as a comment;
//                          nested sets as [tables]
//   from_json(p, j)        reads a JSON object into p; load_config (config/toml.hpp)
//                          reads FILE.toml or FILE.json (by extension). Keys are
//                          paths (nested tables/objects, or dotted keys) or bare leaf names
//                          unique in the set; values are typed (numbers, integers,
//                          true/false, choice names as strings). Every error is one line
//                          naming the file (and, for TOML, the line).
// Kept apart from params.hpp so that robot and block headers do not pull in the JSON
// library.
#pragma once

#include <monopod/scalar.hpp>

#include <cstdint>
#include <limits>
#include <stdexcept>
#include <utility>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include <monopod/params.hpp>

namespace monopod::params {

// A typed value read from a config file (monostate: JSON null).
using Scalar = std::variant<std::monostate, bool, std::int64_t, double, std::string>;

inline std::string scalar_text(const Scalar& v) {
  if (std::holds_alternative<std::monostate>(v)) return "null";
  if (const auto* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (const auto* i = std::get_if<std::int64_t>(&v)) return std::to_string(*i);
  if (const auto* d = std::get_if<double>(&v)) return format_number(*d);
  const std::string quoted = user_text(std::get<std::string>(v));  // escaped, cut: one short line
  return "\"" + quoted.substr(1, quoted.size() - 2) + "\"";
}

// Limits checked before a config file is parsed, so that no file can exhaust the parsers'
// stack (they recurse once per level) or their time: a file of at most max_config_bytes,
// arrays, tables and objects nested at most max_config_depth deep, a dotted key or
// [table.header] of at most max_key_parts parts. A parameter set nests three deep.
inline constexpr std::size_t max_config_bytes = 1u << 20;
inline constexpr int max_config_depth = 32;
inline constexpr int max_key_parts = 32;

namespace detail {
[[noreturn]] inline void refuse_config(const std::string& file, int line, const std::string& what) {
  throw std::invalid_argument(file + ":" + std::to_string(line) + ": " + what);
}
inline void check_config_size(std::size_t bytes, const std::string& file) {
  if (bytes > max_config_bytes)
    throw std::invalid_argument("config file " + user_text(file) + " is larger than " +
                                std::to_string(max_config_bytes) + " bytes, should be at most that");
}
inline void too_deep(const std::string& file, int line) {
  refuse_config(file, line, "nested more than " + std::to_string(max_config_depth) +
                                " levels deep, should be at most " + std::to_string(max_config_depth));
}
// JSON: the depth of [ and { outside strings.
inline void check_json_limits(std::string_view text, const std::string& file) {
  check_config_size(text.size(), file);
  int depth = 0, line = 1;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') ++line;
    if (in_string) {
      if (c == '\\') ++i;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_config_depth) too_deep(file, line);
    } else if (c == ']' || c == '}') {
      --depth;
    }
  }
}
// The line of the first byte of text that is not UTF-8 (overlong forms, surrogates and code
// points above U+10FFFF included), or 0. TOML is UTF-8; toml11 3.7 reads past its buffer on
// some invalid sequences inside a multi-line literal string (found by fuzz_config_file), so
// they are refused before it sees them.
inline int first_invalid_utf8_line(std::string_view text) {
  int line = 1;
  for (std::size_t i = 0; i < text.size();) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') ++line;
    if (c < 0x80) {
      ++i;
      continue;
    }
    const int n = c >= 0xc2 && c <= 0xdf ? 1 : c >= 0xe0 && c <= 0xef ? 2 : c >= 0xf0 && c <= 0xf4 ? 3 : -1;
    if (n < 0 || i + static_cast<std::size_t>(n) >= text.size()) return line;  // not a lead byte, or cut short
    const auto b1 = static_cast<unsigned char>(text[i + 1]);
    if ((c == 0xe0 && b1 < 0xa0) || (c == 0xed && b1 > 0x9f) || (c == 0xf0 && b1 < 0x90) || (c == 0xf4 && b1 > 0x8f))
      return line;  // overlong, surrogate, above U+10FFFF
    for (int k = 1; k <= n; ++k)
      if ((static_cast<unsigned char>(text[i + static_cast<std::size_t>(k)]) & 0xc0) != 0x80) return line;
    i += static_cast<std::size_t>(n) + 1;
  }
  return 0;
}

// TOML: the depth of [ and { outside strings and comments, and the parts of each dotted key
// (a '.' not between two digits, outside strings, counted from the line's start or the last
// '=' or ','). Strings: "...", '...', """...""", '''...'''.
inline void check_toml_limits(std::string_view text, const std::string& file) {
  check_config_size(text.size(), file);
  if (const int bad = first_invalid_utf8_line(text))
    refuse_config(file, bad, "a byte that is not UTF-8, should be UTF-8 text");
  const auto digit = [](char c) { return c >= '0' && c <= '9'; };
  int depth = 0, line = 1, parts = 1;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      parts = 1;
    } else if (c == '#') {
      while (i + 1 < text.size() && text[i + 1] != '\n') ++i;
    } else if (c == '"' || c == '\'') {
      const bool multi = text.substr(i, 3) == std::string(3, c);
      const bool escapes = c == '"';
      i += multi ? 3 : 1;
      for (; i < text.size(); ++i) {
        if (text[i] == '\n') ++line;
        if (escapes && text[i] == '\\') {
          if (i + 1 < text.size() && text[i + 1] == '\n') ++line;
          ++i;
        } else if (text[i] == c && (!multi || text.substr(i, 3) == std::string(3, c))) {
          if (multi) i += 2;
          break;
        }
      }
    } else if (c == '[' || c == '{') {
      if (++depth > max_config_depth) too_deep(file, line);
    } else if (c == ']' || c == '}') {
      --depth;
    } else if (c == '=' || c == ',') {
      parts = 1;
    } else if (c == '.' && !(i > 0 && digit(text[i - 1]) && i + 1 < text.size() && digit(text[i + 1]))) {
      if (++parts > max_key_parts)
        refuse_config(file, line, "a dotted key of more than " + std::to_string(max_key_parts) +
                                      " parts, should be at most " + std::to_string(max_key_parts));
    }
  }
}
}  // namespace detail

// Sets the leaf `name` (see resolve) from a typed value; a value of the wrong type ->
// std::invalid_argument "K = "abc", should be a finite number". Returns the full path.
template <Reflected T>
std::string set_value(T& p, std::string_view name, const Scalar& value) {
  const std::string path = resolve(p, name);
  with_leaf(p, path, [&](auto& v, const Info& info) {
    using V = std::remove_cvref_t<decltype(v)>;
    constexpr Kind k = kind_of<V>();
    const auto reject = [&] {
      throw std::invalid_argument(should_be(name, scalar_text(value), info.unit, accepted_values<V>()));
    };
    if constexpr (k == Kind::boolean) {
      if (const auto* b = std::get_if<bool>(&value)) v = *b;
      else reject();
    } else if constexpr (k == Kind::choice) {
      const auto* s = std::get_if<std::string>(&value);
      const auto c = s ? choice_from<V>(*s) : std::nullopt;
      if (c) v = *c;
      else reject();
    } else if constexpr (k == Kind::integer) {
      // range-checked: 4294967297 does not become 1 in an int
      const auto* i = std::get_if<std::int64_t>(&value);
      if (!i) reject();
      if (!std::in_range<V>(*i))
        throw std::invalid_argument(should_be(name, scalar_text(value), info.unit,
                                              "an integer from " + std::to_string(std::numeric_limits<V>::min()) +
                                                  " to " + std::to_string(std::numeric_limits<V>::max())));
      v = static_cast<V>(*i);
    } else if constexpr (k == Kind::list) {
      reject();
    } else if constexpr (k == Kind::numbers) {
      // a JSON or TOML array arrives as its text; one number is a list of one
      std::optional<V> parsed;
      if (const auto* s = std::get_if<std::string>(&value)) parsed = parse_value<V>(*s);
      else if (const auto* d = std::get_if<double>(&value); d && std::isfinite(*d)) parsed = V{*d};
      else if (const auto* i = std::get_if<std::int64_t>(&value)) parsed = V{static_cast<double>(*i)};
      if (parsed) v = *parsed;
      else reject();
    } else {
      if constexpr (k == Kind::optional_number) {
        if (std::holds_alternative<std::monostate>(value)) {
          v.reset();
          return;
        }
        if constexpr (std::is_integral_v<typename V::value_type>) {  // a count: an integer, range-checked
          using I = typename V::value_type;
          const auto* i = std::get_if<std::int64_t>(&value);
          if (!i) reject();
          if (!std::in_range<I>(*i))
            throw std::invalid_argument(should_be(name, scalar_text(value), info.unit,
                                                  "an integer from " + std::to_string(std::numeric_limits<I>::min()) +
                                                      " to " + std::to_string(std::numeric_limits<I>::max())));
          v = static_cast<I>(*i);
          return;
        }
      }
      double x = 0.0;
      if (const auto* i = std::get_if<std::int64_t>(&value)) x = static_cast<double>(*i);
      else if (const auto* d = std::get_if<double>(&value)) x = *d;
      else reject();
      if constexpr (k == Kind::optional_number) v = typename V::value_type(x);
      else v = V(x);
    }
  });
  return path;
}

// ---- JSON ------------------------------------------------------------------------------

template <Reflected T>
nlohmann::ordered_json to_json(const T& p) {
  nlohmann::ordered_json j = nlohmann::ordered_json::object();
  for_each_field(p, [&](std::string_view name, const auto& v, const Info&) {
    using V = std::remove_cvref_t<decltype(v)>;
    constexpr Kind k = kind_of<V>();
    auto& slot = j[std::string(name)];
    if constexpr (k == Kind::nested) slot = to_json(v);
    else if constexpr (k == Kind::list) {
      slot = nlohmann::ordered_json::array();
      for (const auto& e : v) slot.push_back(to_json(e));
    } else if constexpr (k == Kind::numbers) {
      slot = nlohmann::ordered_json::array();
      for (int i = 0; i < v.count; ++i) slot.push_back(v[i]);
    } else if constexpr (k == Kind::choice) slot = std::string(choice_name(v));
    else if constexpr (k == Kind::boolean || k == Kind::integer) slot = v;
    else if constexpr (k == Kind::optional_number) {
      if constexpr (std::is_integral_v<typename V::value_type>) slot = v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
      else slot = v ? nlohmann::ordered_json(monopod::value_of(*v)) : nlohmann::ordered_json(nullptr);
    }
    else slot = monopod::value_of(v);
  });
  return j;
}

// One value read from a config file: its key path (dotted, or a bare leaf name), the
// typed value and where it was ("a.toml:3"), for messages.
struct ConfigEntry {
  std::string path;
  Scalar value;
  std::string where;
};

// Sets every entry (params::set_value); an error is prefixed with the entry's place.
template <Reflected T>
void apply_entries(T& p, const std::vector<ConfigEntry>& entries, Spelling* spelling = nullptr) {
  for (const auto& e : entries) {
    try {
      const std::string path = set_value(p, e.path, e.value);
      if (spelling) spelling->add(path, e.path);
    } catch (const std::invalid_argument& err) {
      throw std::invalid_argument(e.where + ": " + err.what());
    }
  }
}

namespace detail {
inline void read_json(const nlohmann::json& j, const std::string& prefix, const std::string& where,
                      std::vector<ConfigEntry>& out) {
  if (!j.is_object())
    throw std::invalid_argument(where + ": " + (prefix.empty() ? "the file" : user_text(prefix)) +
                                " should be a JSON object of name: value");
  for (const auto& [key, value] : j.items()) {
    const std::string name = join(prefix, key);
    if (value.is_object()) {
      read_json(value, name, where, out);
      continue;
    }
    Scalar s;
    if (value.is_null()) s = std::monostate{};
    else if (value.is_boolean()) s = value.get<bool>();
    else if (value.is_number_unsigned() && value.get<std::uint64_t>() > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()))
      s = value.get<double>();  // 18446744073709551615 is that number, not -1
    else if (value.is_number_integer()) s = value.get<std::int64_t>();
    else if (value.is_number()) s = value.get<double>();
    else if (value.is_string()) s = value.get<std::string>();
    else s = value.dump();
    out.push_back({name, s, where});
  }
}
}  // namespace detail

// The entries of a JSON object (nested objects are nested sets); `where` names the source.
inline std::vector<ConfigEntry> read_json(const nlohmann::json& j, const std::string& where = "JSON") {
  std::vector<ConfigEntry> out;
  detail::read_json(j, "", where, out);
  return out;
}

// Parses JSON text; a syntax error -> one line "a.json: parse error at line 3, column 5: ...".
inline std::vector<ConfigEntry> read_json_text(const std::string& text, const std::string& where) {
  detail::check_json_limits(text, where);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    std::string what = e.what();
    const auto bracket = what.find("] ");
    if (bracket != std::string::npos) what = what.substr(bracket + 2);
    throw std::invalid_argument(where + ": " + what);
  }
  return read_json(j, where);
}

// Reads a JSON object into p (see the top of the file); the result is not validated.
template <Reflected T>
void from_json(T& p, const nlohmann::json& j, const std::string& where = "JSON", Spelling* spelling = nullptr) {
  apply_entries(p, read_json(j, where), spelling);
}

// ---- TOML ------------------------------------------------------------------------------

// A TOML float always has a '.' or an exponent ("2000.0", "1e-06").
inline std::string toml_number(double x) {
  std::string s = format_number(x);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";
  return s;
}

namespace detail {
inline std::string toml_comment(const Info& info, std::string_view extra = {}) {
  std::string c = "  # ";
  if (!info.unit.empty()) c += std::string(info.unit) + ": ";
  c += std::string(info.description);
  if (!extra.empty()) c += " (" + std::string(extra) + ")";
  return c;
}
template <class T>
void to_toml(const T& p, const std::string& prefix, std::ostringstream& os) {
  // Keys of a table come before its sub-tables.
  for_each_field(p, [&](std::string_view name, const auto& v, const Info& info) {
    using V = std::remove_cvref_t<decltype(v)>;
    constexpr Kind k = kind_of<V>();
    if constexpr (k == Kind::nested || k == Kind::list) {
      return;
    } else if constexpr (k == Kind::choice) {
      os << name << " = \"" << choice_name(v) << '"' << toml_comment(info, choice_list<V>(" | "));
    } else if constexpr (k == Kind::boolean || k == Kind::integer) {
      os << name << " = " << value_text(v) << toml_comment(info);
    } else if constexpr (k == Kind::numbers) {
      os << name << " = [";
      for (int i = 0; i < v.count; ++i) os << (i ? ", " : "") << toml_number(v[i]);
      os << ']' << toml_comment(info);
    } else if constexpr (k == Kind::optional_number) {
      if constexpr (std::is_integral_v<typename V::value_type>) {  // a count: a TOML integer
        if (v) os << name << " = " << value_text(v) << toml_comment(info);
        else os << "# " << name << " is absent" << toml_comment(info);
      } else {
        if (v) os << name << " = " << toml_number(monopod::value_of(*v)) << toml_comment(info);
        else os << "# " << name << " is absent" << toml_comment(info);
      }
    } else {
      os << name << " = " << toml_number(monopod::value_of(v)) << toml_comment(info);
    }
    os << '\n';
  });
  for_each_field(p, [&](std::string_view name, const auto& v, const Info& info) {
    using V = std::remove_cvref_t<decltype(v)>;
    if constexpr (Reflected<V>) {
      const std::string path = join(prefix, name);
      os << "\n[" << path << "]  # " << info.description << '\n';
      to_toml(v, path, os);
    }
  });
}

}  // namespace detail

// Every value of p as TOML, each with "# unit: description" (choices list their names);
// `heading` (may be empty) becomes comment lines at the top.
template <Reflected T>
std::string to_toml(const T& p, std::string_view heading = {}) {
  std::ostringstream os;
  std::string_view rest = heading;
  while (!rest.empty()) {
    const auto nl = rest.find('\n');
    os << "# " << rest.substr(0, nl) << '\n';
    rest = nl == std::string_view::npos ? std::string_view{} : rest.substr(nl + 1);
  }
  detail::to_toml(p, "", os);
  return os.str();
}

}  // namespace monopod::params
