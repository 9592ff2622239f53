#include "analysis/remnant.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numeric>
#include <unordered_map>

#include "analysis/centre.h"
#include "units.h"
#include "util/parallel_sort.h"

namespace gcstream::analysis {
namespace {

std::vector<std::size_t> of_component(const io::Snapshot& s, io::Component c) {
  std::vector<std::size_t> out;
  for (std::size_t i = 0; i < s.components.size(); ++i)
    if (s.components[i] == c) out.push_back(i);
  return out;
}

std::vector<std::size_t> within(const Particles& p, const std::vector<std::size_t>& index, const Vec3& c, double r) {
  std::vector<std::size_t> out;
  for (std::size_t i : index)
    if (norm(p.pos[i] - c) < r) out.push_back(i);
  return out;
}

double half_mass_radius(const Particles& p, const std::vector<std::size_t>& members, const Vec3& c) {
  Particles sub;
  for (std::size_t i : members) sub.push_back(p.pos[i], p.vel[i], p.mass[i], 0);
  return sub.size() ? lagrangian_radii(sub, c, {0.5})[0] : 0.0;
}

Clump make_clump(const Particles& p, std::vector<std::size_t> members, const Vec3& centre, const Vec3& velocity) {
  Clump c;
  c.centre = centre;
  c.velocity = velocity;
  for (std::size_t i : members) c.bound_mass += p.mass[i];
  c.bound_count = members.size();
  c.half_mass_radius = half_mass_radius(p, members, centre);
  c.members = std::move(members);
  return c;
}

// The bound set within the Jacobi radius, which depends on the bound mass: a few
// fixed-point steps starting from the search radius.
std::vector<std::size_t> tidally_bound(const Particles& p, const std::vector<std::size_t>& pool, const Vec3& c,
                                       double search_radius, const RemnantOptions& o, Vec3& v, double& r_j) {
  const double r = norm(c);
  const double v_c = o.circular_speed ? o.circular_speed(r) : 190.0;
  r_j = search_radius;
  std::vector<std::size_t> members;
  for (int step = 0; step < 6; ++step) {
    members = bound_set(p, within(p, pool, c, r_j), c, v);
    double m = 0;
    for (std::size_t i : members) m += p.mass[i];
    const double next = std::min(search_radius, std::cbrt(units::G * m * r * r / (2 * v_c * v_c)));
    if (!(next > 0) || std::fabs(next - r_j) < 1e-3 * r_j) break;
    r_j = next;
  }
  return members;
}

}  // namespace

Vec3 density_peak(const Particles& p, const std::vector<std::size_t>& index, double cell, double search_radius) {
  std::unordered_map<std::int64_t, std::size_t> counts;
  counts.reserve(index.size());
  auto key = [cell](const Vec3& x) {
    const auto q = [cell](double v) { return static_cast<std::int64_t>(std::floor(v / cell)) + (1 << 20); };
    return (q(x.x) << 42) | (q(x.y) << 21) | q(x.z);
  };
  std::int64_t best = 0;
  std::size_t best_count = 0;
  Vec3 best_pos;
  for (std::size_t i : index) {
    const std::size_t c = ++counts[key(p.pos[i])];
    if (c > best_count) best_count = c, best = key(p.pos[i]), best_pos = p.pos[i];
  }
  (void)best;
  // Start from the peak cell's centre, then let shrinking spheres find the density centre.
  const Vec3 start{(std::floor(best_pos.x / cell) + 0.5) * cell, (std::floor(best_pos.y / cell) + 0.5) * cell,
                   (std::floor(best_pos.z / cell) + 0.5) * cell};
  Particles near;
  for (std::size_t i : within(p, index, start, search_radius)) near.push_back(p.pos[i], p.vel[i], p.mass[i], 0);
  if (near.size() < 2) return start;
  return shrinking_sphere_centre(near, 0.9, std::max<std::size_t>(2, std::min<std::size_t>(50, near.size() / 4)));
}

std::vector<std::size_t> bound_set(const Particles& p, const std::vector<std::size_t>& candidates, const Vec3& centre,
                                   Vec3& velocity, double core_fraction) {
  // Candidates sorted by radius once: the bound set is then a sub-sequence and the
  // enclosed mass and outer potential are running sums.
  // The buffers are kept per thread between calls: fresh ones of a million particles
  // every diagnostics row cost page faults (a large subhalo's row spent ~15% in them).
  thread_local std::vector<std::pair<double, std::size_t>> by_r;
  by_r.clear();
  for (std::size_t i : candidates) by_r.emplace_back(norm(p.pos[i] - centre), i);
  sort_on_two_threads(by_r);
  const std::size_t n = by_r.size();
  // Radius, mass and velocity in radius order, contiguous: each of up to 50 passes reads
  // them in sequence (the run diagnostics unbind a whole subhalo's ~1e5 DM every row).
  thread_local std::vector<double> r, mass, m_over_r;
  thread_local std::vector<Vec3> vel;
  r.resize(n), mass.resize(n), m_over_r.resize(n), vel.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    const std::size_t i = by_r[k].second;
    r[k] = std::max(by_r[k].first, 1e-6);
    mass[k] = p.mass[i];
    m_over_r[k] = p.mass[i] / r[k];
    vel[k] = p.vel[i];
  }
  thread_local std::vector<char> bound;
  thread_local std::vector<double> outer;
  bound.assign(n, 1);
  outer.resize(n + 1);
  for (int iteration = 0; iteration < 50; ++iteration) {
    // Velocity of the bound core: mean over the innermost part of the bound set.
    std::size_t n_bound = std::count(bound.begin(), bound.end(), 1);
    if (n_bound < 2) break;
    const std::size_t n_core =
        std::min(n_bound, std::max<std::size_t>(32, static_cast<std::size_t>(std::ceil(core_fraction * n_bound))));
    Vec3 v;
    double m = 0;
    for (std::size_t k = 0, seen = 0; k < n && seen < n_core; ++k)
      if (bound[k]) v += mass[k] * vel[k], m += mass[k], ++seen;
    velocity = (1 / m) * v;
    outer[n] = 0;
    for (std::size_t k = n; k-- > 0;) outer[k] = outer[k + 1] + (bound[k] ? m_over_r[k] : 0.0);
    std::size_t changed = 0;
    double enclosed = 0;
    for (std::size_t k = 0; k < n; ++k) {
      // Phi(r) = -G [M(<r)/r + sum_{outside} m/r'], the particle's own mass excluded.
      const double phi = -units::G * (enclosed / r[k] + outer[k + 1]);
      const Vec3 dv = vel[k] - velocity;
      const char now = 0.5 * dot(dv, dv) + phi < 0;
      if (now != bound[k]) ++changed;
      if (bound[k]) enclosed += mass[k];
      bound[k] = now;
    }
    if (changed == 0) break;
  }
  // In index order: flagged by index and read back, O(N) where sorting 1e6 indices cost
  // 3% of a large subhalo's diagnostics row (the same vector as sorted).
  thread_local std::vector<char> is_bound;
  is_bound.assign(p.size(), 0);
  std::size_t count = 0;
  for (std::size_t k = 0; k < n; ++k)
    if (bound[k]) is_bound[by_r[k].second] = 1, ++count;
  std::vector<std::size_t> out;
  out.reserve(count);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (is_bound[i]) out.push_back(i);
  return out;
}

Remnants find_remnants(const io::Snapshot& s, const RemnantOptions& o) {
  const Particles& p = s.particles;
  Remnants out;
  out.masked.assign(p.size(), 0);
  const auto stars = of_component(s, io::Component::cluster);
  out.cluster_stars = stars.size();
  std::vector<char> in_gc(p.size(), 0);
  if (stars.size() >= o.min_gc_stars) {
    const Vec3 c = density_peak(p, stars, o.gc_cell_kpc, o.gc_search_radius_kpc);
    Vec3 v;
    double r_j = 0;
    auto members = tidally_bound(p, stars, c, o.gc_search_radius_kpc, o, v, r_j);
    if (members.size() >= o.min_gc_stars) {
      out.gc = make_clump(p, std::move(members), c, v);
      out.gc->jacobi_radius = r_j;
      out.gc->mask_radius = o.gc_mask_radius_kpc;
      for (std::size_t i : out.gc->members) in_gc[i] = 1;
    }
  }
  const auto dm = of_component(s, io::Component::dark_matter);
  if (dm.size() >= o.min_subhalo_particles) {
    const Vec3 c = density_peak(p, dm, o.subhalo_cell_kpc, o.subhalo_search_radius_kpc);
    std::vector<std::size_t> candidates;  // every particle near the subhalo feels its whole bound mass
    for (std::size_t i = 0; i < p.size(); ++i)
      if (norm(p.pos[i] - c) < o.subhalo_search_radius_kpc) candidates.push_back(i);
    Vec3 v;
    double r_j = 0;
    const auto members = tidally_bound(p, candidates, c, o.subhalo_search_radius_kpc, o, v, r_j);
    std::vector<std::size_t> dm_members, star_members;
    for (std::size_t i : members) {
      if (s.components[i] == io::Component::dark_matter) dm_members.push_back(i);
      if (s.components[i] == io::Component::cluster && !in_gc[i]) star_members.push_back(i);
    }
    if (dm_members.size() >= o.min_subhalo_particles) {
      out.subhalo = make_clump(p, std::move(dm_members), c, v);
      out.subhalo->jacobi_radius = r_j;
      if (star_members.size() >= o.min_micro_galaxy_stars) {
        out.micro_galaxy = make_clump(p, star_members, c, v);
        out.micro_galaxy->jacobi_radius = r_j;
        // Mask out to the radius holding 90% of its stars, so its outskirts stay out too.
        Particles sub;
        for (std::size_t i : star_members) sub.push_back(p.pos[i], p.vel[i], p.mass[i], 0);
        out.micro_galaxy->mask_radius = lagrangian_radii(sub, c, {0.9})[0];
      }
    }
  }
  for (std::size_t i = 0; i < p.size(); ++i) {
    const bool star = s.components[i] != io::Component::dark_matter;
    if (out.gc && star && (in_gc[i] || norm(p.pos[i] - out.gc->centre) < out.gc->mask_radius)) out.masked[i] = 1;
    if (out.micro_galaxy && star && norm(p.pos[i] - out.micro_galaxy->centre) < out.micro_galaxy->mask_radius)
      out.masked[i] = 1;
  }
  if (out.micro_galaxy)
    for (std::size_t i : out.micro_galaxy->members) out.masked[i] = 1;
  if (out.subhalo)
    for (std::size_t i : out.subhalo->members) out.masked[i] = 1;
  return out;
}

}  // namespace gcstream::analysis
