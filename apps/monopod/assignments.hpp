// NAME=VALUE assignments (--set) onto a reflected parameter set, and number parsing for
// the CLI's other options. Every error is one std::invalid_argument line naming the word.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <monopod/params.hpp>

namespace monopod::cli {

// Every message the CLI prints is one line, whatever the text it holds: the last step of each
// (text the user typed is quoted inside it by params::user_text, which escapes and cuts it).
std::string one_line(std::string_view message);

// Parses a finite double from the whole of `word`, or throws naming `what` and the word.
double parse_number(std::string_view word, std::string_view what);

// "a,b,c" -> exactly n finite numbers, or throws naming `option`, the count expected
// (`what` says why) and the count given.
std::vector<double> parse_list(std::string_view option, std::string_view text, std::size_t n, std::string_view what);

// Applies each "NAME=VALUE" to p (params::set: dotted path or unique leaf name, typed
// value) and records how the user wrote each name, for validation messages.
template <params::Reflected P>
void apply_assignments(P& p, const std::vector<std::string>& assignments, params::Spelling& spelling) {
  for (const auto& a : assignments) {
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0)
      throw std::invalid_argument("malformed --set " + params::user_text(a) + ", should be NAME=VALUE with NAME one of: " +
                                  params::accepted_names(p));
    const std::string name = a.substr(0, eq);
    spelling.add(params::set(p, name, std::string_view(a).substr(eq + 1)), name);
  }
}

}  // namespace monopod::cli
