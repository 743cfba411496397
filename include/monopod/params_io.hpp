// Reflected parameter sets (<monopod/params.hpp>) to and from JSON (nlohmann_json) and
// TOML (toml11 3.x), generated from the one field declaration.
//
//   to_json(p)             in declaration order: {"integrator": "trapezoidal", "robot": {"K": 2000, ...}, ...};
//                          an absent optional is null
//   to_toml(p, heading)    every value, with its unit and description as a comment;
//                          nested sets as [tables]
//   load_config(p, file)   reads FILE.toml or FILE.json (by extension) into p. Keys are
//                          paths (nested tables/objects, or dotted keys) or bare leaf names
//                          unique in the set; values are typed (numbers, integers,
//                          true/false, choice names as strings). Every error is one line
//                          naming the file (and, for TOML, the line).
// Kept apart from params.hpp so that robot and block headers do not pull in the JSON and
// TOML parsers.
#pragma once

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <variant>

#include <nlohmann/json.hpp>
#include <toml.hpp>

#include <monopod/params.hpp>

namespace monopod::params {

// A typed value read from a config file (monostate: JSON null).
using Scalar = std::variant<std::monostate, bool, std::int64_t, double, std::string>;

inline std::string scalar_text(const Scalar& v) {
  if (std::holds_alternative<std::monostate>(v)) return "null";
  if (const auto* b = std::get_if<bool>(&v)) return *b ? "true" : "false";
  if (const auto* i = std::get_if<std::int64_t>(&v)) return std::to_string(*i);
  if (const auto* d = std::get_if<double>(&v)) return format_number(*d);
  return "\"" + std::get<std::string>(v) + "\"";
}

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
      if (const auto* i = std::get_if<std::int64_t>(&value)) v = static_cast<V>(*i);
      else reject();
    } else if constexpr (k == Kind::list) {
      reject();
    } else {
      if constexpr (k == Kind::optional_number) {
        if (std::holds_alternative<std::monostate>(value)) {
          v.reset();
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
    } else if constexpr (k == Kind::choice) slot = std::string(choice_name(v));
    else if constexpr (k == Kind::boolean || k == Kind::integer) slot = v;
    else if constexpr (k == Kind::optional_number) slot = v ? nlohmann::ordered_json(to_double(*v)) : nlohmann::ordered_json(nullptr);
    else slot = to_double(v);
  });
  return j;
}

namespace detail {
template <class T>
void from_json(T& p, const nlohmann::json& j, const std::string& prefix, const std::string& where,
               Spelling* spelling) {
  if (!j.is_object())
    throw std::invalid_argument(where + ": " + (prefix.empty() ? "the file" : "'" + prefix + "'") +
                                " should be a JSON object of name: value");
  for (const auto& [key, value] : j.items()) {
    const std::string name = join(prefix, key);
    if (value.is_object()) {
      from_json(p, value, name, where, spelling);
      continue;
    }
    Scalar s;
    if (value.is_null()) s = std::monostate{};
    else if (value.is_boolean()) s = value.template get<bool>();
    else if (value.is_number_integer()) s = value.template get<std::int64_t>();
    else if (value.is_number()) s = value.template get<double>();
    else if (value.is_string()) s = value.template get<std::string>();
    else s = value.dump();
    try {
      const std::string path = set_value(p, name, s);
      if (spelling) spelling->add(path, name);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(where + ": " + e.what());
    }
  }
}
}  // namespace detail

// Reads a JSON object into p (see the top of the file); the result is not validated.
template <Reflected T>
void from_json(T& p, const nlohmann::json& j, const std::string& where = "JSON", Spelling* spelling = nullptr) {
  detail::from_json(p, j, "", where, spelling);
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
    } else if constexpr (k == Kind::optional_number) {
      if (v) os << name << " = " << toml_number(to_double(*v)) << toml_comment(info);
      else os << "# " << name << " is absent" << toml_comment(info);
    } else {
      os << name << " = " << toml_number(to_double(v)) << toml_comment(info);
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

inline std::string toml_where(const std::string& file, const toml::value& v) {
  const auto line = v.location().line();
  return line > 0 && v.location().file_name() != "unknown file" ? file + ":" + std::to_string(line) : file;
}

template <class T>
void from_toml(T& p, const toml::value& table, const std::string& prefix, const std::string& file,
               Spelling* spelling) {
  for (const auto& [key, value] : table.as_table()) {
    const std::string name = join(prefix, key);
    if (value.is_table()) {
      from_toml(p, value, name, file, spelling);
      continue;
    }
    Scalar s;
    if (value.is_boolean()) s = value.as_boolean();
    else if (value.is_integer()) s = static_cast<std::int64_t>(value.as_integer());
    else if (value.is_floating()) s = static_cast<double>(value.as_floating());
    else if (value.is_string()) s = value.as_string().str;
    else s = toml::format(value);
    try {
      const std::string path = set_value(p, name, s);
      if (spelling) spelling->add(path, name);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(toml_where(file, value) + ": " + e.what());
    }
  }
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

// Reads TOML text into p; `file` names it in messages ("a.toml:3: ...").
template <Reflected T>
void from_toml(T& p, const std::string& text, const std::string& file, Spelling* spelling = nullptr) {
  toml::value root;
  try {
    std::istringstream in(text);
    root = toml::parse(in, file);
  } catch (const toml::exception& e) {
    // toml11's message spans several lines (a code excerpt): keep its first line.
    std::string what = e.what();
    what = what.substr(0, what.find('\n'));
    if (what.rfind("[error] ", 0) == 0) what = what.substr(8);
    if (what.rfind("toml::", 0) == 0 && what.find(": ") != std::string::npos) what = what.substr(what.find(": ") + 2);
    throw std::invalid_argument(file + ":" + std::to_string(e.location().line()) + ": " + what);
  }
  detail::from_toml(p, root, "", file, spelling);
}

// Reads FILE.toml or FILE.json into p; the result is not validated. Every error is one
// std::invalid_argument line naming the file.
template <Reflected T>
void load_config(T& p, const std::filesystem::path& file, Spelling* spelling = nullptr) {
  const std::string name = file.string();
  const auto ext = file.extension().string();
  if (ext != ".toml" && ext != ".json")
    throw std::invalid_argument("config file '" + name + "' should end in .toml or .json");
  std::ifstream in(file);
  if (!in) throw std::invalid_argument("cannot read config file '" + name + "'");
  std::ostringstream text;
  text << in.rdbuf();
  if (ext == ".toml") {
    from_toml(p, text.str(), name, spelling);
    return;
  }
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text.str());
  } catch (const nlohmann::json::exception& e) {
    std::string what = e.what();
    const auto bracket = what.find("] ");
    if (bracket != std::string::npos) what = what.substr(bracket + 2);
    throw std::invalid_argument(name + ": " + what);
  }
  from_json(p, j, name, spelling);
}

}  // namespace monopod::params
