#pragma once
// Snapshots as text for users of plain tables and of NEMO (`gcstream convert`).
#include <string>

#include "io/snapshot.h"

namespace gcstream::io {

// One row per particle, in the snapshot's order, with a header row:
//   id,type,x_kpc,y_kpc,z_kpc,vx_kms,vy_kms,vz_kms,mass_msun,softening_kpc
// (type: the GADGET part type, i.e. the Component value). Numbers have 17 significant
// digits, so they read back to the same doubles.
void write_snapshot_csv(const std::string& path, const Snapshot& s);

// NEMO's ASCII N-body format, which `atos in=FILE out=SNAP options=mass,pos,vel`
// turns into a NEMO snapshot: NOBJ, NDIM (3), TIME, then the masses, the positions
// and the velocities, one particle per line. Units with G = 1, as NEMO's codes expect:
// length kpc, velocity km/s, time kpc/(km/s) = 0.977792 Gyr, mass 1/G Msun =
// 232509 Msun (masses are Msun * G).
void write_snapshot_nemo_ascii(const std::string& path, const Snapshot& s);

}  // namespace gcstream::io
