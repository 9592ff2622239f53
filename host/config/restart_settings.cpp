#include "config/restart_settings.h"

#include <cmath>

namespace gcstream::config {
namespace {

std::string text_of(const std::vector<std::pair<std::string, std::string>>& flat, const std::string& name) {
  for (const auto& [k, v] : flat)
    if (k == name) return v;
  return "";
}

}  // namespace

RestartPlan plan_restart(const RunConfig& saved, const RunConfig& now, std::int64_t checkpoint_step) {
  RestartPlan plan;
  const auto before = saved.flat(), after = now.flat();
  for (const auto& [name, value] : after) {
    const std::string old = text_of(before, name);
    const auto colon = name.find(':');
    const std::string section = name.substr(0, colon), key = name.substr(colon + 1);
    // A checkpoint's parameters hold every key its gcstream knew; one it lacks came later
    // and reads its default, which the run never ran with knowingly: say so.
    if (old == value) {
      if (!saved.is_set_by_user(section, key))
        plan.changes.push_back(name + " " + value + " (its default: the checkpoint's parameters, from an older gcstream, lack it)");
      continue;
    }
    const ParamSpec* spec = find_parameter(section, key);
    const OnRestart rule = spec ? spec->on_restart : OnRestart::fixed;
    if (rule == OnRestart::relevel) plan.relevel = true;
    else if (rule != OnRestart::free)
      throw ConfigError(name + " cannot change on a restart (" + old + " in the checkpoint, " + value +
                        " asked): it describes the simulated system or the run directory; start a new run instead");
    plan.changes.push_back(name + " " + old + " -> " + value);
  }
  const double dt_old = saved.real("Integration", "dt_max"), dt_new = now.real("Integration", "dt_max");
  const double t_myr = static_cast<double>(checkpoint_step) * dt_old;
  const double steps = t_myr / dt_new;
  plan.step = std::llround(steps);
  if (std::fabs(steps - static_cast<double>(plan.step)) > 1e-9 * std::max(1.0, steps))
    throw ConfigError("Integration:dt_max = " + now.text("Integration", "dt_max") + " Myr does not divide the checkpoint's time " +
                      std::to_string(t_myr) + " Myr; choose a dt_max that does");
  if (now.real("Integration", "t_end") * 1e3 < t_myr * (1 - 1e-12))
    throw ConfigError("Integration:t_end = " + now.text("Integration", "t_end") + " Gyr is before the checkpoint's time " +
                      std::to_string(t_myr / 1e3) + " Gyr");
  return plan;
}

}  // namespace gcstream::config
