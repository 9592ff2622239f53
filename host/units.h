#pragma once
// The engine's unit system (docs/physics.md#units): kpc, km/s, Msun.

namespace gcstream::units {

// G in kpc (km/s)^2 / Msun (CODATA 2018 G, IAU nominal solar mass, IAU kpc).
inline constexpr double G = 4.300917e-6;
// One internal time unit, kpc / (km/s), in Gyr and Myr.
inline constexpr double time_unit_gyr = 0.977792;
inline constexpr double time_unit_myr = 977.792;
// GADGET-style unit names in cgs, for snapshot headers.
inline constexpr double length_in_cm = 3.085677581491367e21;
inline constexpr double mass_in_g = 1.988409870698051e33;
inline constexpr double velocity_in_cm_per_s = 1.0e5;

}  // namespace gcstream::units
