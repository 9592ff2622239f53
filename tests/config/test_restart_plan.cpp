// What a restart says about its parameters (config/restart_settings.h): a key the
// checkpoint's parameters lack (written by a gcstream that did not know it yet) takes its
// default, and the restart names it instead of changing the run silently.
#include <catch2/catch.hpp>

#include <string>

#include "config/restart_settings.h"
#include "config/run_config.h"

using namespace gcstream::config;
using Catch::Matchers::Contains;

namespace {

std::string without_line(std::string yaml, const std::string& key) {
  const auto at = yaml.find("  " + key + ":");
  REQUIRE(at != std::string::npos);
  yaml.erase(at, yaml.find('\n', at) + 1 - at);
  return yaml;
}

bool names(const RestartPlan& plan, const std::string& text) {
  for (const auto& c : plan.changes)
    if (c.find(text) != std::string::npos) return true;
  return false;
}

}  // namespace

TEST_CASE("a restart names each key the checkpoint's parameters lack, at its default, and nothing for a full set",
          "[config]") {
  const std::string full = RunConfig::quick_demo().to_yaml(true);
  const RunConfig now = RunConfig::from_yaml(full, "now");
  CHECK(plan_restart(RunConfig::from_yaml(full, "checkpoint"), now, 0).changes.empty());

  const RestartPlan plan =
      plan_restart(RunConfig::from_yaml(without_line(full, "fmm_refit_max_fraction"), "checkpoint"), now, 0);
  REQUIRE(plan.changes.size() == 1);
  CHECK_THAT(plan.changes[0], Contains("Gravity:fmm_refit_max_fraction 0.125 (its default") &&
                                  Contains("lack it"));
  CHECK_FALSE(plan.relevel);

  // Asked for a value of its own on the restart: one line, the change from the default.
  RunConfig asked = now;
  asked.apply_override("Gravity:fmm_refit_max_fraction=0.05");
  const RestartPlan changed =
      plan_restart(RunConfig::from_yaml(without_line(full, "fmm_refit_max_fraction"), "checkpoint"), asked, 0);
  REQUIRE(changed.changes.size() == 1);
  CHECK(changed.changes[0] == "Gravity:fmm_refit_max_fraction 0.125 -> 0.05");
  CHECK(names(changed, "fmm_refit_max_fraction"));
}
