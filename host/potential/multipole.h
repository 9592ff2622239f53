#pragma once
#include <string>
#include <vector>

#include "potential/potential.h"

namespace gcstream::potential {

// Radial grid and angular resolution of a multipole expansion.
struct MultipoleGrid {
  std::size_t n_radial = 241;  // logarithmic nodes from r_min to r_max (GalPot: 201 from 1e-4 to 1e3)
  double r_min = 1e-4;         // kpc
  double r_max = 1e4;          // kpc; far enough that a cut-off halo has no mass beyond
  int l_max = 80;              // even; GalPot's default
  int angular_points = 0;      // Gauss points in cos(theta) on [0, 1]; 0: 2 l_max + 40
  int radial_points = 8;       // Gauss points per radial interval for the radial integrals
};

// The potential of any Density that is axisymmetric and symmetric about z = 0 (or
// spherical), expanded in even Legendre polynomials: Phi(r, theta) = sum_l Phi_l(r) P_l(cos theta).
// Each Phi_l is solved on the logarithmic grid from the exact radial Green's function
// integrals; between nodes it is a quintic Hermite interpolant in ln r (values, first
// and second derivatives, the latter from the radial Poisson equation). Inside r_min
// the l = 0 term continues as a uniform-density core and higher terms as r^l; outside
// r_max as vacuum. density() returns the density that was expanded. A density of
// another symmetry is refused (std::invalid_argument naming it).
class Multipole final : public Potential {
 public:
  Multipole(DensityPtr rho, MultipoleGrid grid, double G, std::string label = "multipole");

  std::string name() const override { return label_; }
  const MultipoleGrid& grid() const { return grid_; }
  Symmetry symmetry() const override { return Symmetry::axisymmetric; }

  // Phi at spherical radius r and x = cos(theta); optionally dPhi/dr, dPhi/dx and
  // d2Phi/dr dx (the last one for interpolation tables).
  double eval_polar(double r, double x, double* dphi_dr, double* dphi_dx, double* d2phi_drdx = nullptr) const;

 protected:
  double eval_impl(const Vec3& x, Vec3* acc) const override;
  double density_impl(const Vec3& x) const override { return rho_->density(x); }

 private:
  // Phi_l and its derivatives in u = ln r at one node, for every even l.
  struct Node {
    std::vector<double> f, fu, fuu;
  };
  void solve(double G);
  std::vector<double> density_moments(double r) const;  // rho_l(r) for even l

  DensityPtr rho_;
  MultipoleGrid grid_;
  std::string label_;
  std::vector<double> u_;  // ln r of the nodes
  std::vector<Node> nodes_;
  std::vector<double> ang_x_, ang_w_;
  double du_ = 0;
};

}  // namespace gcstream::potential
