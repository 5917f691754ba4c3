//! `railwear run`: a coupled curving run (dynamics, contact geometry, Kalker's rolling contact
//! and the rail wear map over passes) with a summary like the paper's Table 1.

use railwear::coupling::{CurvingOutputs, CurvingParams, CurvingRun};
use railwear::profile::ProfileKind;
use std::path::PathBuf;
use std::time::Instant;

/// Help text: every option.
pub const HELP: &str = "railwear run: the coupled vehicle-track-contact-wear run through the curve

Usage: railwear run [OPTIONS]

Case (defaults: the paper's case 3.1 and resources/parameters/default.json; accepted ranges
are the FMU's, refused at once outside them):
  --speed KMH              running speed (default 120; 0.36 to 360)
  --superelevation MM      super-elevation of the circle (default 100; 0 to 200)
  --cant N                 rail cant 1:N (default 40; N >= 10, or 0 for upright rails)
  --radius M               circle radius (default 800; 50 to 100000; radii too small for
                           the contact table's yaw range are refused before the run)
  --passes N               simulated vehicle passes (wear.passes, default 1; 1 to 1000000)
  --scale S                real passes per simulated pass (wear.scale, default 1; 1e-6 to 1e9)
  --wear-coefficient C     wear coefficient C_w in kg/J (default 1e-6, see docs/physics.md;
                           0 to 1e-3)
  --modes N                rail modes of the flexible track (default 120; 1 to 2000)
  --rigid                  rigid track instead of the flexible one
  --spacing M              contact sample spacing (default 0.1 m; 0.0001 to 0.5)
  --analysis-spacing M     spacing in the analysis section (default 0.0008 m, one element;
                           0.0001 to 0.5)
  --transient              transient rolling (Fig. 13) at the analysis section
  --field-wheel K          wheel (1..4) whose contact fields are kept (default 1)
  --friction F             friction coefficient f = f' (dynamics, rolling contact; default 0.3;
                           0.01 to 1)
  --wheel NAME|FILE        wheel profile (default S1002; built-in S1002, LMA, LM = the
                           paper's wheel, approximate)
  --rail NAME|FILE         rail profile (default 60E1; built-in 60E1, UIC60, CHN60)
  --gauge-depth MM         gauge point below the rail top (default or 0: the profile pair's,
                           14 or 16; up to 50)
  --back-to-back MM        wheel back-to-back (default or 0: the profile pair's, 1360 or 1353;
                           up to 1600)
  --window M               wear loop and contact samples only over M metres around the
                           analysis section (default and 0: the whole route; --short: 4 m)
  --set NAME=VALUE         override one value of the vehicle-track parameter set by its name
                           in resources/parameters/default.json (SI), e.g.
                           --set vehicle.primary_kx=5.84e6; repeatable
  --short                  the reduced test case (short route, rigid track, wear loop over
                           the 4 m around the analysis section)
Track irregularity (not in the paper; default none: the ideal track):
  --irregularity-spectrum NAME
                           spectrum generated along the route: none, fra1 .. fra6 (US FRA
                           classes, 6 the best), german_low, german_high
  --irregularity-seed N    seed of the random phases (default 1; 0 to 2147483647)
  --irregularity-wavelength-min M
                           shortest generated wavelength (default 1; 0.1 to 100)
  --irregularity-wavelength-max M
                           longest generated wavelength (default 120; 1 to 1000; above the
                           shortest)
  --irregularity-scale S   factor on the generated amplitudes (default 1; 0 to 100)
  --irregularity-file PATH CSV of per-rail offsets (s, left lateral, left vertical, right
                           lateral, right vertical; m), added to a spectrum; read and checked
                           before the run
Output:
  --fields PATH            write the field wheel's pressure/traction/stick-slip at the analysis
                           section (CSV, or JSON when PATH ends in .json); checked to be
                           writable before the run
  --json                   print all outputs as JSON instead of the table
  -h, --help               this text

The table lists, at the middle of the circle (the paper's analysis section), per wheel 1..4:
normal load, lateral and longitudinal creep forces (Kalker), maximum pressure, maximum lateral
and longitudinal tractions, contact/stick/slip areas, the wear volume of the last pass; per
wheelset: lateral displacement and attack angle; per rail: worn area and largest depth.";

fn value<'a>(args: &'a [String], i: usize, name: &str) -> Result<&'a str, String> {
    args.get(i + 1).map(String::as_str).ok_or_else(|| format!("run: {name} needs a value"))
}

/// The number after option `name` (infinities and NaN left to the range checks):
/// `run: --speed 'x' is not a number`.
fn number(args: &[String], i: usize, name: &str) -> Result<f64, String> {
    super::number(&format!("run: {name}"), value(args, i, name)?, false)
}

/// A number in the FMU's accepted range of the same variable, in the option's unit (km/h, mm,
/// m, ...; "" for plain numbers): `run: --speed -5 km/h is outside 0.36 to 360 km/h`.
fn ranged(
    args: &[String],
    i: usize,
    name: &str,
    (lo, hi): (f64, f64),
    unit: &str,
) -> Result<f64, String> {
    let x = number(args, i, name)?;
    if x >= lo && x <= hi {
        Ok(x)
    } else {
        let u = if unit.is_empty() { String::new() } else { format!(" {unit}") };
        Err(format!("run: {name} {x}{u} is outside {lo} to {hi}{u}"))
    }
}

/// A whole number in the FMU's accepted range of the same Integer variable.
fn count(args: &[String], i: usize, name: &str, (lo, hi): (usize, usize)) -> Result<usize, String> {
    let v = value(args, i, name)?;
    let n: i128 = v
        .trim()
        .parse()
        .map_err(|_| format!("run: {name} '{v}' is not a whole number ({lo} to {hi})"))?;
    if n >= lo as i128 && n <= hi as i128 {
        Ok(n as usize)
    } else {
        Err(format!("run: {name} {n} is outside {lo} to {hi}"))
    }
}

/// Rail cant 1:N: the FMU takes 1/N from 0 to 0.1, i.e. N >= 10, or 0 for upright rails.
fn cant(args: &[String], i: usize, name: &str) -> Result<f64, String> {
    let n = number(args, i, name)?;
    if n == 0.0 || (n.is_finite() && n >= 10.0) {
        Ok(n)
    } else {
        Err(format!(
            "run: {name} {n} is outside 1:10 and flatter (N >= 10, or 0 for upright rails)"
        ))
    }
}

/// The accepted ranges, in the options' units: the FMU's variable table
/// (src/model/variables.rs) converted from SI (speed m/s to km/h, lengths m to mm where the
/// option takes mm).
mod ranges {
    /// speed 0.1 to 100 m/s.
    pub const SPEED_KMH: (f64, f64) = (0.36, 360.0);
    /// superelevation 0 to 0.2 m.
    pub const SUPERELEVATION_MM: (f64, f64) = (0.0, 200.0);
    /// curve.radius.
    pub const RADIUS_M: (f64, f64) = (50.0, 1.0e5);
    /// wear.passes.
    pub const PASSES: (usize, usize) = (1, 1_000_000);
    /// wear.scale.
    pub const SCALE: (f64, f64) = (1e-6, 1e9);
    /// wear_coefficient (kg/J).
    pub const WEAR_COEFFICIENT: (f64, f64) = (0.0, 1e-3);
    /// track.modes.
    pub const MODES: (usize, usize) = (1, 2000);
    /// contact.sample_spacing and contact.analysis_sample_spacing (m).
    pub const SPACING_M: (f64, f64) = (1e-4, 0.5);
    /// fields_wheel.
    pub const FIELD_WHEEL: (usize, usize) = (1, 4);
    /// friction_coefficient.
    pub const FRICTION: (f64, f64) = (0.01, 1.0);
    /// track.gauge_depth 0 to 0.05 m (0: the profile pair's).
    pub const GAUGE_DEPTH_MM: (f64, f64) = (0.0, 50.0);
    /// wheelset.back_to_back 0 to 1.6 m (0: the profile pair's).
    pub const BACK_TO_BACK_MM: (f64, f64) = (0.0, 1600.0);
    /// wear.window (0: the whole route).
    pub const WINDOW_M: (f64, f64) = (0.0, 1.0e5);
    /// track.irregularity_seed.
    pub const SEED: (usize, usize) = (0, i32::MAX as usize);
    /// track.irregularity_wavelength_min (m).
    pub const WAVELENGTH_MIN_M: (f64, f64) = (0.1, 100.0);
    /// track.irregularity_wavelength_max (m).
    pub const WAVELENGTH_MAX_M: (f64, f64) = (1.0, 1000.0);
    /// track.irregularity_scale.
    pub const IRREGULARITY_SCALE: (f64, f64) = (0.0, 100.0);
}

/// `--irregularity-spectrum NAME`, checked by the spectra's own parser.
fn spectrum(args: &[String], i: usize, name: &str) -> Result<String, String> {
    use railwear::track::irregularity::spectra::Spectrum;
    let v = value(args, i, name)?;
    Spectrum::parse(v).map_err(|e| format!("run: {name} {v}: {e}"))?;
    Ok(v.trim().to_ascii_lowercase())
}

/// `--irregularity-file PATH`: read and checked before the run (line and reason named).
fn irregularity_file(args: &[String], i: usize, name: &str) -> Result<PathBuf, String> {
    use railwear::track::irregularity::file::MeasuredIrregularity;
    let v = value(args, i, name)?;
    let path = PathBuf::from(v);
    if !path.is_file() {
        return Err(format!("run: {name} {v}: no such file"));
    }
    MeasuredIrregularity::read(&path).map_err(|e| format!("run: {name} {v}: {e}"))?;
    Ok(path)
}

/// Checks before the run that `path` can be written: opens it for appending (an existing file
/// is left as it is) and removes it again when it did not exist.
fn check_writable(name: &str, path: &std::path::Path) -> Result<(), String> {
    if path.is_dir() {
        return Err(format!("run: {name} {}: is a directory, not a file", path.display()));
    }
    let existed = path.exists();
    std::fs::OpenOptions::new()
        .append(true)
        .create(true)
        .open(path)
        .map_err(|e| format!("run: {name} {}: cannot write the file: {e}", path.display()))?;
    if !existed {
        let _ = std::fs::remove_file(path);
    }
    Ok(())
}

/// Options that change the case, applied after the base case is chosen.
#[derive(Default)]
struct Options {
    short: bool,
    json: bool,
    fields: Option<PathBuf>,
    speed: Option<f64>,
    superelevation: Option<f64>,
    cant: Option<f64>,
    radius: Option<f64>,
    passes: Option<usize>,
    scale: Option<f64>,
    coefficient: Option<f64>,
    modes: Option<usize>,
    rigid: bool,
    spacing: Option<f64>,
    analysis_spacing: Option<f64>,
    transient: bool,
    field_wheel: Option<usize>,
    friction: Option<f64>,
    wheel: Option<String>,
    rail: Option<String>,
    gauge_depth: Option<f64>,
    back_to_back: Option<f64>,
    window: Option<f64>,
    set: Vec<(String, f64)>,
    irregularity_spectrum: Option<String>,
    irregularity_seed: Option<usize>,
    wavelength_min: Option<f64>,
    wavelength_max: Option<f64>,
    irregularity_scale: Option<f64>,
    irregularity_file: Option<PathBuf>,
}

/// `NAME=VALUE` of `--set`.
fn assignment(args: &[String], i: usize) -> Result<(String, f64), String> {
    let v = value(args, i, "--set")?;
    let (name, x) = v.split_once('=').ok_or_else(|| {
        format!("run: --set '{v}': expected NAME=VALUE, e.g. vehicle.primary_kx=5.84e6")
    })?;
    let x: f64 =
        x.trim().parse().map_err(|_| format!("run: --set {name}: '{x}' is not a number"))?;
    Ok((name.trim().to_string(), x))
}

fn parse(args: &[String]) -> Result<Option<Options>, String> {
    let mut o = Options::default();
    let mut i = 0;
    while i < args.len() {
        let a = args[i].as_str();
        let mut skip = 2;
        match a {
            "-h" | "--help" => return Ok(None),
            "--short" => (o.short, skip) = (true, 1),
            "--json" => (o.json, skip) = (true, 1),
            "--rigid" => (o.rigid, skip) = (true, 1),
            "--transient" => (o.transient, skip) = (true, 1),
            "--fields" => o.fields = Some(PathBuf::from(value(args, i, a)?)),
            "--speed" => o.speed = Some(ranged(args, i, a, ranges::SPEED_KMH, "km/h")?),
            "--superelevation" => {
                o.superelevation = Some(ranged(args, i, a, ranges::SUPERELEVATION_MM, "mm")?)
            }
            "--cant" => o.cant = Some(cant(args, i, a)?),
            "--radius" => o.radius = Some(ranged(args, i, a, ranges::RADIUS_M, "m")?),
            "--passes" => o.passes = Some(count(args, i, a, ranges::PASSES)?),
            "--scale" => o.scale = Some(ranged(args, i, a, ranges::SCALE, "")?),
            "--wear-coefficient" => {
                o.coefficient = Some(ranged(args, i, a, ranges::WEAR_COEFFICIENT, "kg/J")?)
            }
            "--modes" => o.modes = Some(count(args, i, a, ranges::MODES)?),
            "--spacing" => o.spacing = Some(ranged(args, i, a, ranges::SPACING_M, "m")?),
            "--analysis-spacing" => {
                o.analysis_spacing = Some(ranged(args, i, a, ranges::SPACING_M, "m")?)
            }
            "--field-wheel" => o.field_wheel = Some(count(args, i, a, ranges::FIELD_WHEEL)?),
            "--friction" => o.friction = Some(ranged(args, i, a, ranges::FRICTION, "")?),
            "--wheel" => {
                let v = value(args, i, a)?;
                super::check_profile("run: ", a, v, ProfileKind::Wheel)?;
                o.wheel = Some(v.to_string());
            }
            "--rail" => {
                let v = value(args, i, a)?;
                super::check_profile("run: ", a, v, ProfileKind::Rail)?;
                o.rail = Some(v.to_string());
            }
            "--gauge-depth" => {
                let mm = ranged(args, i, a, ranges::GAUGE_DEPTH_MM, "mm")?;
                o.gauge_depth = (mm > 0.0).then_some(mm * 1e-3);
            }
            "--back-to-back" => {
                let mm = ranged(args, i, a, ranges::BACK_TO_BACK_MM, "mm")?;
                o.back_to_back = (mm > 0.0).then_some(mm * 1e-3);
            }
            "--window" => o.window = Some(ranged(args, i, a, ranges::WINDOW_M, "m")?),
            "--set" => o.set.push(assignment(args, i)?),
            "--irregularity-spectrum" => o.irregularity_spectrum = Some(spectrum(args, i, a)?),
            "--irregularity-seed" => o.irregularity_seed = Some(count(args, i, a, ranges::SEED)?),
            "--irregularity-wavelength-min" => {
                o.wavelength_min = Some(ranged(args, i, a, ranges::WAVELENGTH_MIN_M, "m")?)
            }
            "--irregularity-wavelength-max" => {
                o.wavelength_max = Some(ranged(args, i, a, ranges::WAVELENGTH_MAX_M, "m")?)
            }
            "--irregularity-scale" => {
                o.irregularity_scale = Some(ranged(args, i, a, ranges::IRREGULARITY_SCALE, "")?)
            }
            "--irregularity-file" => o.irregularity_file = Some(irregularity_file(args, i, a)?),
            other => {
                return Err(format!("run: unknown option '{other}' (see railwear run --help)"))
            }
        }
        i += skip;
    }
    Ok(Some(o))
}

fn params_of(o: &Options) -> Result<CurvingParams, String> {
    let speed = o.speed.unwrap_or(120.0);
    let h = o.superelevation.unwrap_or(100.0) * 1e-3;
    let cant = o.cant.unwrap_or(40.0);
    let mut p = if o.short {
        CurvingParams::reduced(speed, h, cant)?
    } else {
        let mut p = CurvingParams::paper_default()?;
        p.dynamics.solver.speed = speed / 3.6;
        p.dynamics.route.superelevation = h;
        p.placement = p.placement.with_cant_ratio(cant);
        p
    };
    if let Some(r) = o.radius {
        p.dynamics.route.radius = r;
    }
    if let Some(f) = o.friction {
        p.dynamics.contact.friction = f;
        p.contact.friction_static = f;
        p.contact.friction_kinetic = f;
    }
    for (name, v) in &o.set {
        p.dynamics.set(name, *v).map_err(|e| format!("run: --set {name}: {e}"))?;
    }
    let wheel = o.wheel.clone().unwrap_or_else(|| p.wheel_profile.clone());
    let rail = o.rail.clone().unwrap_or_else(|| p.rail_profile.clone());
    p.place_pair(&wheel, &rail, o.gauge_depth, o.back_to_back);
    p.wheel_profile = wheel;
    p.rail_profile = rail;
    match o.window {
        // 0: the whole route, as the FMU's wear.window = 0.
        Some(0.0) => {
            p.wear.map.s_begin = 0.0;
            p.wear.map.s_end = p.dynamics.route.length();
        }
        Some(w) => {
            let a = p.analysis_position();
            p.wear.map.s_begin = a - 0.5 * w;
            p.wear.map.s_end = a + 0.5 * w;
        }
        None => {}
    }
    if let Some(n) = o.passes {
        p.wear.passes = n;
    }
    if let Some(s) = o.scale {
        p.wear.scale = s;
    }
    if let Some(c) = o.coefficient {
        p.wear.coefficient = c;
    }
    if let Some(m) = o.modes {
        p.track.mode_count = m;
    }
    if o.rigid {
        p.flexible_track = false;
    }
    if let Some(s) = o.spacing {
        p.sampling.spacing = s;
    }
    if let Some(s) = o.analysis_spacing {
        p.sampling.analysis_spacing = s;
    }
    if o.transient {
        p.sampling.transient_at_analysis = true;
    }
    if let Some(k) = o.field_wheel {
        p.sampling.field_wheel = k;
    }
    irregularity_of(o, &mut p.irregularity)?;
    // --set solver.speed may lower the speed below the FMU's least (the run would not end).
    let v = p.dynamics.solver.speed;
    if v.is_nan() || v < 0.1 {
        return Err(format!(
            "run: speed {} km/h ({v} m/s) is below the least 0.36 km/h (0.1 m/s)",
            v * 3.6
        ));
    }
    p.validate().map_err(|e| format!("run: {e}"))?;
    Ok(p)
}

/// The `--irregularity-*` options onto the run's settings; the band's order is checked here,
/// naming both options.
fn irregularity_of(
    o: &Options,
    irr: &mut railwear::track::irregularity::source::IrregularitySettings,
) -> Result<(), String> {
    if let Some(name) = &o.irregularity_spectrum {
        irr.spectrum = name.clone();
    }
    if let Some(n) = o.irregularity_seed {
        irr.seed = n as i32;
    }
    if let Some(x) = o.wavelength_min {
        irr.wavelength_min = x;
    }
    if let Some(x) = o.wavelength_max {
        irr.wavelength_max = x;
    }
    if irr.wavelength_min >= irr.wavelength_max {
        return Err(format!(
            "run: --irregularity-wavelength-min {} m must be below --irregularity-wavelength-max {} m",
            irr.wavelength_min, irr.wavelength_max
        ));
    }
    if let Some(x) = o.irregularity_scale {
        irr.scale = x;
    }
    if let Some(f) = &o.irregularity_file {
        irr.file = f.display().to_string();
    }
    Ok(())
}

/// Run the subcommand.
pub fn run(args: &[String]) -> Result<(), String> {
    let Some(o) = parse(args)? else {
        println!("{HELP}");
        return Ok(());
    };
    let p = params_of(&o)?;
    if let Some(path) = &o.fields {
        check_writable("--fields", path)?;
    }
    let t = Instant::now();
    let mut r = CurvingRun::new(p.clone(), None)?;
    r.run_to_end(0.01, 1.0e5)?;
    let wall = t.elapsed().as_secs_f64();
    if let Some(path) = &o.fields {
        r.write_fields(path)?;
    }
    if o.json {
        println!("{}", serde_json::to_string_pretty(r.outputs()).map_err(|e| e.to_string())?);
    } else {
        println!("{}", table(&p, r.outputs()));
        let sim_time = r.simulation().state().time;
        println!(
            "wall time {wall:.1} s for {sim_time:.2} s simulated ({} contact samples)",
            r.outputs().samples
        );
    }
    Ok(())
}

/// One row of the summary table: the label in 44 columns, then each cell right-aligned in 12.
fn table_row(label: &str, cells: impl IntoIterator<Item = String>) -> String {
    let mut r = format!("{label:<44}");
    for c in cells {
        r.push_str(&format!("{c:>12}"));
    }
    r
}

/// A summary like the paper's Table 1 at the analysis section (rows as in the paper, columns
/// wheels 1..4, then wheelsets and rails).
pub fn table(p: &CurvingParams, o: &CurvingOutputs) -> String {
    let w = &o.wheels_at_analysis;
    let d = &o.dynamics_at_analysis;
    let mut lines = vec![format!(
        "Analysis section s = {:.1} m: v = {:.0} km/h, h = {:.0} mm, rail cant 1:{:.0}, R = {:.0} m; passes {} (real {:.3})",
        p.analysis_position(),
        p.dynamics.solver.speed * 3.6,
        p.dynamics.route.superelevation * 1e3,
        1.0 / p.placement.cant.tan(),
        p.dynamics.route.radius,
        o.passes,
        o.real_passes
    )];
    let header = |names: &[&str]| table_row("", names.iter().map(|n| n.to_string()));
    lines.push(header(&["wheel 1", "wheel 2", "wheel 3", "wheel 4"]));
    let f1 = |v: f64| format!("{v:.1}");
    let f3 = |v: f64| format!("{v:.3}");
    let e = |v: f64| format!("{v:.3e}");
    // A row of the four wheels, or of the two wheelsets or rails: `f(k)` shown by `fmt`.
    let row = |name: &str, n: usize, f: &dyn Fn(usize) -> f64, fmt: &dyn Fn(f64) -> String| {
        table_row(name, (0..n).map(|k| fmt(f(k))))
    };
    let wheel =
        |name: &str, f: &dyn Fn(usize) -> f64, fmt: &dyn Fn(f64) -> String| row(name, 4, f, fmt);
    lines.extend([
        wheel("Normal load (kN)", &|k| w[k].normal_load * 1e-3, &f1),
        wheel("Vertical load, dynamics (kN)", &|k| d.wheels[k].vertical_load * 1e-3, &f1),
        wheel("Lateral creep force (kN)", &|k| w[k].creep_force_lat * 1e-3, &f1),
        wheel("Longitudinal creep force (kN)", &|k| w[k].creep_force_long * 1e-3, &f1),
        wheel("Maximum normal pressure (MPa)", &|k| w[k].max_pressure * 1e-6, &f1),
        wheel("Maximum lateral traction (MPa)", &|k| w[k].max_traction_lat * 1e-6, &f1),
        wheel("Maximum longitudinal traction (MPa)", &|k| w[k].max_traction_long * 1e-6, &f1),
        wheel("Contact / stick / slip area (mm2)", &|k| w[k].contact_area * 1e6, &f1),
        wheel("  stick area (mm2)", &|k| w[k].stick_area * 1e6, &f1),
        wheel("  slip area (mm2)", &|k| w[k].slip_area * 1e6, &f1),
        wheel("Contact angle (rad)", &|k| w[k].contact_angle, &f3),
        wheel("Contact position on the rail (mm)", &|k| w[k].rail_y * 1e3, &f1),
        wheel("Wear volume, last pass (mm3/mm)", &|k| o.wear_volume_at_analysis[k] * 1e6, &e),
    ]);
    let ws = &o.wheelsets_at_analysis;
    let r = &o.rails;
    lines.extend([
        header(&["wheelset 1", "wheelset 2"]),
        row("Wheelset lateral displacement (mm)", 2, &|i| ws[i].lateral * 1e3, &f3),
        row("Wheelset attack angle (deg)", 2, &|i| ws[i].attack_angle.to_degrees(), &f3),
        header(&["left/high", "right/low"]),
        row("Worn area, analysis section (mm2)", 2, &|i| r[i].worn_area * 1e6, &e),
        row("Largest wear depth (mm)", 2, &|i| r[i].max_depth * 1e3, &e),
        row("Cumulative wear volume (mm3)", 2, &|i| r[i].cumulative_volume * 1e9, &e),
    ]);
    lines.join("\n")
}

#[cfg(test)]
mod tests {
    use super::*;

    fn args(s: &str) -> Vec<String> {
        s.split_whitespace().map(String::from).collect()
    }

    fn err(s: &str) -> String {
        match parse(&args(s)) {
            Err(e) => e,
            Ok(_) => panic!("{s}: accepted"),
        }
    }

    /// The refusal names the option, the value and the range in the option's unit, one line.
    #[test]
    fn speed_out_of_range_speaks_km_h() {
        assert_eq!(err("--speed -5"), "run: --speed -5 km/h is outside 0.36 to 360 km/h");
        assert!(err("--speed 0").contains("--speed 0 km/h is outside 0.36 to 360 km/h"));
        assert!(err("--speed NaN").contains("--speed NaN km/h"));
        assert!(err("--speed inf").contains("outside"));
        assert!(err("--speed fast").contains("'fast' is not a number"));
        assert!(parse(&args("--speed 0.36")).is_ok());
        assert!(parse(&args("--speed 360")).is_ok());
    }

    /// Every ranged option refuses just outside its range and accepts its ends.
    #[test]
    fn every_option_is_checked_against_its_range() {
        for (opt, bad, good, unit) in [
            ("--speed", ["0.35", "360.1"], ["0.36", "360"], " km/h"),
            ("--superelevation", ["-1", "200.5"], ["0", "200"], " mm"),
            ("--radius", ["49", "1e6"], ["50", "1e5"], " m"),
            ("--passes", ["0", "1000001"], ["1", "1000000"], ""),
            ("--scale", ["0", "2e9"], ["1e-6", "1e9"], ""),
            ("--wear-coefficient", ["-1e-6", "0.01"], ["0", "1e-3"], " kg/J"),
            ("--modes", ["0", "2001"], ["1", "2000"], ""),
            ("--spacing", ["0", "0.6"], ["1e-4", "0.5"], " m"),
            ("--analysis-spacing", ["-1", "1"], ["1e-4", "0.5"], " m"),
            ("--field-wheel", ["0", "5"], ["1", "4"], ""),
            ("--friction", ["0", "1.5"], ["0.01", "1"], ""),
            ("--gauge-depth", ["-1", "51"], ["0", "50"], " mm"),
            ("--back-to-back", ["-1", "1601"], ["0", "1600"], " mm"),
            ("--window", ["-1", "2e5"], ["0", "1e5"], " m"),
            ("--irregularity-seed", ["-1", "2147483648"], ["0", "2147483647"], ""),
            ("--irregularity-wavelength-min", ["0.05", "101"], ["0.1", "100"], " m"),
            ("--irregularity-wavelength-max", ["0.5", "1001"], ["1", "1000"], " m"),
            ("--irregularity-scale", ["-0.1", "101"], ["0", "100"], ""),
        ] {
            for b in bad {
                let e = err(&format!("{opt} {b}"));
                assert!(e.starts_with(&format!("run: {opt} ")), "{opt} {b}: {e}");
                assert!(e.contains(" is outside "), "{opt} {b}: {e}");
                assert!(e.ends_with(unit) || unit.is_empty(), "{opt} {b}: {e}");
                assert!(!e.contains('\n'), "{opt} {b}: one line: {e}");
            }
            for g in good {
                assert!(parse(&args(&format!("{opt} {g}"))).is_ok(), "{opt} {g}");
            }
        }
        assert!(err("--passes 2.5").contains("not a whole number (1 to 1000000)"));
        assert!(err("--passes -3").contains("--passes -3 is outside 1 to 1000000"));
    }

    /// Rail cant 1:N: N >= 10 (the FMU's 1/N <= 0.1) or 0 (upright); negative refused.
    #[test]
    fn cant_ratio() {
        for bad in ["-5", "-40", "5", "9.9", "inf", "NaN"] {
            assert!(err(&format!("--cant {bad}")).contains("--cant"), "{bad}");
        }
        for good in ["0", "10", "40", "1e6"] {
            assert!(parse(&args(&format!("--cant {good}"))).is_ok(), "{good}");
        }
    }

    /// The CLI's ranges are the FMU variable table's, converted to the options' units.
    #[test]
    fn ranges_are_the_fmu_tables() {
        let t = railwear::model::variables::table();
        let range = |name: &str| {
            let v = t.iter().find(|v| v.name == name).unwrap_or_else(|| panic!("{name}"));
            (v.min.unwrap(), v.max.unwrap())
        };
        let close = |a: (f64, f64), b: (f64, f64), f: f64, name: &str| {
            let ok = |x: f64, y: f64| (x - y * f).abs() <= 1e-9 * (y * f).abs().max(1e-12);
            assert!(ok(a.0, b.0) && ok(a.1, b.1), "{name}: CLI {a:?}, FMU {b:?} x {f}");
        };
        let whole = |r: (usize, usize)| (r.0 as f64, r.1 as f64);
        close(ranges::SPEED_KMH, range("speed"), 3.6, "speed");
        close(ranges::SUPERELEVATION_MM, range("superelevation"), 1e3, "superelevation");
        close(ranges::RADIUS_M, range("curve.radius"), 1.0, "radius");
        close(whole(ranges::PASSES), range("wear.passes"), 1.0, "passes");
        close(ranges::SCALE, range("wear.scale"), 1.0, "scale");
        close(ranges::WEAR_COEFFICIENT, range("wear_coefficient"), 1.0, "wear coefficient");
        close(whole(ranges::MODES), range("track.modes"), 1.0, "modes");
        close(ranges::SPACING_M, range("contact.sample_spacing"), 1.0, "spacing");
        close(ranges::SPACING_M, range("contact.analysis_sample_spacing"), 1.0, "spacing");
        close(whole(ranges::FIELD_WHEEL), range("fields_wheel"), 1.0, "field wheel");
        close(ranges::FRICTION, range("friction_coefficient"), 1.0, "friction");
        close(ranges::GAUGE_DEPTH_MM, range("track.gauge_depth"), 1e3, "gauge depth");
        close(ranges::BACK_TO_BACK_MM, range("wheelset.back_to_back"), 1e3, "back to back");
        close(ranges::WINDOW_M, range("wear.window"), 1.0, "window");
        close(whole(ranges::SEED), range("track.irregularity_seed"), 1.0, "seed");
        let (wmin, wmax) =
            ("track.irregularity_wavelength_min", "track.irregularity_wavelength_max");
        close(ranges::WAVELENGTH_MIN_M, range(wmin), 1.0, "wavelength min");
        close(ranges::WAVELENGTH_MAX_M, range(wmax), 1.0, "wavelength max");
        close(ranges::IRREGULARITY_SCALE, range("track.irregularity_scale"), 1.0, "scale");
        // Rail cant: 1/N from 0 to 0.1, i.e. N >= 10 or upright.
        assert_eq!(range("rail_cant"), (0.0, 0.1));
    }

    /// Unknown options and profiles: one line, in the user's terms.
    #[test]
    fn unknown_option_and_profile() {
        let e = err("--frobnicate 3");
        assert_eq!(e, "run: unknown option '--frobnicate' (see railwear run --help)");
        let e = err("--wheel FOO");
        assert!(e.contains("--wheel FOO") && e.contains("S1002, LMA, LM"), "{e}");
        let e = err("--rail BAR");
        assert!(e.contains("--rail BAR") && e.contains("60E1"), "{e}");
        assert!(err("--speed").contains("--speed needs a value"));
    }

    /// The irregularity options reach the run's settings; a bad spectrum, a missing or bad file
    /// and a band in the wrong order are refused before the run, one line naming the option.
    #[test]
    fn irregularity_options() {
        let dir = std::env::temp_dir().join(format!("railwear_cli_irr_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let good = dir.join("good.csv");
        std::fs::write(&good, "s,ll,lv,rl,rv\n0,0,0,0,0\n10,0.001,0,0,0.001\n").unwrap();
        let bad = dir.join("bad.csv");
        std::fs::write(&bad, "s,ll,lv,rl,rv\n0,0,0,0,0\n-1,0,0,0\n").unwrap();
        let line = format!(
            "--short --irregularity-spectrum FRA4 --irregularity-seed 7 --irregularity-wavelength-min 2 \
             --irregularity-wavelength-max 80 --irregularity-scale 0.5 --irregularity-file {}",
            good.display()
        );
        let p = params_of(&parse(&args(&line)).unwrap().unwrap()).unwrap();
        let i = &p.irregularity;
        assert_eq!((i.spectrum.as_str(), i.seed), ("fra4", 7));
        assert_eq!((i.wavelength_min, i.wavelength_max, i.scale), (2.0, 80.0, 0.5));
        assert_eq!(i.file, good.display().to_string());
        let d = params_of(&parse(&args("--short")).unwrap().unwrap()).unwrap();
        assert_eq!(d.irregularity, Default::default(), "none by default");
        for (line, words) in [
            (
                "--irregularity-spectrum fra7".to_string(),
                vec!["--irregularity-spectrum fra7", "german_low"],
            ),
            (
                "--irregularity-file /no/such.csv".to_string(),
                vec!["--irregularity-file /no/such.csv", "no such file"],
            ),
            (
                format!("--irregularity-file {}", bad.display()),
                vec!["--irregularity-file", "line 3"],
            ),
            (
                "--irregularity-seed x".to_string(),
                vec!["--irregularity-seed 'x' is not a whole number"],
            ),
        ] {
            let e = err(&line);
            for w in words {
                assert!(
                    e.starts_with("run: ") && e.contains(w) && !e.contains('\n'),
                    "{line}: {e}"
                );
            }
        }
        let o = parse(&args("--irregularity-wavelength-min 50 --irregularity-wavelength-max 20"));
        let e = params_of(&o.unwrap().unwrap()).expect_err("refused");
        assert!(e.contains("--irregularity-wavelength-min 50 m must be below --irregularity-wavelength-max 20 m"), "{e}");
        std::fs::remove_dir_all(&dir).unwrap();
    }

    /// --set solver.speed below the FMU's least speed is refused before the run.
    #[test]
    fn set_speed_below_least_is_refused() {
        let o = parse(&args("--set solver.speed=0")).unwrap().unwrap();
        let Err(e) = params_of(&o) else { panic!("accepted") };
        assert!(e.contains("below the least 0.36 km/h"), "{e}");
    }

    /// --fields: a path that cannot be written is refused before the run; a writable one is
    /// left as it was.
    #[test]
    fn fields_path_checked_before_the_run() {
        let dir = std::env::temp_dir().join(format!("railwear_cli_fields_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let e = check_writable("--fields", &dir.join("no/such/dir/f.csv")).unwrap_err();
        assert!(e.starts_with("run: --fields ") && e.contains("cannot write"), "{e}");
        let e = check_writable("--fields", &dir).unwrap_err();
        assert!(e.contains("is a directory"), "{e}");
        let f = dir.join("f.csv");
        check_writable("--fields", &f).unwrap();
        assert!(!f.exists(), "the probe leaves no file behind");
        std::fs::write(&f, "keep").unwrap();
        check_writable("--fields", &f).unwrap();
        assert_eq!(std::fs::read_to_string(&f).unwrap(), "keep");
        // Through run(): refused before any simulation (this would take minutes otherwise).
        let t = Instant::now();
        let a = args(&format!("--fields {}", dir.join("no/f.json").display()));
        assert!(run(&a).unwrap_err().contains("--fields"));
        assert!(t.elapsed().as_secs_f64() < 30.0);
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
