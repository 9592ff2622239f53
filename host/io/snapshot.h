#pragma once
// Snapshots in the GADGET-4 HDF5 layout (README.md, "Snapshots"),
// so that h5py, pynbody and yt open them without arguments.
#include <cstdint>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "util/particles.h"

namespace gcstream::io {

// What a particle belongs to. The value is the GADGET particle type it is written as:
//   PartType1  dark matter of the subhalo (GADGET's "halo" type),
//   PartType3  the dwarf's extended stellar component: GADGET-2 called type 3 "bulge"
//              and GADGET-4 leaves it free, so it is the one collisionless stellar
//              type that neither clashes with the GC stars nor with gas (0) or
//              black holes (5); the code's own `stellar_halo` is therefore type 3,
//   PartType4  the globular-cluster stars (GADGET's "stars").
// Files from other codes may hold types 0, 2 and 5; they are read as Component{0/2/5}
// (the raw type number) and written back to the same type.
enum class Component : std::uint8_t { dark_matter = 1, stellar_halo = 3, cluster = 4 };

inline constexpr int num_part_types = 6;  // GADGET's PartType0..5

// The units that read_snapshot takes for a file without unit attributes (neither a
// Units group nor GADGET-4's UnitLength_in_cm / UnitMass_in_g / UnitVelocity_in_cm_per_s
// in Parameters), which it otherwise refuses: the CLI's --units gadget|msun. Both have
// lengths in kpc, velocities in km/s and Header/Time in kpc/(km/s) (0.977792 Gyr, the
// unit length / unit velocity that GADGET's time unit is); they differ in the mass unit
// of Masses and Header/MassTable.
enum class SnapshotUnits {
  from_file,  // the file's own unit attributes; none: refused
  gadget,     // GADGET's classic units: masses in 1e10 Msun
  msun,       // masses in Msun (this code's internal units)
};

// "gadget", "msun" (the --units values), "from_file".
const char* snapshot_units_name(SnapshotUnits u);

struct Snapshot {
  Particles particles;
  std::vector<std::uint64_t> ids;
  std::vector<Component> components;
  double time = 0;  // internal units, kpc/(km/s)
  std::vector<std::pair<std::string, std::string>> parameters;  // "Section:key" -> value
  // Filled by read_snapshot: one line per assumption it made (units taken from
  // `declared`, softening missing, ...). Not written.
  std::vector<std::string> notes;
};

// The file carries GADGET-4's metadata for pynbody and yt (README, "Snapshots"): no
// cosmology, units, G in those units (Parameters/G, kpc (km/s)^2 per mass unit) and
// Time_GYR in Parameters, per-dataset a/h scaling attributes,
// softening classes; masses are stored in GADGET's default unit, 1e10 Msun (they
// read back within one ulp; checkpoints keep Msun and read back bitwise).
// Writes `s` to `path` via a temporary file in the same directory and a rename, so a
// reader never sees a half-written file and an existing `path` is replaced only by a
// complete one. The file is built in memory first (HDF5 core driver; about twice the
// file size, ~100 MB per million particles, held briefly), so disk errors come back
// as errno messages. Particles are grouped by type (stable within a type), so a snapshot
// reads back identically when it is already ordered by component. Throws
// std::runtime_error with one line naming the file and what failed.
void write_snapshot(const std::string& path, const Snapshot& s);

// Reads a snapshot in the GADGET-4/SWIFT HDF5 layout (this code's or another's):
//  - every PartType0..5 group present, ordered by type then file order;
//  - Coordinates/Velocities in float or double, ParticleIDs of 32 or 64 bits;
//  - Masses from the dataset, or from Header/MassTable when the dataset is absent;
//  - Softening (or SWIFT's Softenings) when present; otherwise a per-type default from
//    the Parameters group (GADGET-4 SofteningClassOfPartTypeN -> SofteningMaxPhysClassK,
//    or SWIFT Gravity:max_physical_DM_softening / ..._baryon_softening), otherwise 0,
//    with a line in `notes` either way (0 means "let the config decide");
//  - ComponentID when present, otherwise the part type;
//  - units converted to kpc, km/s, Msun from the Units group (GADGET or SWIFT names)
//    or the GADGET-4 Parameters (or the Header). A file without them is refused (one line
//    naming the file and --units), unless `declared` says what it is in (SnapshotUnits);
//    a file that states only some of them takes the rest from `declared` (noted) and is
//    otherwise refused; a `declared` that disagrees with the file's own units is refused;
//  - a comoving run's values (Parameters/ComovingIntegrationOn, SWIFT's Cosmology
//    "Cosmological run", else a GADGET-2 Header with a redshift or cosmology) made
//    physical with each dataset's a/h exponents (GADGET-4 a_scaling/h_scaling, EAGLE,
//    SWIFT names), MassTable masses divided by h, the time set to 0 when Header/Time is
//    the scale factor (noted); a comoving file without exponents is refused. In a run
//    that is not comoving no h is applied (a HubbleParam != 1 is noted);
//  - Parameters attributes as "Section:key" text, except the metadata the writer sets
//    (Code, G, HubbleParam, units, Time_GYR, softening classes, ...).
// Errors (missing file, not HDF5, no particles, inconsistent lengths, NaN/inf values,
// no units) throw std::runtime_error with one line naming the file and the problem.
Snapshot read_snapshot(const std::string& path, SnapshotUnits declared = SnapshotUnits::from_file);

namespace detail {
// For checkpoint.cpp: write_snapshot that lets `extra` add groups to the open HDF5 file
// (its hid_t, passed as int64_t to keep hdf5.h out of this header) before the file
// is written out.
void write_snapshot_with(const std::string& path, const Snapshot& s, const std::function<void(std::int64_t)>& extra);
}  // namespace detail

}  // namespace gcstream::io
