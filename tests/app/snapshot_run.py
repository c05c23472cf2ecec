"""The small fixed-seed run with snapshots that the file-format tests (export_formats.py,
h5md_mdanalysis.py) read: free cooling at r = 0.8 from an elastic equilibration to tau = 5, T on
a tau grid of step 1, snapshots at the given production tau."""


def write_config(path, *, N, seed, tau_max, snapshots, realisations=1, d=3, observables=("time", "temperature")):
    """Writes the run's configuration to `path` (tau_max a whole number of collisions per particle)."""
    with open(path, "w") as f:
        f.write(f"""
[system]
d = {d}
N = {N}
n = 0.05
seed = {seed}
[equilibration]
tau = 5.0
[production]
r = 0.8
tau_max = {float(tau_max)}
[sampling]
observables = [{", ".join(f'"{o}"' for o in observables)}]
tau_w = []
[sampling.tau]
spacing = "linear"
start = 0.0
points = {int(tau_max) + 1}
[ensemble]
realisations = {realisations}
[output]
snapshots = [{", ".join(str(float(s)) for s in snapshots)}]
""")
