#pragma once
#include <functional>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/json_output.h"

namespace gcstream::cli {

// Each subcommand registers its options on the app and returns the action to run
// once parsing succeeded.
using Action = std::function<int()>;

// A subcommand and the options struct its flags parse into, shared with its action:
//   const auto [sub, o] = add_subcommand<Options>(app, "name", "description");
//   sub->add_option("--x", o->x, ...);
//   return reporting(o, &Options::json, run_name);
template <class Options>
struct Subcommand {
  CLI::App* app;
  std::shared_ptr<Options> options;
};

template <class Options>
Subcommand<Options> add_subcommand(CLI::App& app, const std::string& name, const std::string& description) {
  return {app.add_subcommand(name, description), std::make_shared<Options>()};
}

// The action of a reporting subcommand: run(*options) prints its table and returns its
// records, which go to the --json file held in options->*json (nowhere without one).
template <class Options, class Run>
Action reporting(std::shared_ptr<Options> options, std::string Options::*json, Run run) {
  return [options, json, run] {
    write_json((*options).*json, run(*options));
    return 0;
  };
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
Action add_suite_command(CLI::App& app);

}  // namespace gcstream::cli
