#include "cli/commands.h"

#include "io/snapshot.h"

namespace gcstream::cli {

CLI::Option* add_json_option(CLI::App* sub, std::string& path, const std::string& what) {
  return sub->add_option("--json", path, "Also write " + what + " as JSON to FILE ('-' for stdout)");
}

CLI::Option* add_units_option(CLI::App* sub, io::SnapshotUnits& units) {
  const std::string help =
      "Units of a snapshot file that has no unit attributes (no Units group, no UnitLength_in_cm, UnitMass_in_g, "
      "UnitVelocity_in_cm_per_s in Parameters or Header), which is refused without this: gadget = GADGET's classic "
      "units, Masses and Header/MassTable in 1e10 Msun, Coordinates and Softening in kpc, Velocities in km/s, "
      "Header/Time in kpc/(km/s) = 0.977792 Gyr; msun = the same with masses in Msun (gcstream's internal units). "
      "A file that states only some units takes the others from here; one whose own units disagree with these "
      "(beyond 1 %) is refused";
  auto set = [&units](const std::string& name) {
    units = name == "gadget" ? io::SnapshotUnits::gadget : io::SnapshotUnits::msun;
  };
  return sub->add_option_function<std::string>("--units", set, help)->check(CLI::IsMember({"gadget", "msun"}));
}

}  // namespace gcstream::cli
