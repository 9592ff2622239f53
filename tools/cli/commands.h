#pragma once
#include <functional>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "cli/json_output.h"

namespace gcstream::io {
enum class SnapshotUnits;  // io/snapshot.h
}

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

// --units gadget|msun: what a snapshot file without unit attributes is in (it is refused
// otherwise); io::read_snapshot's `declared`. Every subcommand that reads a snapshot file
// the user names has it.
CLI::Option* add_units_option(CLI::App* sub, io::SnapshotUnits& units);

// The subcommands, in the order `gcstream --help` lists them; add_NAME_command registers
// NAME. This one list declares them here and registers them in gcstream.cpp, so a new
// subcommand is added in one place.
#define GCSTREAM_COMMANDS(X) \
  X(devices) X(bench) X(run) X(potential) X(ic) X(table1) X(analyze) X(plot) X(convert) X(population) X(classify) X(suite)

#define GCSTREAM_DECLARE_COMMAND(name) Action add_##name##_command(CLI::App& app);
GCSTREAM_COMMANDS(GCSTREAM_DECLARE_COMMAND)
#undef GCSTREAM_DECLARE_COMMAND

}  // namespace gcstream::cli
