#pragma once
#include <cstddef>

#include "io/snapshot.h"

namespace gcstream::run {

// The particle whose position serves as the float32 reference point of the force
// arithmetic (refreshed every step, re-chosen at every diagnostics or snapshot time):
// the GC star nearest the GC's density centre (shrinking spheres, as the diagnostics
// find it), else the dark-matter particle nearest the subhalo's, else the particle
// nearest the density centre of everything. It stays with the dense system whose
// small softening needs the precision; the first star of the GC does not (a third
// of SCu's stars end in the stream, tens of kpc from the cluster).
std::size_t reference_anchor(const io::Snapshot& state);

}  // namespace gcstream::run
