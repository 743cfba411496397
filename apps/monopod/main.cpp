// monopod: command-line entry point. `monopod --help` lists the subcommands.
#include <cstdio>
#include <exception>
#include <string>
#include <string_view>

#include <monopod/params.hpp>

#include "assignments.hpp"
#include "commands.hpp"

namespace {
using monopod::cli::one_line;
// Names of the options a (sub)command accepts, for "unknown option" messages.
std::string accepted_options(const CLI::App& cmd) {
  std::string names;
  for (const CLI::Option* opt : cmd.get_options()) {
    const std::string name = opt->get_name(false, true);
    names += (names.empty() ? "" : ", ") + name;
  }
  return names;
}
std::string accepted_subcommands(const CLI::App& app) {
  std::string names;
  for (const CLI::App* sub : app.get_subcommands({})) names += (names.empty() ? "" : ", ") + sub->get_name();
  return names;
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"monopod: balance and hopping controllers for springy-leg robots, as compile-time block diagrams"};
  app.require_subcommand(1);
  monopod::cli::add_list(app);
  monopod::cli::add_run(app);
  monopod::cli::add_inspect(app);
  monopod::cli::add_balance_point(app);
  monopod::cli::add_sweep(app);
  monopod::cli::add_blocks(app);
  bool known = argc < 2 || argv[1][0] == '-';
  for (const CLI::App* sub : app.get_subcommands({})) known = known || sub->get_name() == argv[1];
  if (!known) {
    std::fprintf(stderr, "monopod: unknown command %s, accepted: %s\n", monopod::params::user_text(argv[1]).c_str(),
                 accepted_subcommands(app).c_str());
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();  // a scenario failed and has said why
  } catch (const CLI::ExtrasError& e) {
    const auto parsed = app.get_subcommands();
    const CLI::App& where = parsed.empty() ? app : *parsed.front();
    std::fprintf(stderr, "monopod: %s; %s accepts: %s\n", one_line(e.what()).c_str(), parsed.empty() ? "monopod" : where.get_name().c_str(),
                 accepted_options(where).c_str());
    return 2;
  } catch (const CLI::ParseError& e) {
    std::fprintf(stderr, "monopod: %s\n", one_line(e.what()).c_str());
    return 2;
  } catch (const std::invalid_argument& e) {  // bad input: every refusal is this type
    std::fprintf(stderr, "monopod: %s\n", one_line(e.what()).c_str());
    return 2;
  } catch (const std::exception& e) {  // valid input, and the work failed (a full disk): exit 1
    std::fprintf(stderr, "monopod: %s\n", one_line(e.what()).c_str());
    return 1;
  }
  return 0;
}
