"""Writes a batch of `railwear contact` cases for timing and profiling the batch figure.

Usage: python3 tools/contact_batch.py N OUT.json [--hertz]

Default: N cases on the coupled run's contact grid (21 x 21 elements of 0.8 mm, the gap
a1 x^2 + b1 y^2 of the contact bench, a1 = 1/0.92, b1 = 1/0.6 1/m, given as "gap"), all with
the same grid and material, loads 60-66 kN and five creepage sets (one of them full slip).
--hertz: the fixture's case (tests/fixtures/contact_case.json, the grid 1.1 times the Hertz
ellipse) with loads 50-88 kN, so each load has its own grid. See docs/performance.md, section
Rolling contact.
"""
import json
import sys

CREEPAGES = [(1e-3, 0.0, 0.0), (1e-3, -5e-4, 0.3), (3e-3, 1e-3, 1.0), (5e-4, 2e-4, -0.2),
             (2e-3, 0.0, 0.5)]
MATERIAL = {"shear_modulus": 8.0769e10, "poisson": 0.3}


def gap_cases(n):
    nx = ny = 21
    d = 0.8e-3
    a1, b1 = 1 / 0.92, 1 / 0.6
    h = [a1 * ((i + 0.5 - nx / 2) * d) ** 2 + b1 * ((j + 0.5 - ny / 2) * d) ** 2
         for j in range(ny) for i in range(nx)]
    cases = []
    for k in range(n):
        xi, eta, phi = CREEPAGES[k % len(CREEPAGES)]
        cases.append({
            "normal_force": 60e3 + 1e3 * (k % 7),
            "creepage": {"longitudinal": xi, "lateral": eta, "spin": phi},
            "friction": {"static": 0.3, "kinetic": 0.3},
            "material": MATERIAL,
            "geometry": {"gap": {"dx": d, "dy": d, "nx": nx, "ny": ny, "h": h}},
            "rolling": {"speed": 30.0, "mode": "steady"},
        })
    return cases


def hertz_cases(n):
    return [{
        "normal_force": 50e3 + 2e3 * (k % 20),
        "creepage": {"longitudinal": 1e-3, "lateral": -2e-4 * (k % 3), "spin": 0.1 * (k % 4)},
        "friction": {"static": 0.3, "kinetic": 0.3},
        "material": MATERIAL,
        "geometry": {"hertz": {"a1": 1.0870, "b1": 1.6667}},
        "grid": {"nx": 21, "ny": 21, "scale": 1.1},
        "rolling": {"speed": 30.0, "mode": "steady"},
    } for k in range(n)]


def main():
    args = [a for a in sys.argv[1:] if a != "--hertz"]
    if len(args) != 2 or not args[0].isdigit() or int(args[0]) < 1:
        sys.exit(__doc__)
    n = int(args[0])
    cases = hertz_cases(n) if "--hertz" in sys.argv else gap_cases(n)
    with open(args[1], "w") as f:
        json.dump(cases, f)


if __name__ == "__main__":
    main()
