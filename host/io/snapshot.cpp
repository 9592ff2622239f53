#include "io/snapshot.h"
#include "io/atomic_file.h"

#include <hdf5.h>
#include <sys/stat.h>
#include <unistd.h>

#include <array>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <functional>
#include <stdexcept>

#include "gcstream_version.h"
#include "io/hdf5_handle.h"
#include "units.h"

namespace gcstream::io {
namespace {

using h5::Ctx;
using h5::Id;

// Parameters attributes that the writer sets itself: this code's and GADGET-4's
// metadata (the cosmology, units, time and softening classes that pynbody and yt read).
// They are not run parameters: skipped on reading, refused as parameter names.
const char* const reserved_parameters[] = {"Code", "CodeVersion", "G", "HubbleParam", "Omega0", "OmegaLambda",
                                           "OmegaBaryon", "BoxSize", "ComovingIntegrationOn", "UnitLength_in_cm",
                                           "UnitMass_in_g", "UnitVelocity_in_cm_per_s", "Time_GYR"};
const char* const reserved_prefixes[] = {"SofteningClassOfPartType", "SofteningComovingClass", "SofteningMaxPhysClass"};

bool is_reserved(const std::string& key) {
  for (const char* r : reserved_parameters)
    if (key == r) return true;
  for (const char* r : reserved_prefixes)
    if (key.rfind(r, 0) == 0) return true;
  return false;
}

// The file's mass unit in Msun. Snapshots use GADGET's default, 1e10 Msun, because
// yt's Gadget frontend assumes it (it ignores the Units group); masses then read back
// within one ulp. Checkpoints keep Msun so that a restart continues bitwise.
constexpr double snapshot_mass_unit_msun = 1e10;
constexpr double checkpoint_mass_unit_msun = 1;

std::string type_group(int t) { return "PartType" + std::to_string(t); }

// ---------------------------------------------------------------- writing helpers

Id make_space(const Ctx& c, hsize_t rows, hsize_t cols) {
  if (rows == 0 && cols == 0) return Id(c.id(H5Screate(H5S_SCALAR), "cannot create dataspace"), H5Sclose);
  hsize_t dims[2] = {rows, cols};
  return Id(c.id(H5Screate_simple(cols > 1 ? 2 : 1, dims, nullptr), "cannot create dataspace"), H5Sclose);
}

// n = 0 writes a scalar attribute.
void write_attr(const Ctx& c, hid_t obj, const std::string& where, const char* name, hid_t type, const void* data,
                hsize_t n = 0) {
  Id space = make_space(c, n, 0);  // n = 0: scalar, else shape (n)
  const std::string what = "attribute " + where + "/" + name;
  Id attr(c.id(H5Acreate2(obj, name, type, space, H5P_DEFAULT, H5P_DEFAULT), "cannot create " + what), H5Aclose);
  c.ok(H5Awrite(attr, type, data), "cannot write " + what);
}

void write_attr(const Ctx& c, hid_t obj, const std::string& where, const char* name, double v) {
  write_attr(c, obj, where, name, H5T_NATIVE_DOUBLE, &v);
}

void write_attr_int(const Ctx& c, hid_t obj, const std::string& where, const char* name, std::int32_t v) {
  write_attr(c, obj, where, name, H5T_NATIVE_INT32, &v);
}

// Variable-length UTF-8: h5py returns it as str.
void write_attr(const Ctx& c, hid_t obj, const std::string& where, const char* name, const std::string& v) {
  Id type(c.id(H5Tcopy(H5T_C_S1), "cannot create string type"), H5Tclose);
  c.ok(H5Tset_size(type, H5T_VARIABLE), "cannot size string type");
  c.ok(H5Tset_cset(type, H5T_CSET_UTF8), "cannot set string encoding");
  const char* p = v.c_str();
  write_attr(c, obj, where, name, type, &p);
}

// Per-dataset unit attributes in two conventions, both with a = h = 1 (no cosmology):
// GADGET-4's (value in cgs = value * a^a_scaling * h^h_scaling * to_cgs, to_cgs =
// UnitLength^length_scaling * UnitMass^mass_scaling * UnitVelocity^velocity_scaling),
// and EAGLE's (VarDescription naming U_L / U_M / U_V, CGSConversionFactor,
// aexp-scale-exponent, h-scale-exponent), from which pynbody takes each array's units
// (without it, it warns "Unable to infer units from HDF attributes").
// Dimensionless fields (IDs) have all exponents 0 and a conversion factor of 1.
struct Scaling {
  double length = 0, mass = 0, velocity = 0, to_cgs = 1;
  const char* description = "";
};

void write_dataset(const Ctx& c, hid_t group, const std::string& where, const char* name, hid_t type,
                   const void* data, hsize_t rows, hsize_t cols, const Scaling& scaling) {
  Id space = make_space(c, rows, cols);
  const std::string what = where + "/" + name;
  Id ds(c.id(H5Dcreate2(group, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
             "cannot create dataset " + what),
        H5Dclose);
  if (rows > 0) c.ok(H5Dwrite(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), "cannot write dataset " + what);
  write_attr(c, ds, what, "a_scaling", 0.0);
  write_attr(c, ds, what, "h_scaling", 0.0);
  write_attr(c, ds, what, "length_scaling", scaling.length);
  write_attr(c, ds, what, "mass_scaling", scaling.mass);
  write_attr(c, ds, what, "velocity_scaling", scaling.velocity);
  write_attr(c, ds, what, "to_cgs", scaling.to_cgs);
  write_attr(c, ds, what, "VarDescription", std::string(scaling.description));
  write_attr(c, ds, what, "CGSConversionFactor", scaling.to_cgs);
  write_attr(c, ds, what, "aexp-scale-exponent", 0.0);
  write_attr(c, ds, what, "h-scale-exponent", 0.0);
}

Id create_group(const Ctx& c, hid_t parent, const std::string& name, hid_t gcpl = H5P_DEFAULT) {
  return Id(c.id(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, gcpl, H5P_DEFAULT), "cannot create group " + name),
            H5Gclose);
}

void validate(const Ctx& c, const Snapshot& s) {
  const Particles& p = s.particles;
  const std::size_t n = p.size();
  if (n == 0) c.fail("the snapshot has no particles");
  if (p.pos.size() != n || p.vel.size() != n || p.softening.size() != n || s.ids.size() != n ||
      s.components.size() != n)
    c.fail("inconsistent lengths (mass " + std::to_string(n) + ", pos " + std::to_string(p.pos.size()) + ", vel " +
           std::to_string(p.vel.size()) + ", softening " + std::to_string(p.softening.size()) + ", ids " +
           std::to_string(s.ids.size()) + ", components " + std::to_string(s.components.size()) + ")");
  for (Component k : s.components)
    if (static_cast<unsigned>(k) >= num_part_types)
      c.fail("component id " + std::to_string(static_cast<unsigned>(k)) + " is not a GADGET type 0..5");
  for (std::size_t i = 0; i < s.parameters.size(); ++i) {
    const std::string& key = s.parameters[i].first;
    if (key.empty()) c.fail("empty parameter name");
    if (is_reserved(key)) c.fail("parameter name '" + key + "' is reserved");
    for (std::size_t j = 0; j < i; ++j)
      if (s.parameters[j].first == key) c.fail("parameter '" + key + "' given twice");
  }
}

void write_header(const Ctx& c, hid_t file, const Snapshot& s, const std::array<std::vector<std::size_t>, num_part_types>& by_type) {
  Id h = create_group(c, file, "Header");
  std::int32_t this_file[num_part_types];
  std::uint32_t total[num_part_types], high[num_part_types];
  double mass_table[num_part_types] = {};  // zeros: masses are per particle
  for (int t = 0; t < num_part_types; ++t) {
    const std::uint64_t n = by_type[t].size();
    if (n > 0x7fffffffULL) c.fail(type_group(t) + " has more than 2^31-1 particles");
    this_file[t] = static_cast<std::int32_t>(n);
    total[t] = static_cast<std::uint32_t>(n & 0xffffffffULL);
    high[t] = static_cast<std::uint32_t>(n >> 32);
  }
  write_attr(c, h, "Header", "NumPart_ThisFile", H5T_NATIVE_INT32, this_file, num_part_types);
  write_attr(c, h, "Header", "NumPart_Total", H5T_NATIVE_UINT32, total, num_part_types);
  write_attr(c, h, "Header", "NumPart_Total_HighWord", H5T_NATIVE_UINT32, high, num_part_types);
  write_attr(c, h, "Header", "MassTable", H5T_NATIVE_DOUBLE, mass_table, num_part_types);
  write_attr(c, h, "Header", "Time", s.time);
  write_attr(c, h, "Header", "Time_Gyr", s.time * units::time_unit_gyr);
  write_attr(c, h, "Header", "Redshift", 0.0);
  write_attr(c, h, "Header", "BoxSize", 0.0);
  write_attr_int(c, h, "Header", "NumFilesPerSnapshot", 1);
  write_attr(c, h, "Header", "Omega0", 0.0);
  write_attr(c, h, "Header", "OmegaLambda", 0.0);
  write_attr(c, h, "Header", "HubbleParam", 1.0);
  // The flags GADGET writes; only double precision applies here.
  for (const char* flag : {"Flag_Sfr", "Flag_Cooling", "Flag_StellarAge", "Flag_Metals", "Flag_Feedback"})
    write_attr_int(c, h, "Header", flag, 0);
  write_attr_int(c, h, "Header", "Flag_DoublePrecision", 1);
}

void write_part_type(const Ctx& c, hid_t file, int t, const Snapshot& s, const std::vector<std::size_t>& idx,
                     double mass_unit_msun) {
  const std::size_t n = idx.size();
  const Particles& p = s.particles;
  std::vector<double> pos(3 * n), vel(3 * n), mass(n), eps(n);
  std::vector<std::uint64_t> ids(n);
  std::vector<std::uint8_t> comp(n);
  for (std::size_t j = 0; j < n; ++j) {
    const std::size_t i = idx[j];
    pos[3 * j] = p.pos[i].x, pos[3 * j + 1] = p.pos[i].y, pos[3 * j + 2] = p.pos[i].z;
    vel[3 * j] = p.vel[i].x, vel[3 * j + 1] = p.vel[i].y, vel[3 * j + 2] = p.vel[i].z;
    mass[j] = mass_unit_msun == 1 ? p.mass[i] : p.mass[i] / mass_unit_msun;
    eps[j] = p.softening[i];
    ids[j] = s.ids[i];
    comp[j] = static_cast<std::uint8_t>(s.components[i]);
  }
  const std::string name = type_group(t);
  Id g = create_group(c, file, name);
  const Scaling length{1, 0, 0, units::length_in_cm, "Length [U_L]"},
      velocity{0, 0, 1, units::velocity_in_cm_per_s, "Velocity [U_V]"},
      mass_scaling{0, 1, 0, mass_unit_msun * units::mass_in_g, "Mass [U_M]"}, none{};
  write_dataset(c, g, name, "Coordinates", H5T_NATIVE_DOUBLE, pos.data(), n, 3, length);
  write_dataset(c, g, name, "Velocities", H5T_NATIVE_DOUBLE, vel.data(), n, 3, velocity);
  write_dataset(c, g, name, "Masses", H5T_NATIVE_DOUBLE, mass.data(), n, 1, mass_scaling);
  write_dataset(c, g, name, "ParticleIDs", H5T_NATIVE_UINT64, ids.data(), n, 1, none);
  write_dataset(c, g, name, "Softening", H5T_NATIVE_DOUBLE, eps.data(), n, 1, length);
  write_dataset(c, g, name, "ComponentID", H5T_NATIVE_UINT8, comp.data(), n, 1, none);
}

// The units a file is written in, in cgs: kpc, km/s and `mass_unit_msun` Msun.
struct FileUnits {
  double length_cm, mass_g, velocity_cm_per_s;
  explicit FileUnits(double mass_unit_msun)
      : length_cm(units::length_in_cm), mass_g(mass_unit_msun * units::mass_in_g),
        velocity_cm_per_s(units::velocity_in_cm_per_s) {}
  double time_s() const { return length_cm / velocity_cm_per_s; }
  // G in these units, U_L U_V^2 / U_M (4.300917e-6 * 1e10 = 43009.17 for 1e10 Msun):
  // this code's G (kpc (km/s)^2 / Msun) converted with the unit values written above, so
  // that G M / r of the stored values is a potential in U_V^2, as GADGET's G is.
  double G() const {
    const double v = units::velocity_in_cm_per_s / velocity_cm_per_s;
    return units::G * (mass_g / units::mass_in_g) * (units::length_in_cm / length_cm) * v * v;
  }
};

// The units in the Units group (GADGET-2/3, SWIFT, yt) and in Parameters (GADGET-4).
void write_units(const Ctx& c, hid_t group, const std::string& where, const FileUnits& u, bool with_time) {
  write_attr(c, group, where, "UnitLength_in_cm", u.length_cm);
  write_attr(c, group, where, "UnitMass_in_g", u.mass_g);
  write_attr(c, group, where, "UnitVelocity_in_cm_per_s", u.velocity_cm_per_s);
  if (with_time) write_attr(c, group, where, "UnitTime_in_s", u.time_s());
}

// The softening of type t as GADGET-4 states it: class t with one length, when every
// particle of the type has the same softening (the usual case); pynbody then gives
// each particle its 'eps'. Types with mixed softenings have no class (only the
// Softening dataset says it).
void write_softening_classes(const Ctx& c, hid_t g, const Snapshot& s,
                             const std::array<std::vector<std::size_t>, num_part_types>& by_type) {
  for (int t = 0; t < num_part_types; ++t) {
    if (by_type[t].empty()) continue;
    const double eps = s.particles.softening[by_type[t].front()];
    bool uniform = true;
    for (std::size_t i : by_type[t]) uniform = uniform && s.particles.softening[i] == eps;
    if (!uniform) continue;
    const std::string k = std::to_string(t);
    write_attr_int(c, g, "Parameters", ("SofteningClassOfPartType" + k).c_str(), t);
    write_attr(c, g, "Parameters", ("SofteningComovingClass" + k).c_str(), eps);
    write_attr(c, g, "Parameters", ("SofteningMaxPhysClass" + k).c_str(), eps);
  }
}

void write_parameters(const Ctx& c, hid_t file, const Snapshot& s,
                      const std::array<std::vector<std::size_t>, num_part_types>& by_type, double mass_unit_msun) {
  // Track creation order so the parameters read back in the order given.
  Id gcpl(c.id(H5Pcreate(H5P_GROUP_CREATE), "cannot create property list"), H5Pclose);
  c.ok(H5Pset_attr_creation_order(gcpl, H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED),
       "cannot set attribute creation order");
  Id g = create_group(c, file, "Parameters", gcpl);
  for (const auto& [key, value] : s.parameters) write_attr(c, g, "Parameters", key.c_str(), value);
  write_attr(c, g, "Parameters", "Code", std::string("gcstream"));
  write_attr(c, g, "Parameters", "CodeVersion", std::string(GCSTREAM_VERSION));
  const FileUnits file_units(mass_unit_msun);
  write_attr(c, g, "Parameters", "G", file_units.G());  // in the file's units, written below
  // GADGET-4's metadata, which pynbody reads from here rather than from the Header:
  // no cosmology (h = 1, a = 1), physical units, the time in Gyr, the softenings.
  write_attr(c, g, "Parameters", "HubbleParam", 1.0);
  for (const char* zero : {"Omega0", "OmegaLambda", "OmegaBaryon", "BoxSize"}) write_attr(c, g, "Parameters", zero, 0.0);
  write_attr_int(c, g, "Parameters", "ComovingIntegrationOn", 0);
  write_units(c, g, "Parameters", file_units, false);
  write_attr(c, g, "Parameters", "Time_GYR", s.time * units::time_unit_gyr);
  write_softening_classes(c, g, s, by_type);
}

// Builds the whole file in memory with HDF5's core driver; the caller writes the image
// with POSIX calls. A full disk then fails with errno in our code, and HDF5 never holds
// a file whose flush failed (HDF5 1.10 crashes at exit closing such a file).
std::vector<unsigned char> build_image(const Ctx& c, const std::string& name, const Snapshot& s,
                                       const std::function<void(std::int64_t)>& extra, double mass_unit_msun) {
  std::array<std::vector<std::size_t>, num_part_types> by_type;
  for (std::size_t i = 0; i < s.components.size(); ++i) by_type[static_cast<int>(s.components[i])].push_back(i);

  Id fapl(c.id(H5Pcreate(H5P_FILE_ACCESS), "cannot create property list"), H5Pclose);
  const std::size_t estimate = (1u << 20) + 80 * s.components.size();  // one allocation in the usual case
  c.ok(H5Pset_fapl_core(fapl, estimate, false), "cannot set up the in-memory file");
  Id file(c.id(H5Fcreate(name.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl), "cannot create the in-memory file"),
          H5Fclose);
  write_header(c, file, s, by_type);
  for (int t = 0; t < num_part_types; ++t)
    if (!by_type[t].empty()) write_part_type(c, file, t, s, by_type[t], mass_unit_msun);
  {
    Id u = create_group(c, file, "Units");
    write_units(c, u, "Units", FileUnits(mass_unit_msun), true);
  }
  write_parameters(c, file, s, by_type, mass_unit_msun);
  if (extra) extra(file);
  c.ok(H5Fflush(file, H5F_SCOPE_GLOBAL), "cannot flush the in-memory file");
  const ssize_t size = H5Fget_file_image(file, nullptr, 0);
  if (size <= 0) c.fail("cannot get the file image");
  std::vector<unsigned char> image(static_cast<std::size_t>(size));
  if (H5Fget_file_image(file, image.data(), image.size()) != size) c.fail("cannot get the file image");
  c.ok(file.close(), "cannot close the in-memory file");
  return image;
}

// ---------------------------------------------------------------- reading helpers

bool has_link(hid_t loc, const std::string& name) { return H5Lexists(loc, name.c_str(), H5P_DEFAULT) > 0; }
bool has_attr(hid_t obj, const std::string& name) { return H5Aexists(obj, name.c_str()) > 0; }

bool is_numeric(hid_t type) {
  H5T_class_t k = H5Tget_class(type);
  return k == H5T_INTEGER || k == H5T_FLOAT;
}

// Any numeric attribute, any shape, converted to double.
std::vector<double> read_attr_doubles(const Ctx& c, hid_t obj, const std::string& where, const std::string& name) {
  const std::string what = "attribute " + where + "/" + name;
  Id attr(c.id(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "cannot open " + what), H5Aclose);
  Id type(c.id(H5Aget_type(attr), "cannot get the type of " + what), H5Tclose);
  if (!is_numeric(type)) c.fail(what + " is not numeric");
  Id space(c.id(H5Aget_space(attr), "cannot get the shape of " + what), H5Sclose);
  hssize_t n = H5Sget_simple_extent_npoints(space);
  if (n < 0) c.fail("cannot get the size of " + what);
  std::vector<double> v(static_cast<std::size_t>(n));
  if (n > 0) c.ok(H5Aread(attr, H5T_NATIVE_DOUBLE, v.data()), "cannot read " + what);
  return v;
}

// A scalar attribute as text: strings as they are, numbers printed exactly.
// Returns false for what has no sensible text form (compound, empty, ...).
bool read_attr_text(const Ctx& c, hid_t obj, const std::string& where, const std::string& name, std::string& out) {
  const std::string what = "attribute " + where + "/" + name;
  Id attr(c.id(H5Aopen(obj, name.c_str(), H5P_DEFAULT), "cannot open " + what), H5Aclose);
  Id type(c.id(H5Aget_type(attr), "cannot get the type of " + what), H5Tclose);
  if (is_numeric(type)) {
    out.clear();
    for (double x : read_attr_doubles(c, obj, where, name)) {
      char buf[32];
      std::snprintf(buf, sizeof buf, "%.17g", x);
      out += (out.empty() ? "" : " ") + std::string(buf);
    }
    return !out.empty();
  }
  if (H5Tget_class(type) != H5T_STRING) return false;
  Id space(c.id(H5Aget_space(attr), "cannot get the shape of " + what), H5Sclose);
  if (H5Sget_simple_extent_npoints(space) != 1) return false;
  htri_t vlen = H5Tis_variable_str(type);
  if (vlen < 0) c.fail("cannot inspect " + what);
  if (vlen) {
    Id mem(c.id(H5Tcopy(H5T_C_S1), "cannot create string type"), H5Tclose);
    c.ok(H5Tset_size(mem, H5T_VARIABLE), "cannot size string type");
    c.ok(H5Tset_cset(mem, H5Tget_cset(type)), "cannot set string encoding");  // HDF5 does not convert sets
    char* p = nullptr;
    c.ok(H5Aread(attr, mem, &p), "cannot read " + what);
    out = p ? p : "";
    H5free_memory(p);
  } else {
    std::size_t size = H5Tget_size(type);
    if (size == 0) c.fail("cannot get the size of " + what);
    Id mem(c.id(H5Tcopy(H5T_C_S1), "cannot create string type"), H5Tclose);
    c.ok(H5Tset_size(mem, size + 1), "cannot size string type");  // room for the NUL
    c.ok(H5Tset_strpad(mem, H5T_STR_NULLTERM), "cannot set string padding");
    c.ok(H5Tset_cset(mem, H5Tget_cset(type)), "cannot set string encoding");
    std::vector<char> buf(size + 1, '\0');
    c.ok(H5Aread(attr, mem, buf.data()), "cannot read " + what);
    out.assign(buf.data());
    while (!out.empty() && out.back() == ' ') out.pop_back();  // space-padded strings
  }
  return true;
}

std::vector<std::string> attribute_names(hid_t obj) {
  std::vector<std::string> names;
  auto collect = [](hid_t, const char* name, const H5A_info_t*, void* data) -> herr_t {
    static_cast<std::vector<std::string>*>(data)->push_back(name);
    return 0;
  };
  // Creation order where the writer tracked it (ours does), else by name.
  hsize_t idx = 0;
  if (H5Aiterate2(obj, H5_INDEX_CRT_ORDER, H5_ITER_INC, &idx, collect, &names) < 0) {
    names.clear();
    idx = 0;
    H5Aiterate2(obj, H5_INDEX_NAME, H5_ITER_INC, &idx, collect, &names);
  }
  return names;
}

// A numeric dataset of shape (N) (cols = 1) or (N, 3) (cols = 3), converted to `mem`.
template <class T>
std::vector<T> read_dataset(const Ctx& c, hid_t group, const std::string& where, const char* name, hid_t mem, int cols,
                            hsize_t& rows) {
  const std::string what = where + "/" + name;
  Id ds(c.id(H5Dopen2(group, name, H5P_DEFAULT), "cannot open dataset " + what), H5Dclose);
  Id type(c.id(H5Dget_type(ds), "cannot get the type of " + what), H5Tclose);
  if (!is_numeric(type)) c.fail(what + " is not numeric");
  Id space(c.id(H5Dget_space(ds), "cannot get the shape of " + what), H5Sclose);
  int rank = H5Sget_simple_extent_ndims(space);
  hsize_t dims[H5S_MAX_RANK] = {};
  if (rank < 0 || H5Sget_simple_extent_dims(space, dims, nullptr) < 0) c.fail("cannot get the shape of " + what);
  const bool fits = cols == 1 ? rank == 1 : (rank == 2 && dims[1] == static_cast<hsize_t>(cols));
  if (!fits) {
    std::string shape = "(";
    for (int k = 0; k < rank; ++k) shape += (k ? "," : "") + std::to_string(dims[k]);
    c.fail(what + " has shape " + shape + "), expected " + (cols == 1 ? "(N)" : "(N,3)"));
  }
  rows = dims[0];
  std::vector<T> v(static_cast<std::size_t>(rows) * cols);
  if (rows > 0) c.ok(H5Dread(ds, mem, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()), "cannot read " + what);
  return v;
}

// Conversion factors from the file's units to kpc, km/s, Msun and kpc/(km/s).
struct UnitScale {
  double length = 1, velocity = 1, mass = 1, time = 1;
};

// What --units NAME declares, in cgs (see SnapshotUnits).
struct DeclaredUnits {
  double length_cm, mass_g, velocity_cm_per_s;
  const char* summary;
};

DeclaredUnits declared_units(SnapshotUnits u) {
  const double L = units::length_in_cm, V = units::velocity_in_cm_per_s;
  if (u == SnapshotUnits::gadget) return {L, 1e10 * units::mass_in_g, V, "1e10 Msun, kpc, km/s, time in kpc/(km/s)"};
  return {L, units::mass_in_g, V, "Msun, kpc, km/s, time in kpc/(km/s)"};
}

std::string number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.7g", x);
  return buf;
}

// The file's units. `refuse_missing`: a file with particle groups whose units are missing
// (all or some) is refused unless `declared` gives them; a `declared` that disagrees
// with the file's own units is refused as well.
UnitScale read_units(const Ctx& c, hid_t file, SnapshotUnits declared, bool refuse_missing,
                     std::vector<std::string>& notes) {
  // Looks for one of `names` in Units, then Parameters (GADGET-4), then Header.
  auto find = [&](std::initializer_list<const char*> names, double& value) {
    for (const char* group : {"Units", "Parameters", "Header"}) {
      if (!has_link(file, group)) continue;
      Id g(c.id(H5Gopen2(file, group, H5P_DEFAULT), std::string("cannot open group ") + group), H5Gclose);
      for (const char* name : names) {
        if (!has_attr(g, name)) continue;
        std::vector<double> v = read_attr_doubles(c, g, group, name);
        if (v.empty() || !(v[0] > 0) || !std::isfinite(v[0])) c.fail(std::string(group) + "/" + name + " is not a positive number");
        value = v[0];
        return true;
      }
    }
    return false;
  };
  const double our_time_s = units::length_in_cm / units::velocity_in_cm_per_s;
  const bool from_file = declared == SnapshotUnits::from_file;
  const DeclaredUnits d = declared_units(declared);
  const std::string option = std::string("--units ") + snapshot_units_name(declared);
  double L = d.length_cm, M = d.mass_g, V = d.velocity_cm_per_s, T = 0;
  const bool has_l = find({"UnitLength_in_cm", "Unit length in cgs (U_L)"}, L);
  const bool has_m = find({"UnitMass_in_g", "Unit mass in cgs (U_M)"}, M);
  bool has_v = find({"UnitVelocity_in_cm_per_s"}, V);
  const bool has_t = find({"UnitTime_in_s", "Unit time in cgs (U_t)"}, T);
  if (!has_v && has_t) V = L / T, has_v = true;  // SWIFT gives time, not velocity
  if (!has_t) T = L / V;
  const std::string missing = std::string(!has_l ? "length " : "") + (!has_m ? "mass " : "") + (!has_v ? "velocity " : "");
  if (!missing.empty() && from_file && refuse_missing) {
    const std::string how =
        "declare them with --units gadget (GADGET's 1e10 Msun, kpc, km/s) or --units msun (Msun, kpc, km/s), "
        "or convert it once: gcstream convert FILE --to gadget --units gadget|msun";
    if (!has_l && !has_m && !has_v)
      c.fail("no unit attributes (no Units group, no UnitLength_in_cm, UnitMass_in_g, UnitVelocity_in_cm_per_s in "
             "Parameters or Header), so its masses and time are ambiguous: " + how);
    c.fail("no " + missing + "unit in the file (no Unit..._in_... attribute for it in Units, Parameters or Header): " +
           how);
  }
  if (!from_file) {
    // The file's own units win only when they are the declared ones (within 1 %: GADGET's
    // classic 1.989e43 g and 3.085678e21 cm are this code's Msun and kpc to 3e-4).
    std::string clash;
    auto check = [&](bool has, double file_value, double declared_value, const char* name) {
      if (has && !(std::fabs(file_value / declared_value - 1) <= 0.01))
        clash += std::string(clash.empty() ? "" : ", ") + name + " = " + number(file_value) + " (" + option +
                 ": " + number(declared_value) + ")";
    };
    check(has_l, L, d.length_cm, "UnitLength_in_cm");
    check(has_m, M, d.mass_g, "UnitMass_in_g");
    check(has_v, V, d.velocity_cm_per_s, "UnitVelocity_in_cm_per_s");
    if (!clash.empty())
      c.fail("the file's own units disagree with " + option + ": " + clash +
             "; leave --units out to read it in its own units");
    if (!has_l && !has_m && !has_v)
      notes.push_back(std::string("no unit attributes in the file: read in ") + option + " (" + d.summary + ")");
    else if (!missing.empty())
      notes.push_back("no " + missing + "unit in the file: taken from " + option + " (" + d.summary + ")");
  }
  // Ratios of equal numbers are exactly 1, so files in this code's units read back
  // bitwise; a ratio within rounding of a power of ten (this code's snapshots store
  // masses in 1e10 Msun) is taken as that power, so they read back within one ulp.
  auto ratio = [](double file, double ours) {
    const double r = file / ours, p = std::pow(10.0, std::round(std::log10(r)));
    return std::fabs(r - p) <= 4e-16 * p ? p : r;
  };
  return {ratio(L, units::length_in_cm), ratio(V, units::velocity_in_cm_per_s), ratio(M, units::mass_in_g),
          ratio(T, our_time_s)};
}

// A number from group/attribute when both exist.
bool find_number(const Ctx& c, hid_t file, const char* group, const char* name, double& value) {
  if (!has_link(file, group)) return false;
  Id g(c.id(H5Gopen2(file, group, H5P_DEFAULT), std::string("cannot open group ") + group), H5Gclose);
  if (!has_attr(g, name)) return false;
  std::vector<double> v = read_attr_doubles(c, g, group, name);
  if (v.size() != 1 || !std::isfinite(v[0])) c.fail(std::string(group) + "/" + name + " is not one finite number");
  value = v[0];
  return true;
}

// Another code's cosmological conventions. In a comoving run (GADGET's
// ComovingIntegrationOn, SWIFT's "Cosmological run") the stored values are comoving
// and per h; each dataset then says how to make them physical (GADGET-4's a_scaling /
// h_scaling, EAGLE's aexp-scale-exponent / h-scale-exponent, SWIFT's "a-scale exponent"
// / "h-scale exponent"). Without a comoving run GADGET applies no h and no a, whatever
// HubbleParam says, so the values are physical.
struct Cosmology {
  bool comoving = false;
  bool time_is_scale_factor = false;  // GADGET: Header/Time is a in comoving runs
  double a = 1, h = 1;
};

Cosmology read_cosmology(const Ctx& c, hid_t file, std::vector<std::string>& notes) {
  Cosmology k;
  double h = 0, flag = 0, z = 0, omega_m = 0, omega_l = 0, a = 0;
  const bool has_h = find_number(c, file, "Parameters", "HubbleParam", h) ||
                     find_number(c, file, "Header", "HubbleParam", h) || find_number(c, file, "Cosmology", "h", h);
  if (find_number(c, file, "Parameters", "ComovingIntegrationOn", flag) ||
      find_number(c, file, "Cosmology", "Cosmological run", flag)) {
    k.comoving = flag != 0;
  } else {  // GADGET-2/3: a redshift or a cosmology in the Header means a comoving run
    find_number(c, file, "Header", "Redshift", z);
    find_number(c, file, "Header", "Omega0", omega_m);
    find_number(c, file, "Header", "OmegaLambda", omega_l);
    k.comoving = z != 0 || omega_m != 0 || omega_l != 0;
  }
  if (!k.comoving) {
    if (has_h && h != 1 && h != 0)
      notes.push_back("HubbleParam = " + std::to_string(h) +
                      " not applied: the run is not comoving, so its values carry no h");
    return k;
  }
  if (!has_h || !(h > 0)) c.fail("comoving snapshot without a positive HubbleParam");
  k.h = h;
  if (find_number(c, file, "Header", "Scale-factor", a) || find_number(c, file, "Header", "ExpansionFactor", a)) {
  } else if (find_number(c, file, "Header", "Time", a)) {
    k.time_is_scale_factor = true;
  } else if (find_number(c, file, "Header", "Redshift", z)) {
    a = 1 / (1 + z);
  }
  if (!(a > 0) || !std::isfinite(a)) c.fail("comoving snapshot without a positive scale factor (Header/Time)");
  k.a = a;
  return k;
}

// The factor a^ea h^eh that makes dataset `name` of `group` physical.
double physical_factor(const Ctx& c, hid_t group, const std::string& where, const char* name, const Cosmology& k) {
  if (!k.comoving) return 1;
  const std::string what = where + "/" + name;
  Id ds(c.id(H5Dopen2(group, name, H5P_DEFAULT), "cannot open dataset " + what), H5Dclose);
  const char* const names[][2] = {
      {"a_scaling", "h_scaling"}, {"aexp-scale-exponent", "h-scale-exponent"}, {"a-scale exponent", "h-scale exponent"}};
  for (const auto& pair : names) {
    if (!has_attr(ds, pair[0]) || !has_attr(ds, pair[1])) continue;
    const std::vector<double> ea = read_attr_doubles(c, ds, what, pair[0]), eh = read_attr_doubles(c, ds, what, pair[1]);
    if (ea.size() != 1 || eh.size() != 1 || !std::isfinite(ea[0]) || !std::isfinite(eh[0]))
      c.fail(what + ": " + pair[0] + " / " + pair[1] + " are not numbers");
    return std::pow(k.a, ea[0]) * std::pow(k.h, eh[0]);
  }
  c.fail("comoving snapshot (a = " + std::to_string(k.a) + ", h = " + std::to_string(k.h) + ") but " + what +
         " has no a_scaling/h_scaling attributes, so its physical values are unknown; convert it to physical "
         "units first (or set Parameters/ComovingIntegrationOn = 0 if the values are physical)");
}

// A number from the Parameters group, numeric or text (SWIFT stores text).
bool parameter_number(const Ctx& c, hid_t file, const std::string& name, double& value) {
  if (!has_link(file, "Parameters")) return false;
  Id g(c.id(H5Gopen2(file, "Parameters", H5P_DEFAULT), "cannot open group Parameters"), H5Gclose);
  std::string text;
  if (!has_attr(g, name) || !read_attr_text(c, g, "Parameters", name, text)) return false;
  char* end = nullptr;
  value = std::strtod(text.c_str(), &end);
  return end != text.c_str() && std::isfinite(value);
}

// The softening a code without per-particle softening used for type t, in the file's
// length unit; see the header for the conventions followed.
// In a comoving GADGET-4 run the physical softening is min(comoving * a, max physical) / h.
bool default_softening(const Ctx& c, hid_t file, int t, const Cosmology& cosmo, double& eps, std::string& source) {
  double cls = 0;
  if (parameter_number(c, file, "SofteningClassOfPartType" + std::to_string(t), cls)) {
    const std::string k = std::to_string(static_cast<int>(cls));
    double comoving = 0;
    const std::string max_name = "SofteningMaxPhysClass" + k, comoving_name = "SofteningComovingClass" + k;
    const bool has_max = parameter_number(c, file, max_name, eps);
    const bool has_comoving = parameter_number(c, file, comoving_name, comoving);
    if (cosmo.comoving && has_comoving && (!has_max || comoving * cosmo.a < eps)) {
      eps = comoving * cosmo.a / cosmo.h;
      source = "Parameters/" + comoving_name + " * a / h";
      return true;
    }
    if (has_max || has_comoving) {
      if (!has_max) eps = comoving;
      source = "Parameters/" + (has_max ? max_name : comoving_name);
      if (cosmo.comoving) eps /= cosmo.h, source += " / h";
      return true;
    }
  }
  const std::string swift = t == 1 ? "Gravity:max_physical_DM_softening" : "Gravity:max_physical_baryon_softening";
  if (t != 2 && t != 3 && parameter_number(c, file, swift, eps)) {
    source = "Parameters/" + swift;
    return true;
  }
  return false;
}

void require_finite(const Ctx& c, const std::vector<double>& v, const std::string& what) {
  for (std::size_t i = 0; i < v.size(); ++i)
    if (!std::isfinite(v[i])) c.fail(what + " has a NaN or infinite value (entry " + std::to_string(i) + ")");
}

Snapshot read_file(const Ctx& c, hid_t file, SnapshotUnits declared) {
  Snapshot s;
  // Without particle groups the file is refused below for that, whatever its units.
  bool has_part_types = false;
  for (int t = 0; t < num_part_types; ++t) has_part_types = has_part_types || has_link(file, type_group(t));
  const UnitScale scale = read_units(c, file, declared, has_part_types, s.notes);
  const Cosmology cosmo = read_cosmology(c, file, s.notes);

  std::vector<double> mass_table(num_part_types, 0.0), header_count;
  if (has_link(file, "Header")) {
    Id h(c.id(H5Gopen2(file, "Header", H5P_DEFAULT), "cannot open group Header"), H5Gclose);
    if (has_attr(h, "NumFilesPerSnapshot")) {
      std::vector<double> nf = read_attr_doubles(c, h, "Header", "NumFilesPerSnapshot");
      if (!nf.empty() && nf[0] > 1)
        c.fail("multi-file snapshots are not supported (NumFilesPerSnapshot = " + std::to_string(int(nf[0])) + ")");
    }
    if (has_attr(h, "MassTable")) {
      mass_table = read_attr_doubles(c, h, "Header", "MassTable");
      mass_table.resize(num_part_types, 0.0);
    }
    if (has_attr(h, "NumPart_ThisFile")) header_count = read_attr_doubles(c, h, "Header", "NumPart_ThisFile");
    if (has_attr(h, "Time")) {
      std::vector<double> t = read_attr_doubles(c, h, "Header", "Time");
      if (t.size() != 1 || !std::isfinite(t[0])) c.fail("Header/Time is not one finite number");
      s.time = scale.time == 1 ? t[0] : t[0] * scale.time;
      if (cosmo.time_is_scale_factor) {
        s.time = 0;
        s.notes.push_back("Header/Time is the scale factor a = " + std::to_string(cosmo.a) + ": time set to 0");
      }
    }
  } else {
    s.notes.push_back("no Header group: particle counts taken from the datasets");
  }

  Particles& p = s.particles;
  auto scaled = [](std::vector<double>& v, double f) {
    if (f != 1)
      for (double& x : v) x *= f;
  };
  for (int t = 0; t < num_part_types; ++t) {
    const std::string name = type_group(t);
    const double expected = t < static_cast<int>(header_count.size()) ? header_count[t] : -1;
    if (!has_link(file, name)) {
      if (expected > 0) c.fail("Header/NumPart_ThisFile lists " + std::to_string(long(expected)) + " particles of type " +
                               std::to_string(t) + " but there is no group " + name);
      continue;
    }
    Id g(c.id(H5Gopen2(file, name.c_str(), H5P_DEFAULT), "cannot open group " + name), H5Gclose);
    hsize_t n = 0, m = 0;
    std::vector<double> pos = read_dataset<double>(c, g, name, "Coordinates", H5T_NATIVE_DOUBLE, 3, n);
    auto same = [&](const char* what) {
      if (m != n)
        c.fail("inconsistent dataset lengths in " + name + ": Coordinates has " + std::to_string(n) + ", " + what +
               " " + std::to_string(m));
    };
    std::vector<double> vel = read_dataset<double>(c, g, name, "Velocities", H5T_NATIVE_DOUBLE, 3, m);
    same("Velocities");
    std::vector<std::uint64_t> ids = read_dataset<std::uint64_t>(c, g, name, "ParticleIDs", H5T_NATIVE_UINT64, 1, m);
    same("ParticleIDs");
    if (expected >= 0 && expected != static_cast<double>(n))
      c.fail("Header/NumPart_ThisFile lists " + std::to_string(long(expected)) + " particles of type " +
             std::to_string(t) + " but " + name + "/Coordinates has " + std::to_string(n));
    if (n == 0) continue;

    std::vector<double> mass;
    if (has_link(g, "Masses")) {
      mass = read_dataset<double>(c, g, name, "Masses", H5T_NATIVE_DOUBLE, 1, m);
      same("Masses");
    } else if (mass_table[t] > 0) {
      mass.assign(n, cosmo.comoving ? mass_table[t] / cosmo.h : mass_table[t]);  // GADGET: MassTable per h
    } else {
      c.fail(name + " has no Masses dataset and Header/MassTable[" + std::to_string(t) + "] is 0");
    }

    std::vector<double> eps;
    const char* eps_name = has_link(g, "Softening") ? "Softening" : has_link(g, "Softenings") ? "Softenings" : nullptr;
    if (eps_name) {
      eps = read_dataset<double>(c, g, name, eps_name, H5T_NATIVE_DOUBLE, 1, m);
      same(eps_name);
    } else {
      double e = 0;
      std::string source;
      if (default_softening(c, file, t, cosmo, e, source)) {
        if (!(e >= 0) || !std::isfinite(e)) c.fail(source + " is not a softening length");
        s.notes.push_back(name + ": no Softening dataset; using " + source + " = " + std::to_string(e * scale.length) +
                          " kpc");
      } else {
        s.notes.push_back(name + ": no Softening dataset and no default in Parameters; softening set to 0");
      }
      eps.assign(n, e);
    }

    std::vector<Component> comp(n, static_cast<Component>(t));
    if (has_link(g, "ComponentID")) {
      std::vector<std::uint8_t> k = read_dataset<std::uint8_t>(c, g, name, "ComponentID", H5T_NATIVE_UINT8, 1, m);
      same("ComponentID");
      bool valid = true;
      for (std::uint8_t x : k) valid = valid && x < num_part_types;
      if (valid)
        for (hsize_t i = 0; i < n; ++i) comp[i] = static_cast<Component>(k[i]);
      else
        s.notes.push_back(name + "/ComponentID is not a GADGET type 0..5 (another code's meaning?): ignored");
    }

    // Comoving, per-h values made physical (factor 1 in a run that is not comoving).
    const double f_pos = physical_factor(c, g, name, "Coordinates", cosmo);
    const double f_vel = physical_factor(c, g, name, "Velocities", cosmo);
    const double f_mass = has_link(g, "Masses") ? physical_factor(c, g, name, "Masses", cosmo) : 1;
    const double f_eps = eps_name ? physical_factor(c, g, name, eps_name, cosmo) : 1;
    scaled(pos, scale.length * f_pos);
    scaled(vel, scale.velocity * f_vel);
    scaled(mass, scale.mass * f_mass);
    scaled(eps, scale.length * f_eps);
    require_finite(c, pos, name + "/Coordinates");
    require_finite(c, vel, name + "/Velocities");
    require_finite(c, mass, name + "/Masses");
    require_finite(c, eps, name + "/Softening");

    for (hsize_t i = 0; i < n; ++i) {
      p.push_back({pos[3 * i], pos[3 * i + 1], pos[3 * i + 2]}, {vel[3 * i], vel[3 * i + 1], vel[3 * i + 2]}, mass[i],
                  eps[i]);
      s.ids.push_back(ids[i]);
      s.components.push_back(comp[i]);
    }
  }
  if (p.size() == 0) c.fail("no particles (no non-empty PartType0..5 group)");
  if (cosmo.comoving)
    s.notes.push_back("comoving snapshot: values made physical with a = " + std::to_string(cosmo.a) + ", h = " +
                      std::to_string(cosmo.h) + " (peculiar velocities, no Hubble flow)");

  if (has_link(file, "Parameters")) {
    Id g(c.id(H5Gopen2(file, "Parameters", H5P_DEFAULT), "cannot open group Parameters"), H5Gclose);
    for (const std::string& key : attribute_names(g)) {
      std::string value;
      if (!is_reserved(key) && read_attr_text(c, g, "Parameters", key, value)) s.parameters.emplace_back(key, value);
    }
  }
  return s;
}

Id open_for_read(const Ctx& c, const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) c.fail(std::strerror(errno));
  if (S_ISDIR(st.st_mode)) c.fail("is a directory");
  if (::access(path.c_str(), R_OK) != 0) c.fail(std::strerror(errno));
  htri_t is_hdf5 = H5Fis_hdf5(path.c_str());
  if (is_hdf5 == 0) c.fail("not an HDF5 file");
  hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (is_hdf5 < 0 || f < 0) c.fail("the HDF5 file cannot be opened (truncated or corrupt?)");
  return Id(f, H5Fclose);
}

void write_file(const std::string& path, const Snapshot& s, const std::function<void(std::int64_t)>& extra,
                double mass_unit_msun) {
  static_assert(sizeof(hid_t) == sizeof(std::int64_t), "hid_t is passed as int64_t");
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // our one-line messages instead of HDF5's stack
  const Ctx c{"cannot write snapshot '" + path + "'"};
  validate(c, s);
  // The in-memory file is named like a temporary one (HDF5 wants a name, never opens it).
  const std::vector<unsigned char> image = build_image(c, temporary_beside(path), s, extra, mass_unit_msun);
  try {
    write_file_atomically(path, image.data(), image.size());
  } catch (const std::runtime_error& e) {
    c.fail(e.what());
  }
}

}  // namespace

namespace detail {

void write_snapshot_with(const std::string& path, const Snapshot& s, const std::function<void(std::int64_t)>& extra) {
  write_file(path, s, extra, checkpoint_mass_unit_msun);
}

}  // namespace detail

void write_snapshot(const std::string& path, const Snapshot& s) {
  write_file(path, s, nullptr, snapshot_mass_unit_msun);
}

const char* snapshot_units_name(SnapshotUnits u) {
  switch (u) {
    case SnapshotUnits::gadget: return "gadget";
    case SnapshotUnits::msun: return "msun";
    case SnapshotUnits::from_file: break;
  }
  return "from_file";
}

Snapshot read_snapshot(const std::string& path, SnapshotUnits declared) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const Ctx c{"cannot read snapshot '" + path + "'"};
  Id file = open_for_read(c, path);
  return read_file(c, file, declared);
}

}  // namespace gcstream::io
