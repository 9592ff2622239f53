#pragma once
#include <array>
#include <vector>

#include "potential/galpot.h"

namespace gcstream::potential {

// Resolution of the table the device evaluates the host field from.
struct FieldTableGrid {
  // 501 x 97 nodes: 2.7e-6 worst relative acceleration error against the host GalPot
  // over 0.1-200 kpc for DB98 (theta resolution dominates; 49 theta nodes give 1.9e-5).
  std::size_t n_u = 501;     // nodes in ln r
  std::size_t n_theta = 97;  // nodes in theta from the pole (0) to the plane (pi/2)
  double r_min = 1e-3;       // kpc; inside, the innermost cell is extended
  double r_max = 1e4;        // kpc; outside, a point-mass field with the same Phi
};

// The compact form of an axisymmetric, z-symmetric host model that the device kernel
// (kernels/host_field.cl) evaluates: its smooth part as a bicubic Hermite table in
// (u = ln r, theta) holding (Phi, dPhi/du, dPhi/dtheta, d2Phi/du dtheta) per node, and
// its disks as closed-form ansatz parameters (see DiskAnsatz). One contract for every
// model: any other axisymmetric potential is a table of the whole field with no disks.
struct FieldTable {
  FieldTableGrid grid;
  double u0 = 0, du = 0, dtheta = 0;
  std::vector<std::array<double, 4>> nodes;  // [k * n_theta + j]
  double phi_far = 0;                        // Phi of the smooth part at r_max
  std::vector<DiskParams> disks;
  double G = units::G;

  // Any potential that is axisymmetric about z and symmetric in z = 0 (or spherical):
  // a GalPot as from_galpot (its thin disks in closed form), any other as
  // from_axisymmetric. Throws std::invalid_argument naming the potential for one that
  // declares neither symmetry (Potential::symmetry()).
  static FieldTable from_potential(const Potential& potential, const FieldTableGrid& grid = {});
  // GalPot: the residual multipole tabulated, the disks passed on.
  static FieldTable from_galpot(const GalPot& galpot, const FieldTableGrid& grid = {});
  // The whole field tabulated from the potential's own values and forces (the cross
  // derivative by a fourth-order difference of the forces in theta); no disks.
  static FieldTable from_axisymmetric(const Potential& potential, const FieldTableGrid& grid = {});
};

}  // namespace gcstream::potential
