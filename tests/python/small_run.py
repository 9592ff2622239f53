"""The small subhalo + stellar halo + GC system that the tests in tests/python write
with `gcstream ic` and `gcstream run` (1496 particles, 20 Myr, a few seconds)."""
import os
import subprocess

CONFIG = """\
HostGalaxy:
  model: DB98
Subhalo:
  model: SCu
  particle_mass: 2e5
  softening: 0.02
  mass_fraction: 0.995
StellarHalo:
  enabled: true
  mass: 1e5
  r0: 0.5
  particle_mass: 200
  softening: 0.004
Cluster:
  enabled: true
  W0: 2.5
  tidal_radius: 0.1
  mass: 5e4
  particle_mass: 100
  softening: 0.002
  r_p: 0.5
  v_t: -19.6
Orbit:
  radius: 60
  eccentricity: 0
Integration:
  t_end: 0.02
  dt_max: 1.0
  fixed_step: true
Gravity:
  solver: direct
Output:
  snapshot_interval: 0.01
  diagnostics_interval: 10
Seed:
  value: 1
"""


def write_inputs(exe, directory, run=True):
    """Writes directory/small.yaml, directory/ic.hdf5 and (run) the run directory/run."""
    config = os.path.join(directory, "small.yaml")
    with open(config, "w") as f:
        f.write(CONFIG)
    env = dict(os.environ, POCL_SIGFPE_HANDLER="0")
    commands = [[exe, "ic", config, "--out", os.path.join(directory, "ic.hdf5")]]
    if run:
        commands.append([exe, "run", config, "--out", os.path.join(directory, "run")])
    for cmd in commands:
        r = subprocess.run(cmd, env=env, capture_output=True, text=True, timeout=300)
        if r.returncode != 0:
            raise RuntimeError(f"{' '.join(cmd)} failed: {r.stderr.strip()}")
