// gcstream: N-body simulations of globular-cluster streams in dark-matter subhalos.
// One program, one subcommand per task; errors are one line on stderr and exit 1 (73 when
// another writer holds the directory: io/directory_lock.h).
#include <cstdio>
#include <exception>
#include <map>

#include "cli/commands.h"
#include "gcstream_version.h"
#include "io/directory_lock.h"

int main(int argc, char** argv) {
  CLI::App app{"gcstream: GPU N-body engine for globular-cluster streams in dark-matter subhalos"};
  app.set_version_flag("--version", GCSTREAM_VERSION);
  app.require_subcommand(1);
  std::map<CLI::App*, gcstream::cli::Action> actions;
  using namespace gcstream::cli;
#define GCSTREAM_COMMAND_ENTRY(name) add_##name##_command,
  for (auto add : {GCSTREAM_COMMANDS(GCSTREAM_COMMAND_ENTRY)}) {
#undef GCSTREAM_COMMAND_ENTRY
    const std::size_t before = app.get_subcommands({}).size();
    Action action = add(app);
    actions[app.get_subcommands({})[before]] = action;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  try {
    for (auto* sub : app.get_subcommands())
      if (auto it = actions.find(sub); it != actions.end()) return it->second();
    return 0;
  } catch (const gcstream::io::DirectoryLocked& e) {
    std::fprintf(stderr, "gcstream: refused: %s\n", e.what());
    return gcstream::io::kExitLocked;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "gcstream: error: %s\n", e.what());
    return 1;
  }
}
