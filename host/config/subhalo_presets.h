#pragma once
// The paper's four subhalo models (docs/physics.md#subhalo-presets) and its Table 1 (#table1):
// the GC launch radii r_p, the printed v_circ(r_p) and sigma_r(r_p), and the grid of
// tangential launch speeds v_t with the printed L0/Lcirc.
#include <string>
#include <vector>

namespace gcstream::config {

struct SubhaloPreset {
  std::string name;         // "SCu", "SCo", "LCu", "LCo" (case-sensitive)
  std::string description;  // "small cuspy", ...
  double M0 = 0;            // Dehnen mass, Msun
  double r0 = 0;            // Dehnen scale radius, kpc
  double gamma = 0;         // inner slope: 1 cuspy (Hernquist), 0 cored
  double particle_mass = 750;  // Msun (paper Sec. 3.4)
  double softening = 0.02;     // kpc
};

const std::vector<SubhaloPreset>& subhalo_presets();
// Throws std::invalid_argument naming the valid models for an unknown name.
const SubhaloPreset& subhalo_preset(const std::string& name);

// Which senses of a printed |v_t| were run: "+-17.6" (both), "15.6" (prograde only) or
// "-40.1" (retrograde only); v_t > 0 is prograde (docs/physics.md#orbits).
enum class Sense { Both, Prograde, Retrograde };

struct Table1Launch {
  double v_t;             // |v_t| as printed, km/s
  Sense sense;
  double L0_over_Lcirc;   // |L0/Lcirc| as printed
};

// One (model, r_p) row of Table 1, values exactly as printed (0.1 precision). The
// printed v_t form a grid of 1 kpc/Gyr = 0.977792 km/s steps (the paper's "intervals of
// ~1 km/s"): 50 of the 55 are n * 0.977792 rounded, n an integer, the other five 0.1
// higher; each row keeps its printed list. The printed v_circ and sigma_r are the
// closed forms times 0.977792 (see tests/ic/test_table1.cpp), L0/Lcirc is v_t over the
// printed v_circ.
struct Table1Row {
  std::string model;
  double r_p;           // kpc
  double v_circ;        // km/s, printed v_circ(r_p)
  double sigma_r;       // km/s, printed "v_r^2 bar (r_p)" column (a dispersion in km/s)
  std::vector<Table1Launch> launches;
};

// The eight rows in the paper's order (SCu, SCo, LCu, LCo; r_p = 0.5, 1.0).
const std::vector<Table1Row>& table1_rows();

}  // namespace gcstream::config
