#include "io/snapshot_text.h"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <unistd.h>

#include "units.h"

namespace gcstream::io {
namespace {

// Writes through `body` into a temporary file next to `path`, then renames it, so an
// existing `path` is replaced only by a complete file.
void write_text_file(const std::string& path, const std::function<void(std::FILE*)>& body) {
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  std::FILE* f = std::fopen(tmp.c_str(), "w");
  if (!f) throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
  body(f);
  const bool failed = std::ferror(f) != 0;
  const int e = errno;
  if (std::fclose(f) != 0 || failed) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write '" + path + "': " + std::strerror(failed ? e : errno));
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const int re = errno;
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write '" + path + "': " + std::strerror(re));
  }
}

}  // namespace

void write_snapshot_csv(const std::string& path, const Snapshot& s) {
  const Particles& p = s.particles;
  write_text_file(path, [&](std::FILE* f) {
    std::fprintf(f, "id,type,x_kpc,y_kpc,z_kpc,vx_kms,vy_kms,vz_kms,mass_msun,softening_kpc\n");
    for (std::size_t i = 0; i < p.size(); ++i)
      std::fprintf(f, "%llu,%u,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                   static_cast<unsigned long long>(s.ids[i]), static_cast<unsigned>(s.components[i]), p.pos[i].x,
                   p.pos[i].y, p.pos[i].z, p.vel[i].x, p.vel[i].y, p.vel[i].z, p.mass[i], p.softening[i]);
  });
}

void write_snapshot_nemo_ascii(const std::string& path, const Snapshot& s) {
  const Particles& p = s.particles;
  write_text_file(path, [&](std::FILE* f) {
    std::fprintf(f, "%zu\n3\n%.17g\n", p.size(), s.time);
    for (std::size_t i = 0; i < p.size(); ++i) std::fprintf(f, "%.17g\n", p.mass[i] * units::G);
    for (std::size_t i = 0; i < p.size(); ++i) std::fprintf(f, "%.17g %.17g %.17g\n", p.pos[i].x, p.pos[i].y, p.pos[i].z);
    for (std::size_t i = 0; i < p.size(); ++i) std::fprintf(f, "%.17g %.17g %.17g\n", p.vel[i].x, p.vel[i].y, p.vel[i].z);
  });
}

}  // namespace gcstream::io
