// How the CLI spells a catalog entry's type (include/monopod/catalog.hpp): its name as the
// code writes it, its template's name, and a robot model's CLI name.
#pragma once

#include <cctype>
#include <string>
#include <string_view>

#include <monopod/catalog.hpp>

namespace monopod::cli {

// T's name as the compiler spells it, e.g. "monopod::laws::BalanceLaw<double, monopod::robots::Angle::relative, ...>".
template <class T>
std::string_view raw_type_name() {
#if defined(__clang__) || defined(__GNUC__)
  const std::string_view f = __PRETTY_FUNCTION__;
  const std::string_view key = "T = ";
  const std::size_t from = f.find(key) + key.size();
  const std::size_t to = f.find_first_of(";]", from);
  return f.substr(from, to - from);
#else
  static_assert(sizeof(T) == 0, "monopod: raw_type_name needs GCC or Clang");
  return {};
#endif
}

// T's name without lower-case namespace qualifiers (monopod::, laws::, sig::, toy::...):
// "BalanceLaw<double, Angle::relative, SpringyDip<double> >" reads as it is written in code.
template <class T>
std::string type_name() {
  const std::string_view raw = raw_type_name<T>();
  std::string out;
  for (std::size_t i = 0; i < raw.size();) {
    // An identifier: keep it unless it is a lower-case namespace followed by "::".
    if (std::isalpha(static_cast<unsigned char>(raw[i])) || raw[i] == '_') {
      std::size_t j = i;
      while (j < raw.size() && (std::isalnum(static_cast<unsigned char>(raw[j])) || raw[j] == '_')) ++j;
      const bool qualifier = raw.substr(j, 2) == "::" && std::islower(static_cast<unsigned char>(raw[i]));
      if (qualifier) {
        i = j + 2;
      } else {
        out.append(raw.substr(i, j - i));
        i = j;
      }
    } else {
      if (raw[i] == '>' && !out.empty() && out.back() == ' ') out.pop_back();  // "<double> >" -> "<double>>"
      out += raw[i++];
    }
  }
  return out;
}

// The template's (or class's) own name: "BalanceLaw" for BalanceLaw<double, ...>.
template <class T>
std::string short_name() {
  const std::string n = type_name<T>();
  return n.substr(0, n.find('<'));
}

// "SpringyDip" -> "springy-dip": the CLI's name of a robot model.
inline std::string kebab_case(std::string_view camel) {
  std::string out;
  for (std::size_t i = 0; i < camel.size(); ++i) {
    const char c = camel[i];
    if (std::isupper(static_cast<unsigned char>(c))) {
      if (i > 0) out += '-';
      out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else {
      out += c;
    }
  }
  return out;
}

}  // namespace monopod::cli
