"""The three studies of Jin et al. (2009) through the RailWear FMU: tables and plots.

Usage:  python tools/paper_study.py [--out DIR] [--quick] [--fmu PATH] [--workers N]
                                   [--profiles both|paper|en]
                                   [--irregularity SPECTRUM [--seeds N]]

Studies (Jin X., Xiao X., Wen Z., Guo J., Zhu M., Tribology International 42 (2009) 475-490):
  speed           v = 80, 100, 120 km/h at h_t = 100 mm, rail cant 1:40 (its Table 1, Figs. 16-18)
  superelevation  h_t = 100, 120, 140 mm at 1:40, at 120 km/h (the paper's text) and at
                  100 km/h (its captions of Figs. 19a-21a)
  cant            1/40, 1/30, 1/20 at 120 km/h and 120 mm (its Table 2, Figs. 19b-22)
Profiles (--profiles): `paper` runs the paper's own pair, LM wheels (built from approximate
public figures) on CHN60 rails with the Chinese placement (gauge point 16 mm below the rail top,
back-to-back 1353 mm); `en` runs S1002 on 60E1 (EN placement: 14 mm, 1360 mm); `both` (default)
runs both, and the tables put each pair's values beside the paper's.
Every case is one FMU instance (fmpy) in a process pool. Values are taken at the analysis
section, the middle of the circle (the paper's Fig. 15): the FMU's held `wheel[k].analysis.*`
outputs where it has them, the others interpolated where `position` passes the section.
Outputs the FMU does not declare are reported as missing, never invented.
--irregularity SPECTRUM repeats every case on a track with an irregularity of that spectrum
(the FMU's track.irregularity_spectrum: fra1 .. fra6, german_low, german_high), once per seed
1 .. N (--seeds, default 5; track.irregularity_seed); the tables then hold the mean over the
seeds that ran, and the *_spread tables the sample standard deviation (with the seeds counted).
Without it (the default) the track is the paper's ideal one and nothing changes.

Writes to DIR (default paper_study/): table1_speed.{md,csv}, table2_cant.{md,csv},
table_superelevation.{md,csv}, cases.csv (every value of every case), fig16-18 (fields of
wheel 1, when the FMU writes a fields file), fig19-21 (normal load, max pressure, wear volume
against super-elevation and cant), fig22 (wear across the rail tops), and summary.md.
"""
import argparse
import concurrent.futures
import csv
import itertools
import json
import math
import os
import pathlib
import sys
import time

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import sweep  # noqa: E402  (tools/sweep.py: one case through the FMU, the variable checks)

KMH = 1 / 3.6

# (row label, quantity, paper unit, factor SI -> paper unit, SI units the FMU may declare for it
#  (m3/m is m2; dimensionless may be "1" or none), per "wheel" or "wheelset").
ROWS = [
    ("Normal load", "normal_load", "kN", 1e-3, ("N",), "wheel"),
    ("Lateral creep force", "lateral_creep_force", "kN", 1e-3, ("N",), "wheel"),
    ("Longitudinal creep force", "longitudinal_creep_force", "kN", 1e-3, ("N",), "wheel"),
    ("Maximum normal pressure", "max_pressure", "MPa", 1e-6, ("Pa",), "wheel"),
    ("Maximum lateral traction", "max_lateral_traction", "MPa", 1e-6, ("Pa",), "wheel"),
    ("Maximum longitudinal traction", "max_longitudinal_traction", "MPa", 1e-6, ("Pa",), "wheel"),
    ("Wear volume", "wear_volume", "mm3/mm", 1e6, ("m3/m", "m2"), "wheel"),
    ("Contact area", "contact_area", "mm2", 1e6, ("m2",), "wheel"),
    ("Stick area", "stick_area", "mm2", 1e6, ("m2",), "wheel"),
    ("Slip area", "slip_area", "mm2", 1e6, ("m2",), "wheel"),
    ("Lateral creepage", "creepage_lateral", "1", 1.0, ("1",), "wheel"),
    ("Longitudinal creepage", "creepage_longitudinal", "1", 1.0, ("1",), "wheel"),
    ("Spin creepage", "creepage_spin", "1/m", 1.0, ("1/m", "rad/m"), "wheel"),
    ("Wheelset center lateral displacement", "lateral_displacement", "mm", 1e3, ("m",), "wheelset"),
    ("Wheelset attack angle", "attack_angle", "deg", 180 / math.pi, ("rad",), "wheelset"),
]

# Table 1 of Jin et al. (2009), p. 482: alpha_t = 1/40, h_t = 100 mm; columns v = 80, 100,
# 120 km/h; per wheel 1-4 (wheelsets 1, 2 for the last two rows). Paper units as in ROWS.
PAPER_TABLE1 = {
    "normal_load": [[55.2, 60.4, 66.8], [57.2, 52.0, 45.8], [56.9, 63.4, 70.7], [54.9, 49.0, 41.9]],
    "lateral_creep_force": [[-5.7, -4.7, -2.6], [-8.6, -4.9, -1.7], [9.6, 7.1, 13.3], [3.2, 6.1, 8.9]],
    "longitudinal_creep_force": [[15.5, 16.6, 19.2], [-13.9, -14.7, -13.6], [-2.7, -2.0, 0.6],
                                 [3.1, 2.3, -0.79]],
    "max_pressure": [[882.2, 1459.1, 994.9], [710.2, 710.2, 645.9], [1028.8, 1028.9, 718.1],
                     [1017.4, 1017.4, 716.4]],
    "max_lateral_traction": [[105.9, 132.6, 65.5], [120.3, 59.4, 34.3], [259.6, 197.2, 199.2],
                             [126.4, 218.1, 203.0]],
    "max_longitudinal_traction": [[242.5, 417.2, 297.1], [176.0, 148.0, 190.7], [76.5, 50.0, 19.9],
                                  [123.7, 90.2, 17.2]],
    "wear_volume": [[0.00781, 0.00688, 0.00705], [0.00481, 0.00502, 0.00613],
                    [0.00144, 5.49e-4, 0.00201], [1.72e-4, 5.09e-4, 0.00136]],
    "lateral_displacement": [[-6.650, -7.024, -8.052], [0.080, -4.027, -6.243]],
    "attack_angle": [[0.085, 0.058, 0.028], [-0.020, -0.048, -0.087]],
}
# The contact, stick and slip areas of wheel 1 from the paper's text on Fig. 18 (p. 483), mm2.
PAPER_TABLE1_WHEEL1_AREAS = {"contact_area": [94.4, 72.8, 103.2], "stick_area": [0.0, 11.2, 9.6],
                             "slip_area": [94.4, 61.6, 93.6]}

# Table 2 of Jin et al. (2009), p. 485: h_t = 120 mm, v = 120 km/h; columns 1/40, 1/30, 1/20.
PAPER_TABLE2 = {
    "creepage_lateral": [[5.74e-4, 6.39e-4, 0.00187], [6.04e-4, 6.61e-4, 0.00206],
                         [-0.00129, -0.00128, -9.07e-4], [-0.0013, -0.00129, -9.38e-4]],
    "creepage_longitudinal": [[-0.00321, -0.00286, -6e-6], [0.00337, 0.00342, 0.01103],
                              [7.3e-5, -1.9e-5, -1e-6], [-1.12e-4, 2.8e-5, 0.00709]],
    "lateral_displacement": [[-8.09, -7.83, -7.65], [-6.28, -5.625, -5.66]],
    "attack_angle": [[0.028, 0.0374, 0.0345], [-0.087, -0.0743, -0.0749]],
}

ROUTE_MARGIN = 1.0  # m run past the end of the route (see run_all)
# --irregularity: the FMU's spectrum names (track.irregularity_spectrum; "none" is the default).
SPECTRA = ["fra1", "fra2", "fra3", "fra4", "fra5", "fra6", "german_low", "german_high"]
# --profiles: (label, wheel_profile, rail_profile); the FMU places each pair as its practice says.
PAIRS = {"paper": ("LM/CHN60", "LM", "CHN60"), "en": ("S1002/60E1", "S1002", "60E1")}
PROFILE_CHOICES = {"paper": ["paper"], "en": ["en"], "both": ["paper", "en"]}
SPEEDS_KMH = [80, 100, 120]
SUPERELEVATIONS = [0.100, 0.120, 0.140]
CANTS = [("1/40", 1 / 40), ("1/30", 1 / 30), ("1/20", 1 / 20)]

# --quick: a short curve and a light track model, for tests (only parameters the FMU has).
QUICK = {"curve.tangent_length": 5.0, "curve.transition_length": 20.0, "curve.circle_length": 20.0,
         "track.modes": 4, "track.flexible": False, "wear.passes": 1,
         "contact.sample_spacing": 0.5, "contact.analysis_sample_spacing": 0.05}


def case_id(v_kmh, h, cant_text, pair="paper"):
    return f"v{v_kmh:g}_h{h * 1000:g}_cant{cant_text.replace('/', '-')}_{PAIRS[pair][1]}-{PAIRS[pair][2]}"


def studies(pair="paper"):
    """{study: [(column label, case id, (v km/h, h_t m, cant text, cant))]} of the paper, for one
    profile pair (a key of PAIRS)."""
    def c(v, h, ct, cv):
        return case_id(v, h, ct, pair), (v, h, ct, cv)
    return {
        "speed": [(f"v = {v} km/h", *c(v, 0.1, "1/40", 1 / 40)) for v in SPEEDS_KMH],
        "superelevation_v120": [(f"h_t = {h * 1e3:g} mm, 120 km/h", *c(120, h, "1/40", 1 / 40))
                                for h in SUPERELEVATIONS],
        "superelevation_v100": [(f"h_t = {h * 1e3:g} mm, 100 km/h", *c(100, h, "1/40", 1 / 40))
                                for h in SUPERELEVATIONS],
        "cant": [(f"cant {ct}", *c(120, 0.12, ct, cv)) for ct, cv in CANTS],
    }


def fields_path(out, cid):
    return str((out / "fields" / f"{cid}.csv").resolve())


def case_start_values(variables, spec, quick, fields_file, pair="paper"):
    """The FMU start values of one case (the --quick reductions the FMU knows of)."""
    v, h, _ct, cant = spec
    sv = {"speed": v * KMH, "superelevation": h, "rail_cant": cant}
    if "wheel_profile" in variables:
        sv["wheel_profile"], sv["rail_profile"] = PAIRS[pair][1], PAIRS[pair][2]
    if "wear.passes" in variables:
        sv["wear.passes"] = 1  # the paper's tables are of one passage
    if quick:
        sv.update({n: x for n, x in QUICK.items() if n in variables})
    if fields_file and "fields_file" in variables:
        sv["fields_file"] = fields_file
        if "fields_wheel" in variables:
            sv["fields_wheel"] = 1
    return sv


def wanted_outputs(variables):
    """Every per-wheel / per-wheelset quantity of ROWS and the rail wear profiles the FMU has."""
    names = [f"wheel[{k}].{q}" for _, q, *_r, kind in ROWS if kind == "wheel" for k in range(1, 5)]
    names += [f"wheelset[{i}].{q}" for _, q, *_r, kind in ROWS if kind == "wheelset" for i in (1, 2)]
    rails = [n for n in variables if n.startswith("rail[") and (".wear_depth[" in n or ".wear_y[" in n)]
    return [n for n in names if n in variables or sweep.analysis_name(n) in variables] + rails


def run_all(fmu, variables, out, quick, workers, pairs=("paper",), irregularity=None):
    """{case id: row} of every distinct case of the studies for each profile pair, run in a
    pool of `workers`. The contact fields (Figs. 16-18) are written for the first pair.
    With `irregularity` = (spectrum, seeds): {(case id, seed): row} for seeds 1 .. seeds (the
    fields of seed 1 only)."""
    specs = {}
    for pair in pairs:
        for cols in studies(pair).values():
            for _label, cid, spec in cols:
                specs[cid] = (spec, pair)
    outputs = wanted_outputs(variables)
    seeds = [None] if irregularity is None else list(range(1, irregularity[1] + 1))
    jobs = {}
    for (cid, (spec, pair)), seed in itertools.product(specs.items(), seeds):
        first = pair == pairs[0] and seed in (None, 1)
        ff = fields_path(out, cid) if first and spec[1] == 0.1 and spec[2] == "1/40" else None
        sv = case_start_values(variables, spec, quick, ff, pair)
        if seed is not None:
            sv["track.irregularity_spectrum"] = irregularity[0]
            sv["track.irregularity_seed"] = seed
            cid = (cid, seed)
        mid = sweep.route_distance(sv, variables, "mid")
        # 1 m past the end of the route: the FMU commits a pass's rail wear once the vehicle
        # has left the route (at exactly route / speed, wear.pass_count is still 0).
        stop = (sweep.route_distance(sv, variables, "route") + ROUTE_MARGIN) / sv["speed"]
        jobs[cid] = (str(fmu), sv, outputs, stop, True, None, mid)
    (out / "fields").mkdir(parents=True, exist_ok=True)
    rows = {}
    if workers == 1:
        for cid, job in jobs.items():
            rows[cid] = sweep.run_case(*job)
    else:
        with concurrent.futures.ProcessPoolExecutor(max_workers=workers) as pool:
            futs = {cid: pool.submit(sweep.run_case, *job) for cid, job in jobs.items()}
            for cid, f in futs.items():
                try:
                    rows[cid] = f.result()
                except Exception as e:  # the worker process died (a crash inside the FMU)
                    rows[cid] = dict(jobs[cid][1], error=f"worker process failed: {e!r}",
                                     wall_time_s=math.nan)
    for cid, r in rows.items():
        status = f"failed: {r['error']}" if r["error"] else "done"
        label = cid if isinstance(cid, str) else f"{cid[0]} seed {cid[1]}"
        print(f"paper_study: case {label} {status}", file=sys.stderr)
    return rows


def over_seeds(rows):
    """{(case id, seed): row} -> ({case id: mean row}, {case id: spread row}): per numeric value,
    the mean over the seeds whose run succeeded and the sample standard deviation (NaN for one
    seed); `seeds` counts them, `error` is set when none ran."""
    by_case = {}
    for (cid, _seed), r in rows.items():
        by_case.setdefault(cid, []).append(r)
    mean, spread = {}, {}
    for cid, rs in by_case.items():
        ok = [r for r in rs if not r.get("error")]
        names = sorted({n for r in ok for n, x in r.items()
                        if isinstance(x, (int, float)) and not isinstance(x, bool)})
        m, d = {}, {}
        for n in names:
            xs = [float(r[n]) for r in ok if isinstance(r.get(n), (int, float))]
            mu = sum(xs) / len(xs)
            m[n] = mu
            d[n] = math.sqrt(sum((x - mu) ** 2 for x in xs) / (len(xs) - 1)) if len(xs) > 1 else math.nan
        errors = [f"seed {seed}: {r['error']}" for (c, seed), r in rows.items() if c == cid and r.get("error")]
        err = None if ok else "; ".join(errors)
        for row in (m, d):
            row.update(seeds=len(ok), error=err, wall_time_s=sum(r.get("wall_time_s", 0.0) for r in rs))
        mean[cid], spread[cid] = m, d
    return mean, spread


# ---------------------------------------------------------------- tables

def unit_ok(variables, name, si_unit):
    """True when `name` (or its analysis twin) is in the FMU with one of the SI units `si_unit`."""
    for n in (sweep.analysis_name(name), name):
        var = variables.get(n) if n else None
        if var is not None:
            unit = var.unit or (var.declaredType.unit if var.declaredType else None) or "1"
            return unit in si_unit
    return False


def fmt(x, spec=".4g"):
    """Ours to 4 significant digits; the paper's as published (spec "g")."""
    if x is None or (isinstance(x, float) and math.isnan(x)):
        return ""
    return f"{x:{spec}}"


def table(variables, rows, columns, paper, extra_paper=None):
    """Table lines [(label, unit, index, [[ours per pair] per column], [paper..])] for the case
    columns; `columns` is one list of columns per profile pair (or one list: one pair)."""
    by_pair = columns if columns and isinstance(columns[0], list) else [columns]
    lines = []
    for label, q, unit, factor, si, kind in ROWS:
        count = 4 if kind == "wheel" else 2
        for k in range(1, count + 1):
            name = f"{kind}[{k}].{q}"
            ok = unit_ok(variables, name, si)
            ours = [[rows.get(cid, {}).get(name, math.nan) * factor if ok else math.nan
                     for _l, cid, _s in cols] for cols in zip(*by_pair)]
            pub = paper.get(q, [None] * count)[k - 1] if q in paper else None
            if pub is None and extra_paper and k == 1 and q in extra_paper:
                pub = extra_paper[q]
            lines.append((label, unit, k, ours, pub or [None] * len(by_pair[0]), name, ok))
    return lines


def write_table(path_stem, title, source, columns, lines, pairs=("paper",)):
    """The table as Markdown and CSV: per case column, each pair's value, then the paper's."""
    labels = [c[0] for c in columns]
    who = [PAIRS[p][0] for p in pairs] + ["paper"]
    head = ["quantity", "unit", "wheel/wheelset"] + [f"{s} {l}" for l in labels for s in who]

    def cells_of(ours, pub):
        return [c for o, p in zip(ours, pub) for c in [fmt(x) for x in o] + [fmt(p, 'g')]]
    with open(f"{path_stem}.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(head)
        for label, unit, k, ours, pub, _n, _ok in lines:
            w.writerow([label, unit, k] + cells_of(ours, pub))
    md = [f"# {title}", "", source, "",
          "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    missing = []
    for label, unit, k, ours, pub, name, ok in lines:
        cells = [c if c else "-" for c in cells_of(ours, pub)]
        md.append(f"| {label} | {unit} | {k} | " + " | ".join(cells) + " |")
        if not ok:
            missing.append(name)
    md.append("")
    if missing:
        md.append(f"Not in this FMU (or not in the expected SI unit), left empty: {', '.join(missing)}.")
    md.append("'-' = no value: the FMU lacks the output, the case failed, or the paper gives none.")
    pathlib.Path(f"{path_stem}.md").write_text("\n".join(md) + "\n")


def write_tables(variables, rows, out, quick, pairs=("paper",), irregular=None, suffix=""):
    """The three tables; with `irregular` (a sentence saying the spectrum, the seeds and whether
    these are means or spreads) after the note, and `suffix` on the file names."""
    st = [studies(p) for p in pairs]
    note = ("Ours: RailWear FMU" + (" with --quick (SHORT ROUTE, light track: not the paper's case)"
                                    if quick else "") + ", at the middle of the circle, on "
            + " and on ".join(PAIRS[p][0] for p in pairs)
            + " (LM/CHN60: the paper's pair, LM built from approximate public figures). "
            + (f"{irregular} " if irregular else ""))
    cite = ("Paper: Jin, Xiao, Wen, Guo, Zhu, Tribology International 42 (2009) 475-490, ")

    def cols(*names):
        return [sum((s[n] for n in names), []) for s in st]
    c = cols("speed")
    write_table(out / f"table1_speed{suffix}", "Effect of curving speed (alpha_t = 1/40, h_t = 100 mm)",
                note + cite + "Table 1 (areas of wheel 1 from its text on Fig. 18).",
                c[0], table(variables, rows, c, PAPER_TABLE1, PAPER_TABLE1_WHEEL1_AREAS), pairs)
    c = cols("cant")
    write_table(out / f"table2_cant{suffix}", "Effect of rail cant (h_t = 120 mm, v = 120 km/h)",
                note + cite + "Table 2.", c[0], table(variables, rows, c, PAPER_TABLE2), pairs)
    c = cols("superelevation_v100", "superelevation_v120")
    write_table(out / f"table_superelevation{suffix}", "Effect of super-elevation (alpha_t = 1/40)",
                note + "The paper tabulates no values for this study (its Figs. 19a-21a are plots).",
                c[0], table(variables, rows, c, {}), pairs)


def write_cases(rows, out, variables=None, name="cases.csv"):
    """cases.csv: every value of every case in SI, the header naming each unit (`speed [m/s]`)."""
    names = sorted({n for r in rows.values() for n in r})
    with open(out / name, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["case"] + [sweep.column_header(n, variables) for n in names])
        for cid, r in rows.items():
            w.writerow([cid] + [r.get(n, "") for n in names])


# ---------------------------------------------------------------- plots

def plt_module():
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    return plt


def series(variables, rows, columns, q, factor, si):
    """{wheel k: [values over the columns]} of quantity q in the paper's unit (NaN if missing)."""
    return {k: [rows[cid].get(f"wheel[{k}].{q}", math.nan) * factor
                if unit_ok(variables, f"wheel[{k}].{q}", si) else math.nan for _l, cid, _s in columns]
            for k in range(1, 5)}


def reduced_note(fig, quick):
    """Marks a --quick figure on the figure itself: it is not the paper's case."""
    if quick:
        fig.text(0.5, 0.005, "REDUCED ROUTE (--quick: short curve, rigid track): not the paper's case",
                 ha="center", va="bottom", fontsize=9, color="C3")


def plot_trends(variables, rows, out, pair="paper", quick=False):
    """Figs. 19-21: normal load, max pressure, wear volume against super-elevation (a) and cant
    (b). Colours are the wheels, line styles the speeds; the legends sit below the axes, off
    the data."""
    plt = plt_module()
    from matplotlib.lines import Line2D
    st = studies(pair)
    made, notes = [], []
    for fig, (label, q, unit, factor, si, _kind) in zip((19, 20, 21), [r for r in ROWS if r[1] in
                                                                    ("normal_load", "max_pressure", "wear_volume")]):
        if not unit_ok(variables, f"wheel[1].{q}", si):
            notes.append(f"fig{fig}: this FMU has no wheel[k].{q} output in {' or '.join(si)}")
            continue
        f, (ax_a, ax_b) = plt.subplots(1, 2, figsize=(10, 5.2))
        styles = (("superelevation_v100", "-", "o", "100 km/h"), ("superelevation_v120", "--", "s", "120 km/h"))
        for study, line, marker, _speed in styles:
            x = [s[1] * 1e3 for _l, _c, s in st[study]]
            for k, y in series(variables, rows, st[study], q, factor, si).items():
                ax_a.plot(x, y, linestyle=line, marker=marker, color=f"C{k - 1}")
        ax_a.set_xlabel("super-elevation h_t (mm), cant 1/40")
        wheels = [Line2D([], [], color=f"C{k - 1}", label=f"wheel {k}") for k in range(1, 5)]
        speeds = [Line2D([], [], color="0.3", linestyle=line, marker=marker, label=speed)
                  for _s, line, marker, speed in styles]
        ax_a.legend(handles=wheels + speeds, fontsize=8, ncol=3, loc="upper center",
                    bbox_to_anchor=(0.5, -0.16), frameon=False)
        cants = st["cant"]
        x = [s[3] for _l, _c, s in cants]  # 1/40 < 1/30 < 1/20: increasing cant to the right
        for k, y in series(variables, rows, cants, q, factor, si).items():
            ax_b.plot(x, y, "-o", color=f"C{k - 1}", label=f"wheel {k}")
        ax_b.set_xticks(x, [s[2] for _l, _c, s in cants])
        ax_b.set_xlabel("rail cant (increasing to the right), 120 km/h, h_t 120 mm")
        ax_b.legend(fontsize=8, ncol=4, loc="upper center", bbox_to_anchor=(0.5, -0.16), frameon=False)
        for ax, t in ((ax_a, "a"), (ax_b, "b")):
            ax.set_ylabel(f"{label} ({unit})")
            ax.set_title(f"Fig. {fig}{t}-like, {PAIRS[pair][0]}")
            ax.grid(True, alpha=0.3)
        f.tight_layout(rect=(0, 0.03 if quick else 0, 1, 1))
        reduced_note(f, quick)
        p = out / f"fig{fig}_{q}.png"
        f.savefig(p, dpi=100)
        plt.close(f)
        made.append(p.name)
    return made, notes


def plot_rail_wear(variables, rows, out, pair="paper", quick=False):
    """Fig. 22-like: wear depth across the high (1) and low (2) rail tops, cant study cases."""
    if not any(n.startswith("rail[") and ".wear_depth[" in n for n in variables):
        return [], ["fig22: this FMU has no rail[r].wear_depth[j] / rail[r].wear_y[j] outputs"]
    plt = plt_module()
    f, axes = plt.subplots(1, 2, figsize=(10, 4))
    for r, ax in zip((1, 2), axes):
        for label, cid, _s in studies(pair)["cant"]:
            row = rows[cid]
            j = 1
            ys, ds = [], []
            while f"rail[{r}].wear_depth[{j}]" in row:
                ys.append(row.get(f"rail[{r}].wear_y[{j}]", math.nan) * 1e3)
                ds.append(row[f"rail[{r}].wear_depth[{j}]"] * 1e6)
                j += 1
            ax.plot(ys, ds, label=label)
        ax.set_xlabel("lateral position y on the rail head (mm)")
        ax.set_ylabel("wear depth (um)")
        ax.set_title(f"{'high' if r == 1 else 'low'} rail (rail[{r}]), 120 km/h, 120 mm, {PAIRS[pair][0]}")
        ax.grid(True, alpha=0.3)
        ax.legend(title="rail cant", fontsize=8)
    f.tight_layout(rect=(0, 0.04 if quick else 0, 1, 1))
    reduced_note(f, quick)
    p = out / "fig22_rail_wear.png"
    f.savefig(p, dpi=100)
    plt.close(f)
    return [p.name], []


def read_fields(path):
    """{column: [values per element]} of a fields file: CSV with a header line (`#` lines are
    comments), or JSON: {name: [values]}, a list of records, or the FMU's contact-fields object
    (nx, ny, x [nx], y_rail [ny], fields [j * nx + i]). None when absent or not understood."""
    p = pathlib.Path(path)
    if not p.is_file() or p.stat().st_size == 0:
        return None
    text = p.read_text()
    try:
        if text.lstrip()[:1] in "[{":
            data = json.loads(text)
            if isinstance(data, list):
                data = {k: [rec.get(k) for rec in data] for k in (data[0] if data else {})}
            if {"nx", "ny", "x", "y_rail"} <= set(data):
                nx, ny = int(data["nx"]), int(data["ny"])
                data = dict(data, x=[data["x"][e % nx] for e in range(nx * ny)],
                            y_rail=[data["y_rail"][e // nx] for e in range(nx * ny)])
            return {k: v for k, v in data.items() if isinstance(v, list)}
        rows = list(csv.DictReader(line for line in text.splitlines() if not line.startswith("#")))
        return {k.strip(): [float(r[k]) for r in rows] for k in (rows[0] if rows else {})}
    except (ValueError, KeyError, AttributeError, TypeError, IndexError):
        return None


def pick(fields, *candidates):
    """The first column of `fields` whose lower-case name is one of the candidates."""
    low = {k.lower(): k for k in fields}
    for c in candidates:
        if c in low:
            return fields[low[c]]
    return None


def patches(x, y, inside):
    """The contact elements `inside` split into patches: groups of elements that touch (share an
    edge or a corner on the grid of every element's distinct x and y), largest first."""
    xs, ys = sorted(set(x)), sorted(set(y))
    col, row = {v: n for n, v in enumerate(xs)}, {v: n for n, v in enumerate(ys)}
    cell = {(col[x[e]], row[y[e]]): e for e in inside}
    seen, out = set(), []
    for start in cell:
        if start in seen:
            continue
        group, todo = [], [start]
        seen.add(start)
        while todo:
            c = todo.pop()
            group.append(cell[c])
            for dx in (-1, 0, 1):
                for dy in (-1, 0, 1):
                    n = (c[0] + dx, c[1] + dy)
                    if n in cell and n not in seen:
                        seen.add(n)
                        todo.append(n)
        out.append(group)
    return sorted(out, key=len, reverse=True)


def label_patches(ax, x, y, inside):
    """Names each contact patch on the panel when there is more than one; returns their count."""
    groups = patches(x, y, inside)
    if len(groups) > 1:
        for n, g in enumerate(groups, start=1):
            gx = [x[e] * 1e3 for e in g]
            gy = [y[e] * 1e3 for e in g]
            ax.annotate(f"patch {n}", (max(gx), sum(gy) / len(gy)), xytext=(6, 0), textcoords="offset points",
                        va="center", fontsize=8, bbox=dict(boxstyle="round", fc="white", ec="0.5", alpha=0.9))
        xmin, xmax = ax.get_xlim()
        ax.set_xlim(xmin, xmax + 0.35 * (xmax - xmin))  # room for the labels right of the patches
    return len(groups)


def plot_fields(variables, out, pair="paper", quick=False):
    """Figs. 16-18-like: pressure, longitudinal traction and stick/slip of wheel 1 at 80, 100,
    120 km/h. Pressure and traction as colour maps with a colour bar; stick/slip as a two-colour
    map with a legend. A panel with two (or more) contact patches names them."""
    if "fields_file" not in variables:
        return [], ["figs 16-18: this FMU has no fields_file parameter (no contact fields written)"]
    plt = plt_module()
    from matplotlib.colors import ListedColormap
    from matplotlib.patches import Patch
    loaded = []
    for label, cid, _s in studies(pair)["speed"]:
        fields = read_fields(fields_path(out, cid))
        x = y = None
        if fields:
            x, y = pick(fields, "x", "x_m"), pick(fields, "y", "y_m", "y_rail", "y_rail_m")
        if x is None or y is None:
            return [], [f"figs 16-18: fields file {fields_path(out, cid)} missing or not understood "
                        "(need columns x, y and pressure / traction / slip)"]
        loaded.append((label, x, y, fields))
    made = []
    stick_slip = ListedColormap(["#3b75af", "#ef8636"])  # stick, slip
    # The FMU's CSV: i, j, x_m, y_rail_m, pressure_pa, traction_long_pa, traction_lat_pa,
    # state (0 outside the contact, 1 stick, 2 slip); only elements in contact are drawn.
    panels = [(16, "pressure", ("pressure_pa", "pressure", "p"), 1e-6, "pressure (MPa)"),
              (17, "longitudinal_traction", ("traction_long_pa", "traction_long", "traction_x"), 1e-6,
               "longitudinal traction (MPa)"),
              (18, "stick_slip", ("state", "stick_slip"), 1.0, None)]
    for fig, key, names, factor, unit in panels:
        f, axes = plt.subplots(1, 3, figsize=(13, 4.4))
        any_data = False
        for ax, (label, x, y, fields) in zip(axes, loaded):
            z = pick(fields, *names)
            state = pick(fields, "state") or [1] * len(x)
            if z is None:
                continue
            any_data = True
            inside = [e for e in range(len(x)) if float(state[e]) > 0]
            px, py = [x[e] * 1e3 for e in inside], [y[e] * 1e3 for e in inside]
            if unit is None:  # stick (1) or slip (2): two colours and a legend
                ax.scatter(px, py, c=[int(float(z[e])) - 1 for e in inside], s=12, marker="s",
                           cmap=stick_slip, vmin=0, vmax=1)
                ax.legend(handles=[Patch(color=stick_slip(0), label="stick"),
                                   Patch(color=stick_slip(1), label="slip")],
                          fontsize=8, loc="upper center", bbox_to_anchor=(0.5, -0.15), ncol=2, frameon=False)
            else:
                sc = ax.scatter(px, py, c=[float(z[e]) * factor for e in inside], s=12, marker="s",
                                cmap="viridis")
                f.colorbar(sc, ax=ax, label=unit)
            n = label_patches(ax, x, y, inside)
            ax.set_title(f"wheel 1, {label}" + (f": {n} contact patches" if n > 1 else ""))
            ax.set_xlabel("x, rolling direction (mm)")
            ax.set_ylabel("y across the rail head (mm)")
        f.suptitle(f"Fig. {fig}-like: {key.replace('_', ' ').replace('stick slip', 'stick and slip areas')}, "
                   f"{PAIRS[pair][0]}")
        f.tight_layout(rect=(0, 0.04 if quick else 0, 1, 1))
        reduced_note(f, quick)
        if any_data:
            p = out / f"fig{fig}_{key}.png"
            f.savefig(p, dpi=100)
            made.append(p.name)
        plt.close(f)
    missing = [] if len(made) == 3 else [f"figs 16-18: only {made} could be drawn from the fields files"]
    return made, missing


# ---------------------------------------------------------------- command line

def arguments(argv):
    ap = argparse.ArgumentParser(description="The three studies of Jin et al. (2009) through the FMU.")
    ap.add_argument("--out", default="paper_study", help="output directory (default paper_study/)")
    ap.add_argument("--quick", action="store_true",
                    help="a reduced route (20 m circle) and a rigid track: a check in minutes, not the "
                         "paper's case (tables and figures say so)")
    ap.add_argument("--fmu", default=str(sweep.DEFAULT_FMU), help="the FMU (default dist/RailWear.fmu)")
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1, help="FMU runs in parallel (default: the number of cores)")
    ap.add_argument("--profiles", choices=sorted(PROFILE_CHOICES), default="both",
                    help="paper: LM on CHN60 (the paper's pair); en: S1002 on 60E1; both (default)")
    ap.add_argument("--irregularity", metavar="SPECTRUM",
                    help="repeat every case on an irregular track of this spectrum ("
                         + ", ".join(SPECTRA) + "), once per seed: tables of mean and spread")
    ap.add_argument("--seeds", type=int, help="with --irregularity: seeds 1 .. N (default 5)")
    a = ap.parse_args(argv)
    if a.workers < 1:
        raise sweep.UsageError(f"--workers {a.workers}: must be 1 or more")
    if a.irregularity is None:
        if a.seeds is not None:
            raise sweep.UsageError("--seeds: only with --irregularity SPECTRUM")
    else:
        if a.irregularity not in SPECTRA:
            raise sweep.UsageError(f"--irregularity {a.irregularity}: not a spectrum of the FMU "
                                   f"(one of {', '.join(SPECTRA)})")
        a.seeds = 5 if a.seeds is None else a.seeds
        if a.seeds < 1:
            raise sweep.UsageError(f"--seeds {a.seeds}: must be 1 or more")
    return a


def main(argv=None):
    try:
        a = arguments(argv)
        variables, _md = sweep.read_variables(a.fmu)
        if a.irregularity and not {"track.irregularity_spectrum", "track.irregularity_seed"} <= set(variables):
            raise sweep.UsageError(f"--irregularity: the FMU {a.fmu} has no track.irregularity_spectrum "
                                   "and track.irregularity_seed parameters")
        out = pathlib.Path(a.out)
        try:
            out.mkdir(parents=True, exist_ok=True)
        except OSError as e:
            raise sweep.UsageError(f"--out {a.out}: cannot create the directory ({e.strerror})") from e
    except sweep.UsageError as e:
        print(f"paper_study: error: {e}", file=sys.stderr)
        return 2
    started = time.perf_counter()
    pairs = PROFILE_CHOICES[a.profiles]
    irregularity = (a.irregularity, a.seeds) if a.irregularity else None
    rows = run_all(pathlib.Path(a.fmu).resolve(), variables, out, a.quick, a.workers, pairs, irregularity)
    wall = time.perf_counter() - started
    seed_failures = []
    if irregularity:
        seed_failures = [f"- case {c} seed {k} failed: {r['error']}" for (c, k), r in rows.items() if r["error"]]
        write_cases({f"{c}_seed{k}": r for (c, k), r in rows.items()}, out, variables, "cases_seeds.csv")
        rows, spread = over_seeds(rows)
        what = f"Irregular track: spectrum {a.irregularity}, seeds 1-{a.seeds};"
        write_tables(variables, spread, out, a.quick, pairs,
                     f"{what} SPREAD: the sample standard deviation over the seeds that ran (the paper's "
                     "columns are its ideal track's values, for scale).", "_spread")
        write_tables(variables, rows, out, a.quick, pairs,
                     f"{what} the MEAN over the seeds that ran (*_spread: their standard deviation).")
    else:
        write_tables(variables, rows, out, a.quick, pairs)
    write_cases(rows, out, variables)
    figs, notes = [], []
    for made, missing in (plot_fields(variables, out, pairs[0], a.quick),
                          plot_trends(variables, rows, out, pairs[0], a.quick),
                          plot_rail_wear(variables, rows, out, pairs[0], a.quick)):
        figs += made
        notes += missing
    failed = {cid: r["error"] for cid, r in rows.items() if r["error"]}
    read = wanted_outputs(variables)
    irr = f"; irregular track {a.irregularity}, seeds 1-{a.seeds} (tables: means; *_spread: standard deviations)" \
        if a.irregularity else ""
    summary = ["# Paper study", "", f"FMU: {a.fmu}" + (" (--quick)" if a.quick else "") + irr, "",
               f"{len(rows)} cases, {len(failed)} failed.",
               f"Wall time {wall:.1f} s with {a.workers} workers; per case (s): "
               + ", ".join(f"{cid} {r['wall_time_s']:.1f}" for cid, r in rows.items()), ""]
    summary += [f"- case {cid} failed: {e}" for cid, e in failed.items()] + seed_failures
    summary += ["", "Tables: table1_speed, table2_cant, table_superelevation (.md, .csv); cases.csv.",
                "Figures: " + (", ".join(figs) if figs else "none"), ""]
    summary += [f"- not drawn: {n}" for n in notes]
    summary += ["", f"{len(read)} per-wheel/wheelset/rail outputs read from the FMU."]
    (out / "summary.md").write_text("\n".join(summary) + "\n")
    for n in notes:
        print(f"paper_study: {n}", file=sys.stderr)
    print(f"paper_study: wrote {out}/ ({len(rows)} cases, {len(failed)} failed, {len(figs)} figures)",
          file=sys.stderr)
    return 1 if len(failed) == len(rows) else 0


if __name__ == "__main__":
    sys.exit(main())
