#pragma once
// Stable run names and derived seeds: a re-planned suite gives every run the same
// name and the same seed, whatever the order of its grid.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace gcstream::suite {

// The label of one grid value: Subhalo:model -> "SCu"; other keys -> the key without
// '_' and the value, reals with at least one decimal ("rp0.5", "rp1.0", "vt-19.6").
std::string value_label(const std::string& name, const std::string& value);

// The run name: the labels of its grid values joined by '_' ("SCu_rp0.5_vt-19.6");
// characters outside [A-Za-z0-9.+-] become '_'.
std::string run_name(const std::vector<std::pair<std::string, std::string>>& parameters);

// Seed:value of a run: FNV-1a of "SEED/NAME", in [1, 2^31 - 1].
std::int64_t derived_seed(std::int64_t suite_seed, const std::string& name);

}  // namespace gcstream::suite
