#pragma once
#include <string>
#include <vector>

namespace gcstream::potential {

// One exponential disk of a GalPot model (docs/physics.md#host-galaxy):
// Sigma(R) = sigma0 exp(-r_hole/R - R/r_d + eps cos(R/r_d)); vertical profile
// exp(-|z|/z_d)/(2 z_d) for z_d > 0, sech^2(z/(2|z_d|))/(4|z_d|) for z_d < 0, a thin
// sheet for z_d = 0.
struct DiskParams {
  double sigma0 = 0;  // Msun/kpc^2
  double r_d = 1;     // kpc
  double z_d = 0;     // kpc
  double r_hole = 0;  // kpc
  double eps = 0;
};

// One spheroid: rho = rho0 (m/r0)^-gamma (1 + m/r0)^(gamma-beta) exp(-(m/r_cut)^2),
// m = sqrt(R^2 + z^2/q^2); r_cut = 0 means no cut-off.
struct SpheroidParams {
  double rho0 = 0;  // Msun/kpc^3
  double q = 1;
  double gamma = 0;
  double beta = 3;
  double r0 = 1;     // kpc
  double r_cut = 0;  // kpc
};

struct GalPotParams {
  std::vector<DiskParams> disks;
  std::vector<SpheroidParams> spheroids;
  std::string source;  // file name, or "built-in DB98 model 1"
};

// Dehnen & Binney (1998) mass model 1, as NEMO's data/GalPot/pot.1 stores it.
GalPotParams db98_model1();

// Reads GalPot's plain-text format: the number of disks, one line per disk
// (Sigma0 R_d z_d R_hole eps), the number of spheroids, one line per spheroid
// (rho0 q gamma beta r0 r_cut). Errors name the file, the line and the problem.
GalPotParams read_galpot_file(const std::string& path);
GalPotParams parse_galpot(const std::string& text, const std::string& source_name);

// Throws std::invalid_argument naming `where` if a parameter is impossible.
void validate(const DiskParams& d, const std::string& where);
void validate(const SpheroidParams& s, const std::string& where);

}  // namespace gcstream::potential
