// gcstream potential: the host galaxy evaluated at given points, so users can check a
// model against their other tools, and its rotation curve.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

#include "cli/commands.h"
#include "cli/json_output.h"
#include "potential/factory.h"
#include "potential/galpot.h"

namespace gcstream::cli {
namespace {

struct PotentialOptions {
  std::string model;  // GalPot file; empty: built-in DB98 model 1
  std::string points;
  std::string json;
  std::vector<double> rotation_curve{1, 2, 4, 8, 12, 20, 50, 60, 100};
  int l_max = 80;
};

std::vector<std::pair<double, double>> read_points(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the points file");
  std::vector<std::pair<double, double>> pts;
  std::string line;
  int number = 0;
  while (std::getline(in, line)) {
    ++number;
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.erase(hash);
    std::istringstream ls(line);
    double R, z;
    std::string extra;
    if (line.find_first_not_of(" \t\r,") == std::string::npos) continue;
    for (auto& c : line)
      if (c == ',') c = ' ';
    ls.str(line);
    if (!(ls >> R >> z) || (ls >> extra))
      throw std::runtime_error(path + ":" + std::to_string(number) + ": expected two numbers 'R z' (kpc)");
    if (!std::isfinite(R) || !std::isfinite(z) || R < 0)
      throw std::runtime_error(path + ":" + std::to_string(number) + ": R must be >= 0 and both finite");
    pts.emplace_back(R, z);
  }
  if (pts.empty()) throw std::runtime_error(path + ": no points");
  return pts;
}

int run_potential(const PotentialOptions& o) {
  auto spec = potential::HostGalaxySpec::from_model_option(o.model);
  spec.grid.l_max = o.l_max;
  const auto& grid = spec.grid;
  const auto t0 = std::chrono::steady_clock::now();
  const auto host = potential::make_host_galaxy(spec);
  const double setup = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const potential::Potential& pot = *host;
  const auto* galpot = dynamic_cast<const potential::GalPot*>(host.get());  // disks and spheroids to report
  std::FILE* out = table_stream(o.json);
  if (galpot)
    std::fprintf(out, "model: %s (%zu disks, %zu spheroids); multipole l_max = %d, %zu radial nodes %g-%g kpc; set up in %.2f s\n",
                 spec.label().c_str(), galpot->params().disks.size(), galpot->params().spheroids.size(), grid.l_max,
                 grid.n_radial, grid.r_min, grid.r_max, setup);
  else
    std::fprintf(out, "model: %s (%s); set up in %.2f s\n", spec.label().c_str(), pot.name().c_str(), setup);
  nlohmann::json records = nlohmann::json::array();
  auto row = [&](double R, double z) {
    Vec3 a;
    const double phi = pot.eval({R, 0, z}, &a);
    const double vc = z == 0 ? pot.circular_speed(R) : std::sqrt(std::max(0.0, -R * a.x));
    std::fprintf(out, "%10.4f %10.4f %16.8e %14.6e %14.6e %10.3f %14.6e\n", R, z, phi, a.x, a.z, vc,
                 pot.density({R, 0, z}));
    records.push_back({{"R", R}, {"z", z}, {"Phi", phi}, {"aR", a.x}, {"az", a.z}, {"v_c", vc},
                       {"density", pot.density({R, 0, z})}});
  };
  std::fprintf(out, "%10s %10s %16s %14s %14s %10s %14s\n", "R [kpc]", "z [kpc]", "Phi [(km/s)^2]", "aR", "az",
               "v_c [km/s]", "rho [Msun/kpc3]");
  if (!o.points.empty()) {
    for (const auto& [R, z] : read_points(o.points)) row(R, z);
    write_json(o.json, records);
    return 0;
  }
  for (double R : o.rotation_curve) row(R, 0.0);
  nlohmann::json doc{{"model", spec.label()}, {"l_max", grid.l_max}, {"rotation_curve", records}};
  if (galpot) {
    const double sigma = galpot->surface_density(8.0, 1.1);
    std::fprintf(out, "surface density within |z| < 1.1 kpc at R = 8 kpc: %.2f Msun/pc^2\n", sigma * 1e-6);
    doc["surface_density_1.1kpc_at_8kpc_msun_pc2"] = sigma * 1e-6;
  }
  write_json(o.json, doc);
  return 0;
}

}  // namespace

Action add_potential_command(CLI::App& app) {
  auto o = std::make_shared<PotentialOptions>();
  auto* sub = app.add_subcommand("potential", "Evaluate the host galaxy: Phi, a_R, a_z, v_c at points, or its rotation curve");
  sub->add_option("--model", o->model, "GalPot parameter file (default: built-in DB98 model 1)")->check(CLI::ExistingFile);
  sub->add_option("--points", o->points, "Text file of 'R z' pairs in kpc, one per line")->check(CLI::ExistingFile);
  sub->add_option("--rotation-curve", o->rotation_curve, "Radii of the rotation curve when no --points (kpc)")
      ->delimiter(',')
      ->check(CLI::PositiveNumber);
  sub->add_option("--l-max", o->l_max, "Multipole order of the residual expansion (even)")->check(CLI::Range(0, 400));
  sub->add_option("--json", o->json, "Also write the values as JSON to FILE ('-' for stdout)");
  return [o] { return run_potential(*o); };
}

}  // namespace gcstream::cli
