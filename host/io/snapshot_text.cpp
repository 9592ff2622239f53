#include "io/snapshot_text.h"

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <stdio.h>  // open_memstream

#include "io/atomic_file.h"
#include "units.h"

namespace gcstream::io {
namespace {

// Formats the whole file in memory (a snapshot's text is at most a few hundred MB) and
// writes it atomically, so an existing `path` is replaced only by a complete file.
void write_formatted(const std::string& path, const std::function<void(std::FILE*)>& body) {
  char* buf = nullptr;
  std::size_t size = 0;
  std::FILE* f = ::open_memstream(&buf, &size);
  if (!f) throw std::runtime_error("cannot write '" + path + "': " + std::strerror(errno));
  body(f);
  const bool failed = std::ferror(f) != 0;
  std::fclose(f);
  const std::string text(buf ? buf : "", size);
  std::free(buf);
  if (failed) throw std::runtime_error("cannot write '" + path + "': out of memory");
  io::write_text_file(path, text);
}

}  // namespace

void write_snapshot_csv(const std::string& path, const Snapshot& s) {
  const Particles& p = s.particles;
  write_formatted(path, [&](std::FILE* f) {
    std::fprintf(f, "id,type,x_kpc,y_kpc,z_kpc,vx_kms,vy_kms,vz_kms,mass_msun,softening_kpc\n");
    for (std::size_t i = 0; i < p.size(); ++i)
      std::fprintf(f, "%llu,%u,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g\n",
                   static_cast<unsigned long long>(s.ids[i]), static_cast<unsigned>(s.components[i]), p.pos[i].x,
                   p.pos[i].y, p.pos[i].z, p.vel[i].x, p.vel[i].y, p.vel[i].z, p.mass[i], p.softening[i]);
  });
}

void write_snapshot_nemo_ascii(const std::string& path, const Snapshot& s) {
  const Particles& p = s.particles;
  write_formatted(path, [&](std::FILE* f) {
    std::fprintf(f, "%zu\n3\n%.17g\n", p.size(), s.time);
    for (std::size_t i = 0; i < p.size(); ++i) std::fprintf(f, "%.17g\n", p.mass[i] * units::G);
    for (std::size_t i = 0; i < p.size(); ++i) std::fprintf(f, "%.17g %.17g %.17g\n", p.pos[i].x, p.pos[i].y, p.pos[i].z);
    for (std::size_t i = 0; i < p.size(); ++i) std::fprintf(f, "%.17g %.17g %.17g\n", p.vel[i].x, p.vel[i].y, p.vel[i].z);
  });
}

}  // namespace gcstream::io
