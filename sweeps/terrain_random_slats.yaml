# Terrain sweep (issue #18 item 5, docs/sweeps.md): random_slats.yaml (12 loose slats over
# x in [0.5, 3] m, walked blind at 0.6 m/s on the estimate) with a random slat layout seed and
# sensor-noise seed per trial; the scenario's own trial set of 10 seeds is replaced by the
# draws. Pass: random_slats.yaml's (crosses the slat field + 0.5 m without a fall).
#   hector sweep sweeps/terrain_random_slats.yaml --out out/terrain_random_slats --jobs 2
name: terrain_random_slats
base: ../scenarios/random_slats.yaml
trials: 200
seed: 1
timeout_s: 900
draws:
  - {key: terrain.random_seed, integer: [0, 1000000]}
  - {key: sim.seed, integer: [1, 1000000]}
bins:
  - {value: terrain.random_seed, edges: [0, 250000, 500000, 750000, 1000000]}
