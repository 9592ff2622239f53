#include "particles/device_particles.h"

#include <algorithm>
#include <atomic>
#include <stdexcept>

namespace gcstream {
namespace {

cl_double4 to_cl(const Vec3& v) { return cl_double4{{v.x, v.y, v.z, 0.0}}; }
Vec3 from_cl(const cl_double4& v) { return {v.s[0], v.s[1], v.s[2]}; }

}  // namespace

DeviceParticles::DeviceParticles(cl::Runtime& rt, const Particles& p)
    : n(p.size()),
      pos(rt, p.size(), "particle positions"),
      vel(rt, p.size(), "particle velocities"),
      mass(rt, p.size(), "particle masses"),
      softening(rt, p.size(), "particle softening lengths") {
  if (p.size() > UINT32_MAX) throw std::runtime_error("more than 2^32 particles are not supported");
  upload(rt, p);
}

void DeviceParticles::upload(cl::Runtime& rt, const Particles& p) {
  if (p.size() != n) throw std::logic_error("DeviceParticles::upload: particle count changed");
  std::vector<cl_double4> x(n), v(n);
  std::vector<cl_float> eps(n);
  for (std::size_t i = 0; i < n; ++i) {
    x[i] = to_cl(p.pos[i]);
    v[i] = to_cl(p.vel[i]);
    eps[i] = static_cast<cl_float>(p.softening[i]);
  }
  pos.write(rt, x);
  vel.write(rt, v);
  mass.write(rt, p.mass);
  softening.write(rt, eps);
  static std::atomic<std::uint64_t> uploads{0};
  upload_id = ++uploads;
}

void DeviceParticles::download(cl::Runtime& rt, Particles& p) const {
  const auto x = pos.read(rt);
  const auto v = vel.read(rt);
  p.pos.resize(n);
  p.vel.resize(n);
  for (std::size_t i = 0; i < n; ++i) {
    p.pos[i] = from_cl(x[i]);
    p.vel[i] = from_cl(v[i]);
  }
}

ActiveSet ActiveSet::everyone(cl::Runtime& rt, std::size_t n) {
  ActiveSet a;
  a.count = n;
  a.all = true;
  a.index = cl::DeviceArray<cl_uint>(rt, 1, "active index list");
  return a;
}

ActiveSet ActiveSet::subset(cl::Runtime& rt, const std::vector<std::uint32_t>& indices) {
  ActiveSet a;
  a.count = indices.size();
  a.all = false;
  a.index = cl::DeviceArray<cl_uint>(rt, indices.size(), "active index list");
  a.index.write(rt, indices.data(), indices.size());
  return a;
}

}  // namespace gcstream

namespace gcstream {

void ActiveSet::assign(cl::Runtime& rt, const std::vector<std::uint32_t>& indices) {
  if (index.size() < indices.size() || index.size() == 0)
    index = cl::DeviceArray<cl_uint>(rt, std::max<std::size_t>(indices.size(), 1), "active index list");
  index.write(rt, indices.data(), indices.size());
  count = indices.size();
  all = false;
}

}  // namespace gcstream
