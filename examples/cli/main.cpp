// monopod: command-line entry point. `monopod --help` lists the subcommands.
#include <cstdio>
#include <exception>

#include "commands.hpp"

int main(int argc, char** argv) {
  CLI::App app{"monopod: balance and hopping controllers for springy-leg robots, as compile-time block diagrams"};
  app.require_subcommand(1);
  monopod::cli::add_list(app);
  monopod::cli::add_run(app);
  monopod::cli::add_inspect(app);
  monopod::cli::add_balance_point(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line: what was wrong and what is accepted.
    std::fprintf(stderr, "monopod: %s\n", e.what());
    return e.get_exit_code() == 0 ? 2 : e.get_exit_code();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "monopod: %s\n", e.what());
    return 2;
  }
  return 0;
}
