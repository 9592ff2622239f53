#pragma once
#include <functional>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

namespace gcstream::cli {

// Each subcommand registers its options on the app and returns the action to run
// once parsing succeeded.
using Action = std::function<int()>;

// A subcommand and the options struct its flags parse into, shared with its action.
template <class Options>
struct Subcommand {
  CLI::App* app;
  std::shared_ptr<Options> options;
  // The action that calls run(options) once parsing succeeded.
  template <class Run>
  Action action(Run run) const {
    return [o = options, run] { return run(*o); };
  }
};

template <class Options>
Subcommand<Options> add_subcommand(CLI::App& app, const std::string& name, const std::string& description) {
  return {app.add_subcommand(name, description), std::make_shared<Options>()};
}

// --json FILE: "Also write <what> as JSON to FILE ('-' for stdout)", the option every
// reporting subcommand has (cli/json_output.h writes it).
CLI::Option* add_json_option(CLI::App* sub, std::string& path, const std::string& what);

Action add_devices_command(CLI::App& app);
Action add_bench_command(CLI::App& app);
Action add_run_command(CLI::App& app);
Action add_potential_command(CLI::App& app);
Action add_ic_command(CLI::App& app);
Action add_table1_command(CLI::App& app);
Action add_analyze_command(CLI::App& app);
Action add_plot_command(CLI::App& app);
Action add_convert_command(CLI::App& app);
Action add_population_command(CLI::App& app);
Action add_classify_command(CLI::App& app);

}  // namespace gcstream::cli
