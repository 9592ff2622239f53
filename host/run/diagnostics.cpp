#include "run/diagnostics.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <future>
#include <iterator>
#include <numeric>
#include <stdexcept>

#include "analysis/centre.h"
#include "analysis/energy.h"
#include "analysis/remnant.h"
#include "gravity/force_solver_choice.h"
#include "io/atomic_file.h"
#include "units.h"

namespace gcstream::run {
namespace {

// The particles of component c, into `p` (kept by the caller between rows: fresh
// buffers of a million particles cost page faults every row).
void select(const io::Snapshot& s, io::Component c, Particles& p) {
  p.pos.clear(), p.vel.clear(), p.mass.clear(), p.softening.clear();
  for (std::size_t i = 0; i < s.particles.size(); ++i)
    if (s.components[i] == c) p.push_back(s.particles.pos[i], s.particles.vel[i], s.particles.mass[i], s.particles.softening[i]);
}

// The innermost 5% of the particles (at least 32) a bound core's velocity comes from.
// The mean over all of them, or over the inner half, drifts away from the core's once
// tidal debris spreads along the orbit (debris all round a circular orbit averages to
// ~0), and then everything looks unbound.
constexpr double core_fraction = 0.05;

Vec3 core_velocity(const Particles& b, const Vec3& centre) {
  std::vector<std::pair<double, std::size_t>> by_r;
  by_r.reserve(b.size());
  for (std::size_t k = 0; k < b.size(); ++k) by_r.emplace_back(norm(b.pos[k] - centre), k);
  const std::size_t core =
      std::min(by_r.size(), std::max<std::size_t>(32, static_cast<std::size_t>(std::ceil(core_fraction * b.size()))));
  std::nth_element(by_r.begin(), by_r.begin() + (core - 1), by_r.end());
  Vec3 v;
  double m = 0;
  for (std::size_t j = 0; j < core; ++j) v += b.mass[by_r[j].second] * b.vel[by_r[j].second], m += b.mass[by_r[j].second];
  return (1 / m) * v;
}

}  // namespace

Diagnostics::Diagnostics(std::shared_ptr<cl::Runtime> rt, double G, ForceSolverSettings solvers)
    : rt_(std::move(rt)), G_(G), unbinding_(std::move(solvers)) {
  unbinding_.kind = SolverKind::automatic;
  unbinding_.above_direct = SolverKind::tree;  // the bound masses of every earlier run
  // Each unbinding pass is a new particle set, with no previous accelerations.
  unbinding_.tree.opening = "geometric";
}

void Diagnostics::dump(io::Checkpoint& cp) const { cp.reals["Energy0"] = e0_; }

void Diagnostics::restore(const io::Checkpoint& cp) {
  e0_ = cp.real("Energy0");
  have_e0_ = true;
}

double Diagnostics::bound_fraction(const Particles& p, const Vec3& centre, int iterations) {
  // Iterative unbinding: the bound set's own potential, velocities relative to its
  // core's, particles with positive energy removed, until nothing changes.
  std::vector<std::uint32_t> bound;
  for (std::uint32_t i = 0; i < p.size(); ++i) bound.push_back(i);
  // The tree for the subhalo's ~1e5 particles, direct for a GC's 1e4.
  auto solver = make_force_solver(rt_, unbinding_, p.size());
  for (int it = 0; it < iterations && !bound.empty(); ++it) {
    Particles b;
    for (auto i : bound) b.push_back(p.pos[i], p.vel[i], p.mass[i], p.softening[i]);
    DeviceParticles dp(*rt_, b);
    cl::DeviceArray<cl_double4> acc(*rt_, b.size(), "unbinding potentials");
    solver->compute_potentials(dp, ActiveSet::everyone(*rt_, b.size()), centre, G_, acc);
    const auto phi = acc.read(*rt_);
    const Vec3 v0 = core_velocity(b, centre);
    std::vector<std::uint32_t> next;
    for (std::size_t k = 0; k < b.size(); ++k) {
      const Vec3 dv = b.vel[k] - v0;
      if (0.5 * dot(dv, dv) + phi[k].s[3] < 0) next.push_back(bound[k]);
    }
    const bool done = next.size() == bound.size();
    bound.swap(next);
    if (done) break;
  }
  return static_cast<double>(bound.size()) / static_cast<double>(p.size());
}

DiagnosticsRow Diagnostics::measure(const io::Snapshot& s, const std::vector<double>& phi_self,
                                    const std::vector<double>& phi_ext, bool with_subhalo_unbinding) {
  DiagnosticsRow row;
  row.time_gyr = s.time * units::time_unit_gyr;
  const auto k = analysis::kinematic_budget(s.particles);
  double w_self = 0, w_ext = 0;
  for (std::size_t i = 0; i < s.particles.size(); ++i) {
    w_self += 0.5 * s.particles.mass[i] * phi_self[i];
    if (!phi_ext.empty()) w_ext += s.particles.mass[i] * phi_ext[i];
  }
  row.energy = k.kinetic + w_self + w_ext;
  if (!have_e0_) e0_ = row.energy, have_e0_ = true;
  row.energy_drift = (row.energy - e0_) / std::fabs(e0_);

  select(s, io::Component::cluster, gc_);
  select(s, io::Component::dark_matter, dm_);
  const Particles& gc = gc_;
  const Particles& dm = dm_;
  // The GC's unbinding (on the device) runs beside the subhalo's centre and bound set
  // (host loops on one core), which would otherwise leave the second core idle; the
  // subhalo's tree unbinding, the device's again, waits for it. Same results either way.
  std::future<void> gc_part;
  if (gc.size() > 0)
    gc_part = std::async(std::launch::async, [&] {
      row.gc_centre = analysis::shrinking_sphere_centre(gc, 0.9, std::max<std::size_t>(50, gc.size() / 20));
      row.gc_bound_fraction = bound_fraction(gc, row.gc_centre, 8);
    });
  if (dm.size() > 0) {
    row.subhalo_centre = analysis::shrinking_sphere_centre(dm, 0.9, std::max<std::size_t>(100, dm.size() / 100));
    double m3 = 0;
    for (std::size_t i = 0; i < dm.size(); ++i)
      if (norm(dm.pos[i] - row.subhalo_centre) < 3.0) m3 += dm.mass[i];
    row.subhalo_mass_3kpc = m3;
    std::vector<std::size_t> all(dm.size());
    std::iota(all.begin(), all.end(), std::size_t{0});
    Vec3 v_bound;
    row.subhalo_bound_mass = 0;
    for (std::size_t i : analysis::bound_set(dm, all, row.subhalo_centre, v_bound, core_fraction))
      row.subhalo_bound_mass += dm.mass[i];
    if (gc_part.valid()) gc_part.get();
    if (with_subhalo_unbinding) {
      double m = 0;
      for (double x : dm.mass) m += x;
      row.subhalo_bound_mass_tree = bound_fraction(dm, row.subhalo_centre, 6) * m;
    }
    if (gc.size() > 0) row.r_com = norm(row.gc_centre - row.subhalo_centre);
  }
  if (gc_part.valid()) gc_part.get();
  return row;
}

void cut_diagnostics_after(const std::string& path, double t_gyr) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return;
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  std::string kept;
  bool header = true, cut = false;
  for (std::size_t b = 0; b < text.size();) {
    const std::size_t nl = text.find('\n', b);
    if (nl == std::string::npos) {
      cut = true;  // a row the kill cut short
      break;
    }
    const std::string line = text.substr(b, nl + 1 - b);
    b = nl + 1;
    if (header) {
      kept += line, header = false;
      continue;
    }
    char* end = nullptr;
    const double t = std::strtod(line.c_str(), &end);
    // Times are printed with 6 decimals: a row at the checkpoint's own time stays.
    if (end == line.c_str() || *end != ',' || t > t_gyr + 5e-7) {
      cut = true;
      continue;
    }
    kept += line;
  }
  if (cut) io::write_text_file(path, kept);
}

DiagnosticsCsv::DiagnosticsCsv(const std::string& path, bool append) {
  f_ = std::fopen(path.c_str(), append ? "a" : "w");
  if (!f_) throw std::runtime_error("cannot write the diagnostics file " + path);
  if (!append)
    std::fprintf(f_, "time_gyr,energy,energy_drift,gc_x,gc_y,gc_z,gc_bound_fraction,subhalo_x,subhalo_y,subhalo_z,"
                     "subhalo_mass_3kpc,subhalo_bound_mass,subhalo_bound_mass_tree,r_com_kpc,wall_seconds\n");
  std::fflush(f_);
}

DiagnosticsCsv::~DiagnosticsCsv() {
  if (f_) std::fclose(f_);
}

void DiagnosticsCsv::write(const DiagnosticsRow& r) {
  std::fprintf(f_, "%.6f,%.10g,%.4e,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6g,%.6g,%.6g,%.6f,%.2f\n", r.time_gyr, r.energy,
               r.energy_drift, r.gc_centre.x, r.gc_centre.y, r.gc_centre.z, r.gc_bound_fraction, r.subhalo_centre.x,
               r.subhalo_centre.y, r.subhalo_centre.z, r.subhalo_mass_3kpc, r.subhalo_bound_mass, r.subhalo_bound_mass_tree, r.r_com,
               r.wall_seconds);
  std::fflush(f_);
}

}  // namespace gcstream::run
