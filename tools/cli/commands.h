#pragma once
#include <CLI/CLI.hpp>

namespace gcstream::cli {

// Each subcommand registers its options on the app and returns the action to run
// once parsing succeeded.
using Action = std::function<int()>;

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
