// monopod::params on a small set with every field kind (number, int, bool, choice,
// optional, nested twice) and on the library's own sets (SpringyDipParams, CompliantParams).
#include <doctest/doctest.h>

#include <optional>
#include <stdexcept>
#include <string>

#include <monopod/robots/contact/compliant.hpp>
#include <monopod/config/toml.hpp>
#include <monopod/robots/dip/presets.hpp>

namespace params = monopod::params;

namespace demo {
MONOPOD_CHOICES(Method, euler, rk4)

struct Inner {
  MONOPOD_PARAMS(Inner,
    (double, K, 2000.0, "N/m", positive, "stiffness"),
    (double, len, 0.3, "m", positive, "length"),
    (double, c, 0.1, "m", non_negative, "offset along the length"))
  void validate_relations(const params::Names& n) const {
    params::require(*this, n, "c", c <= len, "<= " + n("len") + " = " + params::format_number(len));
  }
};

struct Outer {
  MONOPOD_PARAMS(Outer,
    (Method, method, Method::rk4, "", any, "integration method"),
    (bool, verbose, false, "", any, "print progress"),
    (int, steps, 10, "-", at_least(1), "steps per tick"),
    (double, tick, 1e-3, "s", positive, "period"),
    (std::optional<double>, limit, {}, "s", any, "optional time limit"),
    (Inner, spring, {}, "", any, "the spring"),
    (monopod::contact::CompliantParams, ground, {}, "", any, "ground"))
};
}  // namespace demo

static std::string message_of(auto&& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "(no exception)";
}

TEST_CASE("the declared struct is a plain aggregate with its defaults") {
  static_assert(std::is_aggregate_v<demo::Outer>);
  static_assert(std::is_trivially_copyable_v<demo::Inner>);
  const demo::Outer o;
  CHECK(o.method == demo::Method::rk4);
  CHECK(o.steps == 10);
  CHECK(o.spring.K == 2000.0);
  CHECK(o.ground.Kn == 8.5e6);
  const auto l = params::leaves(o);
  REQUIRE(l.size() == 5 + 3 + 5);
  CHECK(l[0].path == "method");
  CHECK(l[0].value == "rk4");
  CHECK(l[0].bound == "one of euler, rk4");
  CHECK(l[2].bound == ">= 1");
  CHECK(l[4].value == "null");
  CHECK(l[5].path == "spring.K");
  CHECK(l[5].unit == "N/m");
  CHECK(l[5].description == "stiffness");
  CHECK(l[5].bound == "> 0");
}

TEST_CASE("set and get by dotted path and by unique leaf name, typed per field") {
  demo::Outer o;
  CHECK(params::set(o, "spring.K", "2500") == "spring.K");
  CHECK(o.spring.K == 2500.0);
  CHECK(params::set(o, "K", "3000") == "spring.K");  // unique leaf name
  CHECK(params::get(o, "spring.K") == "3000");
  CHECK(params::set(o, "Kn", "1e6") == "ground.Kn");
  CHECK(o.ground.Kn == 1e6);
  params::set(o, "method", "euler");
  CHECK(o.method == demo::Method::euler);
  CHECK(params::get(o, "method") == "euler");
  params::set(o, "verbose", "true");
  CHECK(o.verbose);
  params::set(o, "steps", "4");
  CHECK(o.steps == 4);
  params::set(o, "limit", "2.5");
  REQUIRE(o.limit);
  CHECK(*o.limit == 2.5);
}

TEST_CASE("bad names and bad values: one line naming the word and what is accepted") {
  demo::Outer o;
  CHECK(message_of([&] { params::set(o, "kk", "1"); }) ==
        "unknown parameter 'kk', accepted: method, verbose, steps, tick, limit, spring.K, spring.len, spring.c, "
        "ground.Kn, ground.Dn, ground.Kt, ground.Dt, ground.mu");
  CHECK(message_of([&] { params::set(o, "K", "2x"); }) == "malformed value '2x' for K, should be a finite number");
  CHECK(message_of([&] { params::set(o, "verbose", "1"); }) ==
        "malformed value '1' for verbose, should be true or false");
  CHECK(message_of([&] { params::set(o, "method", "rk45"); }) ==
        "malformed value 'rk45' for method, should be one of euler, rk4");
  CHECK(message_of([&] { params::set(o, "steps", "2.5"); }) == "malformed value '2.5' for steps, should be an integer");
  CHECK(o.steps == 10);  // unchanged after a rejected value
}

TEST_CASE("validate: one formatter, the name as the user wrote it, cross-field hooks") {
  demo::Outer o;
  CHECK_NOTHROW(params::validate(o));
  o.spring.K = -1;
  CHECK(message_of([&] { params::validate(o); }) == "spring.K = -1 (N/m), should be > 0");
  params::Spelling spelling;
  spelling.add(params::set(o, "K", "-1"), "K");
  CHECK(message_of([&] { params::validate(o, &spelling); }) == "K = -1 (N/m), should be > 0");
  o.spring.K = 1.0;
  o.steps = 0;
  CHECK(message_of([&] { params::validate(o); }) == "steps = 0, should be >= 1");
  o.steps = 1;
  o.spring.c = 0.4;
  CHECK(message_of([&] { params::validate(o); }) == "spring.c = 0.4 (m), should be <= spring.len = 0.3");
  o.spring.c = 0.1;
  o.tick = std::numeric_limits<double>::infinity();
  CHECK(message_of([&] { params::validate(o); }) == "tick = inf (s), should be > 0");

  auto robot = monopod::robots::presets::icra2021();
  robot.c2 = 0.4;
  CHECK(message_of([&] { robot.validate(); }) == "c2 = 0.4 (m), should be in [0, l2 = 0.3]");
}

TEST_CASE("TOML: every value written, with unit and description; read back exactly") {
  demo::Outer o;
  o.method = demo::Method::euler;
  o.verbose = true;
  o.steps = 7;
  o.tick = 1.0 / 3.0;
  o.spring.K = 2000.0;
  o.ground.mu = 0.6;
  const std::string text = params::to_toml(o, "demo");
  CHECK(text.find("# demo\n") == 0);
  CHECK(text.find("method = \"euler\"  # integration method (euler | rk4)\n") != std::string::npos);
  CHECK(text.find("K = 2000.0  # N/m: stiffness\n") != std::string::npos);
  CHECK(text.find("\n[spring]  # the spring\n") != std::string::npos);
  CHECK(text.find("\n[ground]  # ground\n") != std::string::npos);
  demo::Outer back;
  params::from_toml(back, text, "a.toml");
  CHECK(back.method == demo::Method::euler);
  CHECK(back.verbose);
  CHECK(back.steps == 7);
  CHECK(back.tick == o.tick);  // shortest round-trip text: bit-exact
  CHECK(back.ground.mu == 0.6);
  CHECK(params::to_toml(back, "demo") == text);
}

TEST_CASE("TOML errors: one line with the file and line number") {
  demo::Outer o;
  const std::string bad_syntax = "steps = 3\n[spring]\nK = 2x00\n";
  const std::string m1 = message_of([&] { params::from_toml(o, bad_syntax, "a.toml"); });
  CHECK(m1.rfind("a.toml:3: ", 0) == 0);
  CHECK(m1.find('\n') == std::string::npos);
  const std::string wrong_type = "steps = 3\nverbose = 1\n";
  CHECK(message_of([&] { params::from_toml(o, wrong_type, "b.toml"); }) ==
        "b.toml:2: verbose = 1, should be true or false");
  const std::string unknown = "\n\n[spring]\nKK = 1.0\n";
  const std::string m3 = message_of([&] { params::from_toml(o, unknown, "c.toml"); });
  CHECK(m3.rfind("c.toml:4: unknown parameter 'spring.KK', accepted: method,", 0) == 0);
}

TEST_CASE("JSON: nested objects, null for an absent optional, flat leaf names accepted") {
  demo::Outer o;
  o.spring.len = 0.25;
  const auto j = params::to_json(o);
  CHECK(j["method"] == "rk4");
  CHECK(j["limit"].is_null());
  CHECK(j["spring"]["len"] == 0.25);
  CHECK(j["steps"] == 10);
  demo::Outer back;
  params::from_json(back, nlohmann::json::parse(j.dump()));
  CHECK(params::to_json(back) == j);
  back.limit = 1.0;
  params::from_json(back, nlohmann::json::parse(R"({"limit": null})"));
  CHECK_FALSE(back.limit);
  demo::Outer flat;
  params::from_json(flat, nlohmann::json::parse(R"({"K": 1500, "method": "euler", "verbose": true})"));
  CHECK(flat.spring.K == 1500.0);
  CHECK(flat.method == demo::Method::euler);
  CHECK(flat.verbose);
  CHECK(message_of([&] { params::from_json(flat, nlohmann::json::parse(R"({"steps": "many"})"), "x.json"); }) ==
        "x.json: steps = \"many\", should be an integer");
}

namespace {
struct WithCount {
  using count = std::optional<long>;
  MONOPOD_PARAMS(WithCount,
    (count, cells, {}, "-", any, "a count (null: not counted)"),
    (std::optional<double>, time, {}, "s", any, "a time"))
};
}  // namespace

TEST_CASE("std::optional<integer>: a count is written and read as an integer or null, never as a float") {
  WithCount w;
  w.cells = 114;
  w.time = 2.0;
  const auto j = params::to_json(w);
  CHECK(j["cells"].is_number_integer());
  CHECK(j.dump() == R"({"cells":114,"time":2.0})");
  CHECK(params::get(w, "cells") == "114");
  WithCount back;
  params::from_json(back, nlohmann::json::parse(j.dump()));
  REQUIRE(back.cells);
  CHECK(*back.cells == 114);
  params::set(back, "cells", "7");
  CHECK(*back.cells == 7);
  CHECK(message_of([&] { params::set(back, "cells", "2.5"); }) == "malformed value '2.5' for cells, should be an integer");
  CHECK(message_of([&] { params::from_json(back, nlohmann::json::parse(R"({"cells": 2.5})"), "x.json"); }) ==
        "x.json: cells = 2.5, should be an integer");
  params::from_json(back, nlohmann::json::parse(R"({"cells": null})"));
  CHECK_FALSE(back.cells);
  CHECK(params::get(back, "cells") == "null");
  const std::string toml = params::to_toml(w);
  CHECK(toml.find("cells = 114 ") != std::string::npos);
  WithCount from_toml;
  params::apply_entries(from_toml, params::read_toml(toml, "t.toml"));
  REQUIRE(from_toml.cells);
  CHECK(*from_toml.cells == 114);
}

namespace {
struct WithList {
  MONOPOD_PARAMS(WithList,
    (params::NumberList, fractions, (params::NumberList{0.25, 0.75}), "-", in(0.0, 1.0), "fractions, cycled"))
};
}  // namespace

TEST_CASE("NumberList: text, bounds per entry, JSON and TOML arrays, clear refusals") {
  WithList w;
  CHECK(params::get(w, "fractions") == "0.25,0.75");
  params::set(w, "fractions", "0.3,0.7,0.45,0.6");
  REQUIRE(w.fractions.count == 4);
  CHECK(w.fractions[2] == 0.45);
  params::set(w, "fractions", "[0.1, 0.9]");
  CHECK(w.fractions == (params::NumberList{0.1, 0.9}));
  CHECK_THROWS_WITH_AS(params::set(w, "fractions", "0.3,,0.7"),
                       "malformed value '0.3,,0.7' for fractions, should be a comma-separated list of 1 to 8 finite numbers",
                       std::invalid_argument);
  CHECK_THROWS_AS(params::set(w, "fractions", "1,2,3,4,5,6,7,8,9"), std::invalid_argument);
  CHECK_THROWS_AS(params::set(w, "fractions", "nan"), std::invalid_argument);
  params::set(w, "fractions", "0.5,1.5");
  CHECK_THROWS_WITH_AS(params::validate(w), "fractions = 0.5,1.5, should be a list of entries each in [0, 1]",
                       std::invalid_argument);
  params::set(w, "fractions", "0.2,0.4");
  const auto j = params::to_json(w);
  CHECK(j["fractions"].dump() == "[0.2,0.4]");
  WithList back;
  params::from_json(back, nlohmann::json::parse(j.dump()));
  CHECK(back.fractions == w.fractions);
  WithList from_toml;
  params::apply_entries(from_toml, params::read_toml(params::to_toml(w), "t.toml"));
  CHECK(from_toml.fractions == w.fractions);
}
