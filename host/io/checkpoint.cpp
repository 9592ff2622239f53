#include "io/checkpoint.h"
#include "io/hdf5_handle.h"

#include <fcntl.h>
#include <hdf5.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace gcstream::io {
namespace {

// Layout of the extra group (datasets in the run's particle order, not file order):
//   Checkpoint/  attributes Step (int64), NextSnapshotTime, NextDiagnosticsTime
//                (double), SnapshotCount (uint32), ReferenceX/Y/Z, Energy0 (double),
//                ReferenceAnchor (int64, optional on reading); datasets Order (uint64: the run
//                index of each particle in PartType order), Levels (uint8, run
//                order, may be empty), ConfigYAML (scalar variable-length string).
const char* const group_name = "Checkpoint";

using h5::Ctx;
using h5::Id;

Id string_type(const Ctx& c) {
  Id t(c.id(H5Tcopy(H5T_C_S1), "cannot create string type"), H5Tclose);
  c.ok(H5Tset_size(t, H5T_VARIABLE), "cannot size string type");
  c.ok(H5Tset_cset(t, H5T_CSET_UTF8), "cannot set string encoding");
  return t;
}

void write_attr(const Ctx& c, hid_t g, const char* name, hid_t type, const void* v) {
  Id space(c.id(H5Screate(H5S_SCALAR), "cannot create dataspace"), H5Sclose);
  Id a(c.id(H5Acreate2(g, name, type, space, H5P_DEFAULT, H5P_DEFAULT), std::string("cannot create Checkpoint/") + name),
       H5Aclose);
  c.ok(H5Awrite(a, type, v), std::string("cannot write Checkpoint/") + name);
}

// rank 0: scalar (the YAML string), else shape (n).
void write_dataset(const Ctx& c, hid_t g, const char* name, hid_t type, const void* data, hsize_t n, int rank) {
  Id space(c.id(rank == 0 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr), "cannot create dataspace"),
           H5Sclose);
  Id d(c.id(H5Dcreate2(g, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
            std::string("cannot create Checkpoint/") + name),
       H5Dclose);
  if (rank == 0 || n > 0) c.ok(H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), std::string("cannot write Checkpoint/") + name);
}

// The scalar attributes of the Checkpoint group, one list for writing and reading.
struct ScalarField {
  const char* name;
  hid_t type;
  void* value;
};
std::vector<ScalarField> scalar_fields(Checkpoint& cp) {
  return {{"Step", H5T_NATIVE_INT64, &cp.step},
          {"NextSnapshotTime", H5T_NATIVE_DOUBLE, &cp.next_snapshot_time},
          {"NextDiagnosticsTime", H5T_NATIVE_DOUBLE, &cp.next_diagnostics_time},
          {"SnapshotCount", H5T_NATIVE_UINT32, &cp.snapshot_count},
          {"ReferenceX", H5T_NATIVE_DOUBLE, &cp.reference[0]},
          {"ReferenceY", H5T_NATIVE_DOUBLE, &cp.reference[1]},
          {"ReferenceZ", H5T_NATIVE_DOUBLE, &cp.reference[2]},
          {"Energy0", H5T_NATIVE_DOUBLE, &cp.energy0}};
}

void add_checkpoint_group(const Ctx& c, hid_t file, const Checkpoint& cp, const std::vector<std::uint64_t>& order) {
  Id g(c.id(H5Gcreate2(file, group_name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "cannot create group Checkpoint"),
       H5Gclose);
  for (const auto& f : scalar_fields(const_cast<Checkpoint&>(cp))) write_attr(c, g, f.name, f.type, f.value);
  write_attr(c, g, "ReferenceAnchor", H5T_NATIVE_INT64, &cp.reference_anchor);
  write_dataset(c, g, "Order", H5T_NATIVE_UINT64, order.data(), order.size(), 1);
  write_dataset(c, g, "Levels", H5T_NATIVE_UINT8, cp.levels.data(), cp.levels.size(), 1);
  Id str = string_type(c);
  const char* yaml = cp.config_yaml.c_str();
  write_dataset(c, g, "ConfigYAML", str, &yaml, 0, 0);
}

void sync_directory(const std::string& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

bool exists(const std::string& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0;
}

template <class T>
std::vector<T> read_vector(const Ctx& c, hid_t g, const char* name, hid_t mem) {
  Id d(c.id(H5Dopen2(g, name, H5P_DEFAULT), std::string("no dataset Checkpoint/") + name), H5Dclose);
  Id space(c.id(H5Dget_space(d), std::string("cannot get the shape of Checkpoint/") + name), H5Sclose);
  hssize_t n = H5Sget_simple_extent_npoints(space);
  if (n < 0 || H5Sget_simple_extent_ndims(space) != 1) c.fail(std::string("Checkpoint/") + name + " is not 1-D");
  std::vector<T> v(static_cast<std::size_t>(n));
  if (n > 0) c.ok(H5Dread(d, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), std::string("cannot read Checkpoint/") + name);
  return v;
}

void read_attr(const Ctx& c, hid_t g, const char* name, hid_t mem, void* v) {
  Id a(c.id(H5Aopen(g, name, H5P_DEFAULT), std::string("no attribute Checkpoint/") + name), H5Aclose);
  Id space(c.id(H5Aget_space(a), "cannot get the shape of Checkpoint/" + std::string(name)), H5Sclose);
  if (H5Sget_simple_extent_npoints(space) != 1) c.fail(std::string("Checkpoint/") + name + " is not a scalar");
  c.ok(H5Aread(a, mem, v), std::string("cannot read Checkpoint/") + name);
}

// Puts row j of `from` at position order[j] of `to` (file order -> run order).
template <class T>
std::vector<T> unpermute(const std::vector<T>& from, const std::vector<std::uint64_t>& order) {
  std::vector<T> to(from.size());
  for (std::size_t j = 0; j < from.size(); ++j) to[order[j]] = from[j];
  return to;
}

}  // namespace

void write_checkpoint(const std::string& dir, const Checkpoint& cp) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const std::string path = dir + "/checkpoint.h5", prev = dir + "/checkpoint.prev.h5", tmp = path + ".tmp";
  const Ctx c{"cannot write checkpoint '" + path + "'"};
  const Snapshot& s = cp.state;
  const std::size_t n = s.components.size();
  if (!cp.levels.empty() && cp.levels.size() != n)
    c.fail("levels has " + std::to_string(cp.levels.size()) + " entries for " + std::to_string(n) + " particles");

  // The snapshot layout groups particles by type; Order lets the reader restore the
  // run's own order, which the force sums (and so bitwise restarts) depend on.
  std::vector<std::uint64_t> order;
  order.reserve(n);
  for (int t = 0; t < num_part_types; ++t)
    for (std::size_t i = 0; i < n; ++i)
      if (static_cast<int>(s.components[i]) == t) order.push_back(i);
  const bool sorted = order.size() == n && [&] {
    for (std::size_t j = 0; j < n; ++j)
      if (order[j] != j) return false;
    return true;
  }();
  const Particles& p = s.particles;
  const bool consistent = order.size() == n && p.size() == n && p.pos.size() == n && p.vel.size() == n &&
                          p.softening.size() == n && s.ids.size() == n;
  Snapshot grouped;
  if (!sorted && consistent) {
    grouped.time = s.time;
    grouped.parameters = s.parameters;
    for (std::uint64_t i : order) {
      grouped.particles.push_back(p.pos[i], p.vel[i], p.mass[i], p.softening[i]);
      grouped.ids.push_back(s.ids[i]);
      grouped.components.push_back(s.components[i]);
    }
  }
  // Validates (lengths, types) and writes tmp completely (itself via a rename).
  detail::write_snapshot_with(tmp, sorted || !consistent ? s : grouped,
                              [&](std::int64_t file) { add_checkpoint_group(c, file, cp, order); });
  if (exists(path) && std::rename(path.c_str(), prev.c_str()) != 0)
    c.fail("cannot keep the previous checkpoint as " + prev + ": " + std::strerror(errno));
  if (std::rename(tmp.c_str(), path.c_str()) != 0)
    c.fail("cannot rename " + tmp + " (the previous checkpoint is " + prev + "): " + std::strerror(errno));
  sync_directory(dir);
}

Checkpoint read_checkpoint(const std::string& path) {
  Checkpoint cp;
  cp.state = read_snapshot(path);  // checks the file and the particle layout
  const Ctx c{"cannot read checkpoint '" + path + "'"};
  Id file(c.id(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "cannot open"), H5Fclose);
  if (H5Lexists(file, group_name, H5P_DEFAULT) <= 0) c.fail("not a checkpoint (no Checkpoint group)");
  Id g(c.id(H5Gopen2(file, group_name, H5P_DEFAULT), "cannot open group Checkpoint"), H5Gclose);
  for (const auto& f : scalar_fields(cp)) read_attr(c, g, f.name, f.type, f.value);
  // Checkpoints written before the anchor was stored lack it: the run then chooses one.
  if (H5Aexists(g, "ReferenceAnchor") > 0) read_attr(c, g, "ReferenceAnchor", H5T_NATIVE_INT64, &cp.reference_anchor);
  if (cp.step < 0) c.fail("Checkpoint/Step is negative (" + std::to_string(cp.step) + ")");
  cp.levels = read_vector<std::uint8_t>(c, g, "Levels", H5T_NATIVE_UINT8);
  const std::vector<std::uint64_t> order = read_vector<std::uint64_t>(c, g, "Order", H5T_NATIVE_UINT64);
  {
    Id d(c.id(H5Dopen2(g, "ConfigYAML", H5P_DEFAULT), "no dataset Checkpoint/ConfigYAML"), H5Dclose);
    Id str = string_type(c);
    char* yaml = nullptr;
    c.ok(H5Dread(d, str, H5S_ALL, H5S_ALL, H5P_DEFAULT, &yaml), "cannot read Checkpoint/ConfigYAML");
    cp.config_yaml = yaml ? yaml : "";
    H5free_memory(yaml);
  }

  Snapshot& s = cp.state;
  const std::size_t n = s.components.size();
  if (!cp.levels.empty() && cp.levels.size() != n)
    c.fail("Checkpoint/Levels has " + std::to_string(cp.levels.size()) + " entries for " + std::to_string(n) + " particles");
  if (cp.reference_anchor >= static_cast<std::int64_t>(n))
    c.fail("Checkpoint/ReferenceAnchor " + std::to_string(cp.reference_anchor) + " is not one of the " +
           std::to_string(n) + " particles");
  if (order.size() != n) c.fail("Checkpoint/Order has " + std::to_string(order.size()) + " entries for " + std::to_string(n) + " particles");
  std::vector<bool> seen(n, false);
  bool identity = true;
  for (std::size_t j = 0; j < n; ++j) {
    if (order[j] >= n || seen[order[j]]) c.fail("Checkpoint/Order is not a permutation");
    seen[order[j]] = true;
    identity = identity && order[j] == j;
  }
  if (!identity) {
    s.particles.pos = unpermute(s.particles.pos, order);
    s.particles.vel = unpermute(s.particles.vel, order);
    s.particles.mass = unpermute(s.particles.mass, order);
    s.particles.softening = unpermute(s.particles.softening, order);
    s.ids = unpermute(s.ids, order);
    s.components = unpermute(s.components, order);
  }
  return cp;
}

Checkpoint read_latest_checkpoint(const std::string& dir) {
  const std::string path = dir + "/checkpoint.h5", prev = dir + "/checkpoint.prev.h5";
  std::string newest_error;
  try {
    return read_checkpoint(path);
  } catch (const std::runtime_error& e) {
    newest_error = e.what();
  }
  try {
    Checkpoint cp = read_checkpoint(prev);
    cp.note = "restarting from the previous checkpoint " + prev + " because " + newest_error;
    return cp;
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("no readable checkpoint in '" + dir + "': " + newest_error + "; and " + e.what());
  }
}

}  // namespace gcstream::io
