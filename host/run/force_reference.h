#pragma once
#include <cstddef>

#include "cl/runtime.h"
#include "io/checkpoint.h"
#include "io/snapshot.h"
#include "particles/device_particles.h"
#include "util/vec3.h"

namespace gcstream::run {

// The particle whose position serves as the float32 reference point of the force
// arithmetic (refreshed every step, re-chosen at every diagnostics or snapshot time):
// the GC star nearest the GC's density centre (shrinking spheres, as the diagnostics
// find it), else the dark-matter particle nearest the subhalo's, else the particle
// nearest the density centre of everything. It stays with the dense system whose
// small softening needs the precision; the first star of the GC does not (a third
// of SCu's stars end in the stream, tens of kpc from the cluster).
std::size_t reference_anchor(const io::Snapshot& state);

// The reference-anchor module of a run: which particle the reference point follows.
class ReferenceAnchor {
 public:
  void choose(const io::Snapshot& state) { index_ = reference_anchor(state); }
  std::size_t index() const { return index_; }
  // The anchor's position on the device now: the reference point from here on.
  Vec3 position(cl::Runtime& rt, const DeviceParticles& particles) const;

  // Checkpoint state: ReferenceAnchor (int64). A checkpoint without it (written
  // before it was stored) gets an anchor chosen from its particles.
  void dump(io::Checkpoint& cp) const;
  void restore(const io::Checkpoint& cp);

 private:
  std::size_t index_ = 0;
};

}  // namespace gcstream::run
