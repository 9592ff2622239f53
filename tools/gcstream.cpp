// gcstream: N-body simulations of globular-cluster streams in dark-matter subhalos.
// One program, one subcommand per task; errors are one line on stderr and exit 1 (2 for a
// bad option or value, 73 when another writer holds the directory: io/directory_lock.h).
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <map>
#include <regex>
#include <string>

#include "cli/commands.h"
#include "gcstream_version.h"
#include "io/directory_lock.h"

namespace {

// Exit status of a usage error (a bad option or value), as getopt-style tools use.
constexpr int kExitUsage = 2;

// CLI11's range message ("--jobs: Value 0 not in range 0.000000 to 1797...") in words:
// the option, the value and what it takes; other messages as they are.
std::string usage_message(const std::string& what) {
  static const std::regex range(R"(^(\S+): Value (.*) not in range (\S+) to (\S+)$)");
  std::smatch m;
  if (!std::regex_match(what, m, range)) return what;
  const std::string option = m[1], value = m[2];
  char* end = nullptr;
  const double x = std::strtod(value.c_str(), &end);
  if (value.empty() || *end != '\0') return option + ": '" + value + "' is not a number";
  const double lo = std::atof(m[3].str().c_str()), hi = std::atof(m[4].str().c_str());
  char buf[160];
  if (hi > 1e300 && lo == 0)  // PositiveNumber and NonNegativeNumber print their minimum as 0.000000
    std::snprintf(buf, sizeof buf, "%s: %s is out of range: it takes a number %s", option.c_str(), value.c_str(),
                  x == 0 ? "above 0" : "that is not negative");
  else if (hi > 1e300)
    std::snprintf(buf, sizeof buf, "%s: %s is out of range: it takes a number >= %g", option.c_str(), value.c_str(), lo);
  else
    std::snprintf(buf, sizeof buf, "%s: %s is out of range: it takes a number from %g to %g", option.c_str(),
                  value.c_str(), lo, hi);
  return buf;
}

// The subcommands on the command line ("suite run"), for the --help hint.
std::string command_path(const CLI::App& app) {
  std::string path;
  for (const CLI::App* a = &app; a;) {
    const auto subs = a->get_subcommands();
    a = subs.empty() ? nullptr : subs.front();
    if (a) path += " " + a->get_name();
  }
  return path;
}

}  // namespace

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
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line, as every other error: what is wrong and where to look.
    std::fprintf(stderr, "gcstream: usage error: %s (gcstream%s --help)\n", usage_message(e.what()).c_str(),
                 command_path(app).c_str());
    return kExitUsage;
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
