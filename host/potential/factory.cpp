#include "potential/factory.h"

#include <stdexcept>

#include "potential/galpot.h"

namespace gcstream::potential {
namespace {

// A value as a snapshot stores it; older files kept YAML's quotes around strings.
std::string unquoted(const std::string& v) {
  if (v.size() >= 2 && (v.front() == '"' || v.front() == '\'') && v.back() == v.front()) return v.substr(1, v.size() - 2);
  return v;
}

}  // namespace

HostGalaxySpec HostGalaxySpec::from_config(const config::RunConfig& cfg) {
  HostGalaxySpec s;
  s.model = cfg.string("HostGalaxy", "model");
  s.galpot_file = cfg.string("HostGalaxy", "galpot_file");
  return s;
}

HostGalaxySpec HostGalaxySpec::from_parameters(const std::vector<std::pair<std::string, std::string>>& parameters) {
  HostGalaxySpec s;
  for (const auto& [key, value] : parameters) {
    if (key == "HostGalaxy:model") s.model = unquoted(value);
    if (key == "HostGalaxy:galpot_file") s.galpot_file = unquoted(value);
  }
  return s;
}

HostGalaxySpec HostGalaxySpec::from_model_option(const std::string& galpot_file) {
  HostGalaxySpec s;
  if (!galpot_file.empty()) s.model = "galpot", s.galpot_file = galpot_file;
  return s;
}

std::string HostGalaxySpec::label() const {
  if (model == "DB98") return db98_model1().source;
  if (model == "galpot") return galpot_file;
  return model;
}

bool HostGalaxySpec::operator==(const HostGalaxySpec& o) const {
  const auto& a = grid;
  const auto& b = o.grid;
  return model == o.model && galpot_file == o.galpot_file && a.n_radial == b.n_radial && a.r_min == b.r_min &&
         a.r_max == b.r_max && a.l_max == b.l_max && a.angular_points == b.angular_points &&
         a.radial_points == b.radial_points;
}

PotentialPtr make_host_galaxy(const HostGalaxySpec& spec) {
  if (spec.model == "none") return nullptr;
  if (spec.model == "DB98") return std::make_shared<GalPot>(db98_model1(), spec.grid);
  if (spec.model == "galpot") {
    if (spec.galpot_file.empty())
      throw std::invalid_argument("HostGalaxy:model = galpot needs HostGalaxy:galpot_file (a GalPot parameter file)");
    return std::make_shared<GalPot>(read_galpot_file(spec.galpot_file), spec.grid);
  }
  throw std::invalid_argument("unknown host galaxy model '" + spec.model + "' (expected DB98, galpot or none)");
}

PotentialPtr make_host_galaxy(const config::RunConfig& cfg) { return make_host_galaxy(HostGalaxySpec::from_config(cfg)); }

}  // namespace gcstream::potential
