#include "io/checkpoint.h"
#include "io/atomic_file.h"
#include "io/hdf5_handle.h"
#include "io/run_directory.h"

#include <hdf5.h>
#include <sys/stat.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <stdexcept>

namespace gcstream::io {
namespace {

// Layout of the extra group (datasets in the run's particle order, not file order):
//   Checkpoint/  one attribute per module value (double or int64 scalars: Step,
//                Energy0, ReferenceX, ...); datasets Order (uint64: the run index of
//                each particle in PartType order), ConfigYAML (scalar variable-length
//                string) and one uint8 or float32 dataset per per-particle array
//                (Levels, TreeOpenAcc).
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

void add_checkpoint_group(const Ctx& c, hid_t file, const Checkpoint& cp, const std::vector<std::uint64_t>& order) {
  Id g(c.id(H5Gcreate2(file, group_name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), "cannot create group Checkpoint"),
       H5Gclose);
  for (const auto& [name, v] : cp.reals) write_attr(c, g, name.c_str(), H5T_NATIVE_DOUBLE, &v);
  for (const auto& [name, v] : cp.integers) write_attr(c, g, name.c_str(), H5T_NATIVE_INT64, &v);
  write_dataset(c, g, "Order", H5T_NATIVE_UINT64, order.data(), order.size(), 1);
  for (const auto& [name, v] : cp.per_particle) {
    if (name == "Order" || name == "ConfigYAML") c.fail("'" + name + "' is a reserved checkpoint name");
    write_dataset(c, g, name.c_str(), H5T_NATIVE_UINT8, v.data(), v.size(), 1);
  }
  for (const auto& [name, v] : cp.per_particle_floats) {
    if (name == "Order" || name == "ConfigYAML" || cp.per_particle.count(name))
      c.fail("'" + name + "' is a reserved or repeated checkpoint name");
    write_dataset(c, g, name.c_str(), H5T_NATIVE_FLOAT, v.data(), v.size(), 1);
  }
  Id str = string_type(c);
  const char* yaml = cp.config_yaml.c_str();
  write_dataset(c, g, "ConfigYAML", str, &yaml, 0, 0);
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

// Name collectors for HDF5's iterations (no C++ exception may cross its C code).
herr_t add_attribute_name(hid_t, const char* name, const H5A_info_t*, void* names) {
  static_cast<std::vector<std::string>*>(names)->push_back(name);
  return 0;
}
herr_t add_link_name(hid_t, const char* name, const H5L_info_t*, void* names) {
  static_cast<std::vector<std::string>*>(names)->push_back(name);
  return 0;
}

// Every attribute and per-particle dataset of the group, whichever module wrote it.
void read_module_values(const Ctx& c, hid_t g, Checkpoint& cp) {
  std::vector<std::string> attributes, links;
  hsize_t at = 0;
  c.ok(H5Aiterate2(g, H5_INDEX_NAME, H5_ITER_INC, &at, add_attribute_name, &attributes),
       "cannot list the Checkpoint attributes");
  at = 0;
  c.ok(H5Literate(g, H5_INDEX_NAME, H5_ITER_INC, &at, add_link_name, &links), "cannot list the Checkpoint datasets");
  for (const auto& name : attributes) {
    Id a(c.id(H5Aopen(g, name.c_str(), H5P_DEFAULT), "cannot open Checkpoint/" + name), H5Aclose);
    Id type(c.id(H5Aget_type(a), "cannot get the type of Checkpoint/" + name), H5Tclose);
    const H5T_class_t k = H5Tget_class(type);
    if (k == H5T_FLOAT) read_attr(c, g, name.c_str(), H5T_NATIVE_DOUBLE, &cp.reals[name]);
    else if (k == H5T_INTEGER) read_attr(c, g, name.c_str(), H5T_NATIVE_INT64, &cp.integers[name]);
    else c.fail("Checkpoint/" + name + " is neither a real nor an integer");
  }
  for (const auto& name : links) {
    if (name == "Order" || name == "ConfigYAML") continue;
    Id d(c.id(H5Dopen2(g, name.c_str(), H5P_DEFAULT), "cannot open Checkpoint/" + name), H5Dclose);
    Id type(c.id(H5Dget_type(d), "cannot get the type of Checkpoint/" + name), H5Tclose);
    if (H5Tget_class(type) == H5T_FLOAT)
      cp.per_particle_floats[name] = read_vector<float>(c, g, name.c_str(), H5T_NATIVE_FLOAT);
    else
      cp.per_particle[name] = read_vector<std::uint8_t>(c, g, name.c_str(), H5T_NATIVE_UINT8);
  }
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
  const RunDirectory run(dir);
  const std::string path = run.checkpoint(), prev = run.previous_checkpoint(), tmp = path + ".tmp";
  const Ctx c{"cannot write checkpoint '" + path + "'"};
  const Snapshot& s = cp.state;
  const std::size_t n = s.components.size();
  auto check_length = [&](const std::string& name, std::size_t size) {
    if (size != n) c.fail(name + " has " + std::to_string(size) + " entries for " + std::to_string(n) + " particles");
  };
  for (const auto& [name, v] : cp.per_particle) check_length(name, v.size());
  for (const auto& [name, v] : cp.per_particle_floats) check_length(name, v.size());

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

double Checkpoint::real(const std::string& name) const {
  const auto it = reals.find(name);
  if (it == reals.end()) throw std::runtime_error("checkpoint '" + source + "' has no real value Checkpoint/" + name);
  return it->second;
}

std::int64_t Checkpoint::integer(const std::string& name) const {
  const auto it = integers.find(name);
  if (it == integers.end()) throw std::runtime_error("checkpoint '" + source + "' has no integer Checkpoint/" + name);
  return it->second;
}

const std::vector<std::uint8_t>& Checkpoint::bytes(const std::string& name) const {
  const auto it = per_particle.find(name);
  if (it == per_particle.end()) throw std::runtime_error("checkpoint '" + source + "' has no dataset Checkpoint/" + name);
  return it->second;
}

const std::vector<float>& Checkpoint::floats(const std::string& name) const {
  const auto it = per_particle_floats.find(name);
  if (it == per_particle_floats.end())
    throw std::runtime_error("checkpoint '" + source + "' has no float dataset Checkpoint/" + name);
  return it->second;
}

bool Checkpoint::has(const std::string& name) const {
  return reals.count(name) || integers.count(name) || per_particle.count(name) || per_particle_floats.count(name);
}

Checkpoint read_checkpoint(const std::string& path) {
  Checkpoint cp;
  cp.source = path;
  cp.state = read_snapshot(path);  // checks the file and the particle layout
  const Ctx c{"cannot read checkpoint '" + path + "'"};
  Id file(c.id(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT), "cannot open"), H5Fclose);
  if (H5Lexists(file, group_name, H5P_DEFAULT) <= 0) c.fail("not a checkpoint (no Checkpoint group)");
  Id g(c.id(H5Gopen2(file, group_name, H5P_DEFAULT), "cannot open group Checkpoint"), H5Gclose);
  read_module_values(c, g, cp);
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
  auto check_length = [&](const std::string& name, std::size_t size) {
    if (size != n)
      c.fail("Checkpoint/" + name + " has " + std::to_string(size) + " entries for " + std::to_string(n) + " particles");
  };
  for (const auto& [name, v] : cp.per_particle) check_length(name, v.size());
  for (const auto& [name, v] : cp.per_particle_floats) check_length(name, v.size());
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
  const RunDirectory run(dir);
  const std::string path = run.checkpoint(), prev = run.previous_checkpoint();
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
