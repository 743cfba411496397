// Reflected parameter sets: each field declared once, with its unit, bounds and meaning.
//
//   struct Ground {
//     MONOPOD_PARAMS(Ground,
//       (double, Kn, 8.5e6, "N/m^1.5", positive, "normal stiffness"),
//       (double, mu, 1.0,   "-",       non_negative, "friction coefficient"))
//   };
//
// declares the plain members `double Kn = 8.5e6; double mu = 1.0;` (the struct stays an
// aggregate, usable as is in the hot loop), a descriptor array `monopod_info` in the same
// order, and models Boost.Hana's Struct concept (the nested `hana_accessors_impl` that
// BOOST_HANA_DEFINE_STRUCT would write, which cannot carry default member initializers).
// Everything below is generated from that one declaration, through hana::accessors:
//   set(p, "robot.K", "2500")   set by dotted path, or by a bare leaf name ("K") when it
//                               is unique in the set; the text is parsed for the field's
//                               type (number, integer, true/false, choice name)
//   get(p, "K")                 the value as text
//   validate(p)                 bounds of every field, then the struct's own
//                               validate_relations() hook for cross-field checks; throws
//                               std::invalid_argument "K = -1 (N/m), should be > 0"
//   leaves(p)                   (path, value, unit, description, bounds) of every field
// JSON and TOML output live in <monopod/config/json.hpp> (nlohmann_json), TOML reading in
// <monopod/config/toml.hpp> (toml11).
//
// Field types: floating point or any scalar S convertible from double (dual numbers:
// read through value()/real()), integers, bool, std::optional<number> (summaries: absent
// figures; std::optional<integer> for counts, written and read as an integer or null), enums
// declared with MONOPOD_CHOICES (typed choices with names), short lists of numbers
// (NumberList: "0.3,0.7,0.45", each entry within the field's bound), and nested reflected
// structs. Reflection runs only in set-up code (parsing, validation, output),
// never in the hot loop. Field tuple: (type, name, default, unit, bound, description);
// bound is one of the functions in monopod::params::bounds (written without namespace).
#pragma once

#include <array>
#include <charconv>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include <boost/hana/accessors.hpp>
#include <monopod/scalar.hpp>

#include <boost/hana/for_each.hpp>
#include <boost/hana/pair.hpp>
#include <boost/hana/string.hpp>
#include <boost/hana/tuple.hpp>
#include <boost/preprocessor/cat.hpp>
#include <boost/preprocessor/punctuation/comma_if.hpp>
#include <boost/preprocessor/seq/for_each.hpp>
#include <boost/preprocessor/seq/for_each_i.hpp>
#include <boost/preprocessor/stringize.hpp>
#include <boost/preprocessor/tuple/elem.hpp>
#include <boost/preprocessor/variadic/size.hpp>
#include <boost/preprocessor/variadic/to_seq.hpp>

namespace monopod::params {

// Admissible interval of a numeric field; every number must also be finite.
struct Bound {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false, hi_open = false;

  [[nodiscard]] constexpr bool unbounded() const {
    return lo == -std::numeric_limits<double>::infinity() && hi == std::numeric_limits<double>::infinity();
  }
  [[nodiscard]] bool contains(double x) const {
    if (!std::isfinite(x)) return false;
    if (lo_open ? !(x > lo) : !(x >= lo)) return false;
    return hi_open ? x < hi : x <= hi;
  }
  // "> 0", ">= 0", "< 0", "in [0, 1]", "finite".
  [[nodiscard]] std::string text() const;
};

namespace bounds {
inline constexpr double inf = std::numeric_limits<double>::infinity();
inline constexpr Bound any{};
inline constexpr Bound positive{0.0, inf, true, false};
inline constexpr Bound non_negative{0.0, inf, false, false};
inline constexpr Bound negative{-inf, 0.0, false, true};
constexpr Bound above(double lo) { return {lo, inf, true, false}; }
constexpr Bound at_least(double lo) { return {lo, inf, false, false}; }
constexpr Bound in(double lo, double hi) { return {lo, hi, false, false}; }
}  // namespace bounds

// The descriptor of one field (its name comes from the Hana key).
struct Info {
  std::string_view unit;  // "-" for dimensionless, "" for nested sets and choices
  Bound bound;
  std::string_view description;
};

namespace detail {
// The member at pointer M, as a Hana accessor (a function of the struct).
template <auto M>
struct member {
  template <class T>
  constexpr decltype(auto) operator()(T&& t) const {
    return (static_cast<T&&>(t).*M);
  }
};
}  // namespace detail

}  // namespace monopod::params

#define MONOPOD_PARAMS_MEMBER_(r, data, f) \
  BOOST_PP_TUPLE_ELEM(0, f) BOOST_PP_TUPLE_ELEM(1, f) = BOOST_PP_TUPLE_ELEM(2, f);
#define MONOPOD_PARAMS_INFO_(r, data, i, f)                                                       \
  BOOST_PP_COMMA_IF(i)::monopod::params::Info {                                                   \
    BOOST_PP_TUPLE_ELEM(3, f), ::monopod::params::bounds::BOOST_PP_TUPLE_ELEM(4, f),              \
        BOOST_PP_TUPLE_ELEM(5, f)                                                                  \
  }
#define MONOPOD_PARAMS_ACCESSOR_(r, Self, i, f)                                                   \
  BOOST_PP_COMMA_IF(i)::boost::hana::make_pair(                                                   \
      BOOST_HANA_STRING(BOOST_PP_STRINGIZE(BOOST_PP_TUPLE_ELEM(1, f))),                           \
      ::monopod::params::detail::member<&Self::BOOST_PP_TUPLE_ELEM(1, f)>{})
#define MONOPOD_PARAMS_SEQ_(Self, seq)                                                             \
  BOOST_PP_SEQ_FOR_EACH(MONOPOD_PARAMS_MEMBER_, ~, seq)                                            \
  static constexpr ::monopod::params::Info monopod_info[] = {                                      \
      BOOST_PP_SEQ_FOR_EACH_I(MONOPOD_PARAMS_INFO_, ~, seq)};                                      \
  struct hana_accessors_impl {                                                                     \
    static constexpr auto apply() {                                                                \
      return ::boost::hana::make_tuple(BOOST_PP_SEQ_FOR_EACH_I(MONOPOD_PARAMS_ACCESSOR_, Self, seq)); \
    }                                                                                              \
  };
// Declares the fields of Self (see the top of this file). Up to 64 fields per struct.
#define MONOPOD_PARAMS(Self, ...) MONOPOD_PARAMS_SEQ_(Self, BOOST_PP_VARIADIC_TO_SEQ(__VA_ARGS__))

#define MONOPOD_CHOICE_NAME_(r, data, i, e) BOOST_PP_COMMA_IF(i) BOOST_PP_STRINGIZE(e)
#define MONOPOD_CHOICE_ENUM_(r, data, i, e) BOOST_PP_COMMA_IF(i) e
// Declares `enum class Name { a, b }` and its names {"a", "b"}, found by argument-dependent
// lookup: a field of type Name is set and written as one of the names.
#define MONOPOD_CHOICES(Name, ...)                                                                 \
  enum class Name { BOOST_PP_SEQ_FOR_EACH_I(MONOPOD_CHOICE_ENUM_, ~, BOOST_PP_VARIADIC_TO_SEQ(__VA_ARGS__)) }; \
  [[maybe_unused]] constexpr std::array<std::string_view, BOOST_PP_VARIADIC_SIZE(__VA_ARGS__)>     \
  monopod_choice_names(Name) {                                                                     \
    return {BOOST_PP_SEQ_FOR_EACH_I(MONOPOD_CHOICE_NAME_, ~, BOOST_PP_VARIADIC_TO_SEQ(__VA_ARGS__))}; \
  }

namespace monopod::params {

template <class T>
concept Reflected = requires { T::monopod_info; typename T::hana_accessors_impl; };
template <class T>
concept Choice = std::is_enum_v<T> && requires(T t) { monopod_choice_names(t); };
template <class T>
struct is_optional : std::false_type {};
template <class T>
struct is_optional<std::optional<T>> : std::true_type {};
// std::optional of an integer: a count (written and read as an integer or null).
template <class T>
struct is_optional_integer : std::false_type {};
template <class T>
struct is_optional_integer<std::optional<T>> : std::is_integral<T> {};
// A short list of numbers, fixed capacity (no allocation: usable in the hot loop): text
// "0.3,0.7,0.45" (brackets and spaces allowed: "[0.3, 0.7]"), a JSON or TOML array, each
// entry checked against the field's bound by validate. 1 to capacity entries.
struct NumberList {
  static constexpr int capacity = 8;
  std::array<double, capacity> values{};
  int count = 0;
  NumberList() = default;
  NumberList(std::initializer_list<double> v) {
    for (const double x : v)
      if (count < capacity) values[static_cast<std::size_t>(count++)] = x;
  }
  double operator[](int i) const { return values[static_cast<std::size_t>(i)]; }
  bool operator==(const NumberList& o) const {
    if (count != o.count) return false;
    for (int i = 0; i < count; ++i)
      if (values[static_cast<std::size_t>(i)] != o.values[static_cast<std::size_t>(i)]) return false;
    return true;
  }
};

template <class T>
struct is_list : std::false_type {};
template <class T, class A>
struct is_list<std::vector<T, A>> : std::true_type {};


// Text the user typed, quoted for a one-line message: 'K=2x00'. Control characters are
// escaped (\n, \t, \x1b) so a message stays one line, and a word longer than 64
// characters is cut ("...") so a message stays readable.
inline std::string user_text(std::string_view text) {
  constexpr std::size_t longest = 64;
  std::string q = "'";
  for (std::size_t i = 0; i < text.size() && i < longest; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') q += "\\n";
    else if (c == '\t') q += "\\t";
    else if (c == '\r') q += "\\r";
    else if (c < 0x20 || c == 0x7f) {
      constexpr char hex[] = "0123456789abcdef";
      q += "\\x";
      q += hex[c >> 4];
      q += hex[c & 15];
    } else q += static_cast<char>(c);
  }
  if (text.size() > longest) q += "...";
  return q + "'";
}

// Shortest text that reads back to the same double ("2000", "0.2", "1e-06").
inline std::string format_number(double x) {
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  return std::string(buf, r.ptr);
}

inline std::string Bound::text() const {
  const bool has_lo = lo != -std::numeric_limits<double>::infinity();
  const bool has_hi = hi != std::numeric_limits<double>::infinity();
  if (has_lo && has_hi)
    return std::string("in ") + (lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) +
           (hi_open ? ")" : "]");
  if (has_lo) return (lo_open ? "> " : ">= ") + format_number(lo);
  if (has_hi) return (hi_open ? "< " : "<= ") + format_number(hi);
  return "finite";
}

// The one formatter of a rejected value: "K = -1 (N/m), should be > 0".
inline std::string should_be(std::string_view name, std::string_view value, std::string_view unit,
                             std::string_view should) {
  std::string s = std::string(name) + " = " + std::string(value);
  if (!unit.empty() && unit != "-") s += " (" + std::string(unit) + ")";
  return s + ", should be " + std::string(should);
}

// Calls f(name, field&, info) for each field of p, in declaration order.
template <class T, class F>
void for_each_field(T& p, F&& f) {
  using P = std::remove_const_t<T>;
  static_assert(Reflected<P>, "for_each_field: the type is not declared with MONOPOD_PARAMS");
  std::size_t i = 0;
  boost::hana::for_each(boost::hana::accessors<P>(), [&](auto pair) {
    f(std::string_view(boost::hana::to<const char*>(boost::hana::first(pair))), boost::hana::second(pair)(p),
      P::monopod_info[i]);
    ++i;
  });
}

// The field kinds, for typed text and typed config values. `list` (a std::vector of
// reflected sets: every flight interval, every event) is for summaries: written, never set.
enum class Kind { number, integer, boolean, choice, optional_number, nested, list, numbers };
template <class V>
constexpr Kind kind_of() {
  if constexpr (Reflected<V>) return Kind::nested;
  else if constexpr (std::is_same_v<V, bool>) return Kind::boolean;
  else if constexpr (Choice<V>) return Kind::choice;
  else if constexpr (std::is_integral_v<V>) return Kind::integer;
  else if constexpr (is_optional<V>::value) return Kind::optional_number;
  else if constexpr (is_list<V>::value) return Kind::list;
  else if constexpr (std::is_same_v<V, NumberList>) return Kind::numbers;
  else return Kind::number;
}

// The names of a choice type, joined: "trapezoidal, dormand_prince54".
template <Choice E>
std::string choice_list(std::string_view sep = ", ") {
  std::string s;
  for (const auto n : monopod_choice_names(E{})) s += (s.empty() ? "" : std::string(sep)) + std::string(n);
  return s;
}
template <Choice E>
std::string_view choice_name(E e) {
  const auto names = monopod_choice_names(e);
  const auto i = static_cast<std::size_t>(e);
  return i < names.size() ? names[i] : std::string_view("?");
}
template <Choice E>
std::optional<E> choice_from(std::string_view text) {
  const auto names = monopod_choice_names(E{});
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == text) return static_cast<E>(i);
  return std::nullopt;
}

// A leaf field's value as text: numbers as format_number, true/false, choice names,
// "null" for an absent optional.
template <class V>
std::string value_text(const V& v) {
  constexpr Kind k = kind_of<V>();
  if constexpr (k == Kind::boolean) return v ? "true" : "false";
  else if constexpr (k == Kind::choice) return std::string(choice_name(v));
  else if constexpr (k == Kind::integer) return std::to_string(v);
  else if constexpr (k == Kind::optional_number) {
    if constexpr (std::is_integral_v<typename V::value_type>) return v ? std::to_string(*v) : "null";
    else return v ? format_number(monopod::value_of(*v)) : "null";
  } else if constexpr (k == Kind::number) return format_number(monopod::value_of(v));
  else if constexpr (k == Kind::list) return "[" + std::to_string(v.size()) + " entries]";
  else if constexpr (k == Kind::numbers) {
    std::string t;
    for (int i = 0; i < v.count; ++i) {
      if (i) t += ',';
      t += format_number(v[i]);
    }
    return t;
  } else static_assert(k != Kind::nested, "value_text of a nested set");
}

// What a leaf accepts, for messages: "a finite number", "true or false", "one of a, b".
template <class V>
std::string accepted_values() {
  constexpr Kind k = kind_of<V>();
  if constexpr (k == Kind::boolean) return "true or false";
  else if constexpr (k == Kind::choice) return "one of " + choice_list<V>();
  else if constexpr (k == Kind::integer) return "an integer";
  else if constexpr (is_optional_integer<V>::value) return "an integer";
  else if constexpr (k == Kind::list) return "nothing (a list of results, not settable)";
  else if constexpr (k == Kind::numbers)
    return "a comma-separated list of 1 to " + std::to_string(NumberList::capacity) + " finite numbers";
  else return "a finite number";
}

// Parses text for a leaf of type V; nullopt when malformed.
template <class V>
std::optional<V> parse_value(std::string_view text) {
  constexpr Kind k = kind_of<V>();
  if constexpr (k == Kind::boolean) {
    if (text == "true") return true;
    if (text == "false") return false;
    return std::nullopt;
  } else if constexpr (k == Kind::choice) {
    return choice_from<V>(text);
  } else if constexpr (is_optional_integer<V>::value) {
    const auto i = parse_value<typename V::value_type>(text);
    return i ? std::optional<V>(V{*i}) : std::nullopt;
  } else if constexpr (k == Kind::integer) {
    V v{};
    const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.empty() || r.ec != std::errc{} || r.ptr != text.data() + text.size()) return std::nullopt;
    return v;
  } else if constexpr (k == Kind::list) {
    return std::nullopt;
  } else if constexpr (k == Kind::numbers) {
    std::string_view t = text;
    const auto trim = [](std::string_view& x) {
      while (!x.empty() && (x.front() == ' ' || x.front() == '\t')) x.remove_prefix(1);
      while (!x.empty() && (x.back() == ' ' || x.back() == '\t')) x.remove_suffix(1);
    };
    trim(t);
    if (t.size() >= 2 && t.front() == '[' && t.back() == ']') t = t.substr(1, t.size() - 2);
    NumberList out;
    while (true) {
      const auto comma = t.find(',');
      std::string_view item = t.substr(0, comma);
      trim(item);
      const auto x = parse_value<double>(item);  // the one number parser: finite, whole text
      if (!x || out.count == NumberList::capacity) return std::nullopt;
      out.values[static_cast<std::size_t>(out.count++)] = *x;
      if (comma == std::string_view::npos) break;
      t.remove_prefix(comma + 1);
    }
    return out;
  } else {
    double v = 0.0;
    const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
    if (text.empty() || r.ec != std::errc{} || r.ptr != text.data() + text.size() || !std::isfinite(v))
      return std::nullopt;
    if constexpr (k == Kind::optional_number) return V{typename V::value_type(v)};
    else return V(v);
  }
}

// One leaf of a parameter tree, as text (for listings and messages).
struct Leaf {
  std::string path;  // dotted: "robot.K"
  std::string value;
  std::string_view unit;
  std::string_view description;
  std::string bound;    // bound text for numbers, the accepted values otherwise
  std::string accepts;  // "a finite number", "true or false", "one of ..."
};

namespace detail {
inline std::string join(std::string_view prefix, std::string_view name) {
  return prefix.empty() ? std::string(name) : std::string(prefix) + "." + std::string(name);
}
// Calls f(path, field&, info) for each leaf under p, depth first, in declaration order.
template <class T, class F>
void for_each_leaf(T& p, std::string_view prefix, F& f) {
  for_each_field(p, [&](std::string_view name, auto& field, const Info& info) {
    using V = std::remove_cvref_t<decltype(field)>;
    const std::string path = join(prefix, name);
    if constexpr (Reflected<V>) for_each_leaf(field, path, f);
    else f(path, field, info);
  });
}
}  // namespace detail

template <class T, class F>
void for_each_leaf(T& p, F&& f) {
  detail::for_each_leaf(p, "", f);
}

template <Reflected T>
std::vector<Leaf> leaves(const T& p) {
  std::vector<Leaf> out;
  for_each_leaf(p, [&](const std::string& path, const auto& v, const Info& info) {
    using V = std::remove_cvref_t<decltype(v)>;
    constexpr Kind k = kind_of<V>();
    out.push_back({path, value_text(v), info.unit, info.description,
                   (k == Kind::number || k == Kind::integer || k == Kind::numbers) ? info.bound.text()
                                                                                    : accepted_values<V>(),
                   accepted_values<V>()});
  });
  return out;
}

// Every leaf path, joined: "kp, kd, reference".
template <Reflected T>
std::string accepted_names(const T& p) {
  std::string s;
  for_each_leaf(p, [&](const std::string& path, const auto&, const Info&) { s += (s.empty() ? "" : ", ") + path; });
  return s;
}

// The full path of `name`: itself if it is a leaf path, else the one leaf whose last
// component is `name`. Unknown or ambiguous -> std::invalid_argument listing the accepted.
template <Reflected T>
std::string resolve(const T& p, std::string_view name) {
  std::vector<std::string> matches;
  bool exact = false;
  for_each_leaf(p, [&](const std::string& path, const auto&, const Info&) {
    if (path == name) exact = true;
    const auto dot = path.rfind('.');
    if (dot != std::string::npos && std::string_view(path).substr(dot + 1) == name) matches.push_back(path);
  });
  if (exact) return std::string(name);
  if (matches.size() == 1) return matches.front();
  if (matches.size() > 1) {
    std::string list;
    for (const auto& m : matches) list += (list.empty() ? "" : ", ") + m;
    throw std::invalid_argument("ambiguous parameter " + user_text(name) + ", write one of: " + list);
  }
  throw std::invalid_argument("unknown parameter " + user_text(name) + ", accepted: " + accepted_names(p));
}

// Calls f(field&, info) on the leaf at the full path `path`; false when there is none.
template <class T, class F>
bool with_leaf(T& p, std::string_view path, F&& f) {
  bool found = false;
  for_each_leaf(p, [&](const std::string& leaf, auto& v, const Info& info) {
    if (!found && leaf == path) {
      found = true;
      f(v, info);
    }
  });
  return found;
}

// Sets the leaf `name` (see resolve) from text; the set is not validated (related values
// may change together: validate the final set). Malformed text -> std::invalid_argument
// "malformed value 'abc' for K, should be a finite number". Returns the full path.
template <Reflected T>
std::string set(T& p, std::string_view name, std::string_view text) {
  const std::string path = resolve(p, name);
  with_leaf(p, path, [&](auto& v, const Info&) {
    using V = std::remove_cvref_t<decltype(v)>;
    const auto parsed = parse_value<V>(text);
    if (!parsed)
      throw std::invalid_argument("malformed value " + user_text(text) + " for " + std::string(name) +
                                  ", should be " + accepted_values<V>());
    v = *parsed;
  });
  return path;
}

// The leaf `name` (see resolve) as text.
template <Reflected T>
std::string get(const T& p, std::string_view name) {
  std::string out;
  with_leaf(p, resolve(p, name), [&](const auto& v, const Info&) { out = value_text(v); });
  return out;
}

// How the user wrote each parameter they set ("K" for robot.K), so that messages name
// it their way; a path not in the list is named by its full path.
class Spelling {
 public:
  void add(std::string path, std::string as_written) {
    for (auto& e : entries_)
      if (e.first == path) {
        e.second = std::move(as_written);
        return;
      }
    entries_.emplace_back(std::move(path), std::move(as_written));
  }
  [[nodiscard]] std::string operator()(std::string_view path) const {
    for (const auto& e : entries_)
      if (e.first == path) return e.second;
    return std::string(path);
  }

 private:
  std::vector<std::pair<std::string, std::string>> entries_;
};

// Names fields inside one (possibly nested) set, for validate_relations hooks:
// names("l2") is "l2", "robot.l2" or the user's spelling of it.
struct Names {
  const Spelling* spelling = nullptr;
  std::string prefix;
  [[nodiscard]] std::string operator()(std::string_view field) const {
    const std::string path = detail::join(prefix, field);
    return spelling ? (*spelling)(path) : path;
  }
};

// Throws the standard message for field `field` of p ("c2 = 0.4 (m), should be in [0,
// l2 = 0.3]") unless ok. For validate_relations hooks.
template <Reflected T>
void require(const T& p, const Names& names, std::string_view field, bool ok, std::string_view should) {
  if (ok) return;
  for_each_field(p, [&](std::string_view name, const auto& v, const Info& info) {
    using V = std::remove_cvref_t<decltype(v)>;
    if constexpr (!Reflected<V>) {
      if (name == field) throw std::invalid_argument(should_be(names(field), value_text(v), info.unit, should));
    }
  });
  throw std::logic_error("require: no field '" + std::string(field) + "'");
}

namespace detail {
// The slow path of validate, compiled once per translation unit rather than once per field.
[[gnu::cold]] [[noreturn]] inline void reject(const Names& names, std::string_view name, const std::string& value,
                                              std::string_view unit, const std::string& should) {
  throw std::invalid_argument(should_be(names(name), value, unit, should));
}
inline void check_number(const Names& names, std::string_view name, double x, const Info& info) {
  if (!info.bound.contains(x)) reject(names, name, format_number(x), info.unit, info.bound.text());
}

template <class T>
void validate(const T& p, const Names& names) {
  for_each_field(p, [&](std::string_view name, const auto& v, const Info& info) {
    using V = std::remove_cvref_t<decltype(v)>;
    constexpr Kind k = kind_of<V>();
    if constexpr (k == Kind::nested) {
      validate(v, Names{names.spelling, join(names.prefix, name)});
    } else if constexpr (k == Kind::number) {
      check_number(names, name, monopod::value_of(v), info);
    } else if constexpr (k == Kind::integer) {
      if (!info.bound.contains(static_cast<double>(v))) reject(names, name, std::to_string(v), info.unit, info.bound.text());
    } else if constexpr (k == Kind::numbers) {
      if (v.count < 1 || v.count > NumberList::capacity)
        reject(names, name, value_text(v), info.unit, accepted_values<V>());
      for (int i = 0; i < v.count; ++i)
        if (!info.bound.contains(v[i]))
          reject(names, name, value_text(v), info.unit, "a list of entries each " + info.bound.text());
    } else if constexpr (k == Kind::choice) {
      if (static_cast<std::size_t>(v) >= monopod_choice_names(v).size())
        reject(names, name, std::to_string(static_cast<long>(v)), "", accepted_values<V>());
    }
  });
  if constexpr (requires { p.validate_relations(names); }) p.validate_relations(names);
}
}  // namespace detail

// Checks every field's bounds, then each set's validate_relations(Names) hook; throws
// std::invalid_argument with should_be()'s message for the first bad value.
template <Reflected T>
void validate(const T& p, const Spelling* spelling = nullptr) {
  detail::validate(p, Names{spelling, ""});
}

}  // namespace monopod::params
