#include "config/subhalo_presets.h"

#include <stdexcept>

namespace gcstream::config {

const std::vector<SubhaloPreset>& subhalo_presets() {
  static const std::vector<SubhaloPreset> presets{
      {"SCu", "small cuspy", 1e8, 0.75, 1},
      {"SCo", "small cored", 1e8, 0.75, 0},
      {"LCu", "large cuspy", 1e9, 1.60, 1},
      {"LCo", "large cored", 1e9, 1.60, 0},
  };
  return presets;
}

const SubhaloPreset& subhalo_preset(const std::string& name) {
  std::string valid;
  for (const auto& p : subhalo_presets()) {
    if (p.name == name) return p;
    valid += (valid.empty() ? "" : ", ") + p.name;
  }
  throw std::invalid_argument("unknown subhalo model '" + name + "' (valid: " + valid + ")");
}

namespace {

// A run of launches that share a sense, from the printed |v_t| and |L0/Lcirc| lists.
std::vector<Table1Launch> launches(Sense sense, std::vector<double> v_t, std::vector<double> ratio) {
  std::vector<Table1Launch> out;
  for (std::size_t i = 0; i < v_t.size(); ++i) out.push_back({v_t[i], sense, ratio.at(i)});
  return out;
}

std::vector<Table1Launch> concat(std::vector<Table1Launch> a, const std::vector<Table1Launch>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

}  // namespace

// Transcribed from the LaTeX of Table 1 (tab:parameters). Where a row mixes senses the
// paper prints e.g. "-40.1, -41.1, +-42.1, +-43.0, 44.0, 45.0, 46.0": kept as printed.
const std::vector<Table1Row>& table1_rows() {
  using S = Sense;
  static const std::vector<Table1Row> rows{
      {"SCu", 0.5, 11.5, 7.3, launches(S::Both, {17.6, 18.6, 19.6, 20.5}, {1.5, 1.6, 1.7, 1.8})},
      {"SCu", 1.0, 11.6, 6.5,
       concat(launches(S::Both, {9.8, 10.8, 11.7, 12.7, 13.7, 14.7}, {0.8, 0.9, 1.0, 1.1, 1.2, 1.3}),
              launches(S::Prograde, {15.6}, {1.4}))},
      {"SCo", 0.5, 7.3, 5.7, launches(S::Both, {7.8, 8.8, 9.8, 10.8, 11.7}, {1.1, 1.2, 1.3, 1.5, 1.6})},
      {"SCo", 1.0, 8.8, 5.5,
       launches(S::Both, {1.0, 2.0, 2.9, 3.9, 4.9, 5.9, 6.8}, {0.1, 0.2, 0.3, 0.4, 0.6, 0.7, 0.8})},
      {"LCu", 0.5, 21.6, 16.6, launches(S::Both, {48.9, 49.9, 50.9, 51.8}, {2.2, 2.3, 2.4, 2.4})},
      {"LCu", 1.0, 24.7, 16.0,
       concat(concat(launches(S::Retrograde, {40.1, 41.1}, {1.6, 1.6}), launches(S::Both, {42.1, 43.0}, {1.7, 1.7})),
              launches(S::Prograde, {44.0, 45.0, 46.0}, {1.8, 1.8, 1.9}))},
      {"LCo", 0.5, 10.5, 12.0,
       launches(S::Both, {14.7, 15.7, 16.7, 17.6, 18.6, 19.6, 20.5, 21.5, 22.5, 23.5, 24.5},
                {1.4, 1.5, 1.6, 1.7, 1.8, 1.9, 1.9, 2.0, 2.1, 2.2, 2.3})},
      {"LCo", 1.0, 15.3, 12.4,
       launches(S::Both, {13.7, 14.7, 15.6, 16.6, 17.6, 18.6, 19.6, 20.5, 21.5, 22.5},
                {0.9, 1.0, 1.0, 1.1, 1.2, 1.2, 1.3, 1.3, 1.4, 1.5})},
  };
  return rows;
}

}  // namespace gcstream::config
