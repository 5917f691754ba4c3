//! `railwear contact CASE.json`: Kalker's non-Hertzian rolling contact for one case or an array
//! of cases (JSON in, JSON out). See [`HELP`].

use railwear::contact::output::{StripWear, WearLaw};
use railwear::contact::{
    ContactSolver, Creepage, Friction, Grid, Hertz, Material, NormalOptions, Rolling, RollingMode,
    TangentialOptions, TangentialSolution,
};
use serde::{Deserialize, Serialize};

/// The subcommand's help text.
pub const HELP: &str = "railwear contact: Kalker's non-Hertzian rolling contact (normal + tangential), frictional power and rail wear

Usage: railwear contact [--fields] CASE.json     (or - to read the case from standard input)

Input (SI units), one case or an array of cases (the output is then an array in the same order):
  {\"normal_force\": 70000.0,                                   N, > 0
   \"creepage\": {\"longitudinal\": 0.001, \"lateral\": 0.0, \"spin\": 0.0},   xi, eta (-), phi (1/m)
   \"friction\": {\"static\": 0.3, \"kinetic\": 0.3},             f (stick), f' (slip) <= f
   \"material\": {\"shear_modulus\": 8.0769e10, \"poisson\": 0.3},  both bodies alike
   \"geometry\": {\"hertz\": {\"a1\": 1.0870, \"b1\": 1.6667}},     gap h = a1 x^2 + b1 y^2 (1/m)
   \"grid\": {\"nx\": 61, \"ny\": 61, \"scale\": 1.1},               grid = scale x the Hertz ellipse
   \"rolling\": {\"speed\": 30.0, \"mode\": \"steady\"},              or \"transient\" with \"steps\", \"step_length\" (m)
   \"wear\": {\"coefficient\": 1e-6, \"density\": 7800}}            optional: C_w in kg/J, rho in kg/m3
  Instead of \"hertz\": \"gap\": {\"dx\": .., \"dy\": .., \"nx\": .., \"ny\": .., \"h\": [..], \"rail_wear\": [..]}
  with h[j*nx + i] the undeformed gap (m) at element centre x_i = (i + 0.5 - nx/2) dx, y_j likewise
  (x, the rolling direction, fastest) and the optional rail wear depth added to it (paper eq. 5);
  \"grid\" may then be left out.

Output (SI): normal_force, approach, fx, fy, mz, max_pressure, contact_area, stick_area, slip_area,
  elements_in_contact, frictional_power, max_tangential_traction, wear_depth_per_pass {y, depth}
  (rail wear depth per wheel pass on each lateral strip, paper eq. 12 summed along the strip),
  grid, iterations; with --fields also per element: x, y, pressure, px, py, slip_velocity_x/y,
  power_density, stick.

Sign convention (Kalker): x is the rolling direction, the contact patch moves in +x (leading
edge at +x); fx, fy, mz are the forces and moment on body 1 (the wheel) from body 2 (the rail);
a positive longitudinal creepage gives a negative fx; rigid slip w = (xi - phi y, eta + phi x).
Wear coefficient: the paper's C_w = 1e-9 kg/(N m) reproduces its magnitudes only if read per
N mm, i.e. 1e-6 kg/J, the default (see docs/physics.md, section Wear coefficient unit).
Errors (bad input, non-convergence, a patch that does not fit the grid) exit non-zero; an input
error names the field (e.g. geometry.hertz.b1). A maximum pressure above 10 GPa, far beyond
steel (a load not in N?), is warned about on stderr.";

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct HertzIn {
    a1: f64,
    b1: f64,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct GapIn {
    dx: f64,
    dy: f64,
    nx: usize,
    ny: usize,
    h: Vec<f64>,
    #[serde(default)]
    rail_wear: Option<Vec<f64>>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct GeometryIn {
    #[serde(default)]
    hertz: Option<HertzIn>,
    #[serde(default)]
    gap: Option<GapIn>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct GridIn {
    nx: usize,
    ny: usize,
    #[serde(default = "default_scale")]
    scale: f64,
}

fn default_scale() -> f64 {
    1.1
}

#[derive(Debug, Deserialize)]
#[serde(rename_all = "lowercase")]
enum ModeIn {
    Steady,
    Transient,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RollingIn {
    speed: f64,
    mode: ModeIn,
    #[serde(default)]
    steps: Option<usize>,
    #[serde(default)]
    step_length: Option<f64>,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct CaseIn {
    normal_force: f64,
    creepage: Creepage,
    friction: Friction,
    material: Material,
    geometry: GeometryIn,
    #[serde(default)]
    grid: Option<GridIn>,
    rolling: RollingIn,
    #[serde(default)]
    wear: Option<WearLaw>,
}

#[derive(Debug, Serialize)]
struct Iterations {
    normal_cg: usize,
    tangential_sweeps: usize,
    steps: usize,
}

#[derive(Debug, Serialize)]
struct Fields {
    x: Vec<f64>,
    y: Vec<f64>,
    pressure: Vec<f64>,
    px: Vec<f64>,
    py: Vec<f64>,
    slip_velocity_x: Vec<f64>,
    slip_velocity_y: Vec<f64>,
    power_density: Vec<f64>,
    stick: Vec<bool>,
}

#[derive(Debug, Serialize)]
struct CaseOut {
    normal_force: f64,
    approach: f64,
    fx: f64,
    fy: f64,
    mz: f64,
    max_pressure: f64,
    contact_area: f64,
    stick_area: f64,
    slip_area: f64,
    elements_in_contact: usize,
    frictional_power: f64,
    max_tangential_traction: f64,
    wear_depth_per_pass: StripWear,
    grid: Grid,
    iterations: Iterations,
    #[serde(skip_serializing_if = "Option::is_none")]
    fields: Option<Fields>,
}

fn finite(name: &str, v: f64) -> Result<(), String> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(format!("{name} = {v}: must be finite"))
    }
}

/// A case's grid, undeformed gap and optional rail wear depth.
type GridGap = (Grid, Vec<f64>, Option<Vec<f64>>);

/// Grid and gap (and optional rail wear) of a case.
fn grid_and_gap(case: &CaseIn) -> Result<GridGap, String> {
    match (&case.geometry.hertz, &case.geometry.gap) {
        (Some(_), Some(_)) => {
            Err("geometry: give either \"hertz\" or \"gap\", not both".to_string())
        }
        (None, None) => {
            Err("geometry: missing \"hertz\" {a1, b1} or \"gap\" {dx, dy, nx, ny, h}".to_string())
        }
        (Some(hz), None) => {
            let gi =
                case.grid.as_ref().ok_or("grid: required with geometry.hertz (nx, ny, scale)")?;
            if !(gi.scale.is_finite() && gi.scale > 1.0 && gi.scale <= 10.0) {
                return Err(format!(
                    "grid.scale = {}: accepted range is 1 < scale <= 10",
                    gi.scale
                ));
            }
            for (n, v) in [("geometry.hertz.a1", hz.a1), ("geometry.hertz.b1", hz.b1)] {
                if !(v.is_finite() && v > 0.0) {
                    return Err(format!("{n} = {v} 1/m: must be finite and > 0"));
                }
            }
            case.material.validate()?;
            if !(case.normal_force.is_finite() && case.normal_force > 0.0) {
                return Err(format!(
                    "normal_force = {} N: must be finite and > 0",
                    case.normal_force
                ));
            }
            let h =
                Hertz::solve(hz.a1, hz.b1, case.normal_force, case.material.combined_modulus())?;
            let grid = Grid {
                nx: gi.nx,
                ny: gi.ny,
                dx: 2.0 * gi.scale * h.a / gi.nx as f64,
                dy: 2.0 * gi.scale * h.b / gi.ny as f64,
            };
            grid.validate()?;
            Ok((grid, grid.quadratic_gap(hz.a1, hz.b1), None))
        }
        (None, Some(g)) => {
            let grid = Grid { nx: g.nx, ny: g.ny, dx: g.dx, dy: g.dy };
            grid.validate().map_err(|e| format!("geometry.gap: {e}"))?;
            if let Some(gi) = &case.grid {
                if gi.nx != g.nx || gi.ny != g.ny {
                    return Err(format!(
                        "grid {{nx: {}, ny: {}}} disagrees with geometry.gap {{nx: {}, ny: {}}}; leave grid out",
                        gi.nx, gi.ny, g.nx, g.ny
                    ));
                }
            }
            if g.h.len() != grid.len() {
                return Err(format!(
                    "geometry.gap.h: {} values, nx * ny = {}",
                    g.h.len(),
                    grid.len()
                ));
            }
            if let Some(w) = &g.rail_wear {
                if w.len() != grid.len() {
                    return Err(format!(
                        "geometry.gap.rail_wear: {} values, nx * ny = {}",
                        w.len(),
                        grid.len()
                    ));
                }
            }
            Ok((grid, g.h.clone(), g.rail_wear.clone()))
        }
    }
}

/// The solver of `grid` and `material`: the cached one when the previous case had the same
/// grid and material, else a new one (which replaces it). A solver's kernels, FFT plans and
/// caches are pure functions of the grid and material, so reusing it across the cases of a
/// batch gives the same bits as a fresh solver per case, without rebuilding the influence
/// coefficients (about a third of a 21 x 21 case's time, docs/performance.md).
fn solver_for(
    cache: &mut Option<ContactSolver>,
    grid: Grid,
    material: Material,
) -> Result<&mut ContactSolver, String> {
    let reuse = cache.as_ref().is_some_and(|s| *s.grid() == grid && *s.material() == material);
    if !reuse {
        *cache = None;
        *cache = Some(ContactSolver::new(grid, material)?);
    }
    Ok(cache.as_mut().expect("set above"))
}

/// Solve one case with the solver from `cache` (see [`solver_for`]).
fn solve_case(
    case: &CaseIn,
    fields: bool,
    cache: &mut Option<ContactSolver>,
) -> Result<CaseOut, String> {
    finite("normal_force", case.normal_force)?;
    let (grid, h, wear) = grid_and_gap(case)?;
    let mode = match case.rolling.mode {
        ModeIn::Steady => RollingMode::Steady,
        ModeIn::Transient => RollingMode::Transient {
            steps: case.rolling.steps.ok_or("rolling.steps: required with mode \"transient\"")?,
            step_length: case
                .rolling
                .step_length
                .ok_or("rolling.step_length: required with mode \"transient\" (m)")?,
        },
    };
    let rolling = Rolling { speed: case.rolling.speed, mode };
    let law = case.wear.unwrap_or_default();
    law.validate()?;
    let solver = solver_for(cache, grid, case.material)?;
    let normal = solver.solve_normal(
        &h,
        wear.as_deref(),
        case.normal_force,
        None,
        &NormalOptions::default(),
    )?;
    let t = solver.solve_tangential(
        &normal,
        &case.creepage,
        &case.friction,
        &rolling,
        None,
        &TangentialOptions::default(),
    )?;
    Ok(output(&normal, &t, &law, fields))
}

fn output(
    normal: &railwear::contact::NormalSolution,
    t: &TangentialSolution,
    law: &WearLaw,
    fields: bool,
) -> CaseOut {
    let g = t.grid;
    let fields = fields.then(|| {
        let f = t.speed / t.step_length;
        Fields {
            x: (0..g.nx).map(|i| g.x(i)).collect(),
            y: (0..g.ny).map(|j| g.y(j)).collect(),
            pressure: normal.pressure.clone(),
            px: t.px.clone(),
            py: t.py.clone(),
            slip_velocity_x: t.sx.iter().map(|s| s * f).collect(),
            slip_velocity_y: t.sy.iter().map(|s| s * f).collect(),
            power_density: t.power_density(),
            stick: t.stick.clone(),
        }
    });
    CaseOut {
        normal_force: normal.load,
        approach: normal.approach,
        fx: t.fx(),
        fy: t.fy(),
        mz: t.mz(),
        max_pressure: normal.max_pressure(),
        contact_area: normal.contact_area(),
        stick_area: t.stick_area(),
        slip_area: t.slip_area(),
        elements_in_contact: normal.elements_in_contact(),
        frictional_power: t.frictional_power(),
        max_tangential_traction: t.max_tangential_traction(),
        wear_depth_per_pass: t.wear_per_pass(law),
        grid: g,
        iterations: Iterations {
            normal_cg: normal.iterations,
            tangential_sweeps: t.sweeps,
            steps: t.steps,
        },
        fields,
    }
}

/// Maximum pressure above which a warning goes to stderr: far beyond any steel (rail steels
/// yield at about 1 GPa; the elastic half-space model is meaningless long before 10 GPa).
pub const PRESSURE_WARNING: f64 = 10e9;

/// The JSON path (`geometry.hertz.a1`, `[1].grid.nx`) at byte `offset` of `text`: the keys and
/// array indices open there. Tolerant of anything (used only to name the field of an error).
fn json_path_at(text: &str, offset: usize) -> Vec<String> {
    enum Frame {
        Object { key: Option<String>, expecting_key: bool },
        Array { index: usize },
    }
    let mut stack: Vec<Frame> = vec![];
    let (mut in_string, mut escape, mut is_key) = (false, false, false);
    let mut buf: Vec<u8> = vec![];
    for &b in text.as_bytes().iter().take(offset) {
        if in_string {
            if escape {
                escape = false;
                buf.push(b);
            } else if b == b'\\' {
                escape = true;
            } else if b == b'"' {
                in_string = false;
                if is_key {
                    if let Some(Frame::Object { key, .. }) = stack.last_mut() {
                        *key = Some(String::from_utf8_lossy(&buf).into_owned());
                    }
                }
            } else {
                buf.push(b);
            }
            continue;
        }
        match b {
            b'"' => {
                in_string = true;
                buf.clear();
                is_key = matches!(stack.last(), Some(Frame::Object { expecting_key: true, .. }));
            }
            b'{' => stack.push(Frame::Object { key: None, expecting_key: true }),
            b'[' => stack.push(Frame::Array { index: 0 }),
            b'}' | b']' => {
                stack.pop();
            }
            b':' => {
                if let Some(Frame::Object { expecting_key, .. }) = stack.last_mut() {
                    *expecting_key = false;
                }
            }
            b',' => match stack.last_mut() {
                Some(Frame::Object { key, expecting_key }) => {
                    *key = None;
                    *expecting_key = true;
                }
                Some(Frame::Array { index }) => *index += 1,
                None => {}
            },
            _ => {}
        }
    }
    stack
        .iter()
        .filter_map(|f| match f {
            Frame::Object { key, .. } => key.clone(),
            Frame::Array { index } => Some(format!("[{index}]")),
        })
        .collect()
}

/// A serde error of the input in the user's terms: the field's path first, e.g.
/// `geometry.hertz.b1: invalid type: string "x", expected f64 (line 5, column 40)`; with
/// `array`, the leading index becomes `case K: `.
fn input_error(text: &str, e: &serde_json::Error, array: bool) -> String {
    let full = e.to_string();
    let message = full.rfind(" at line ").map_or(full.as_str(), |i| &full[..i]);
    if !matches!(e.classify(), serde_json::error::Category::Data) {
        return format!("invalid JSON: {full}");
    }
    let (line, column) = (e.line(), e.column());
    let line_start: usize =
        text.split_inclusive('\n').take(line.saturating_sub(1)).map(str::len).sum();
    let mut path = json_path_at(text, line_start + column);
    let mut label = String::new();
    if array && path.first().is_some_and(|p| p.starts_with('[')) {
        let k = path.remove(0);
        label = format!("case {}: ", k.trim_matches(['[', ']']));
    }
    let mut field = String::new();
    for p in &path {
        if !field.is_empty() && !p.starts_with('[') {
            field.push('.');
        }
        field.push_str(p);
    }
    if field.is_empty() {
        format!("{label}{message} (line {line}, column {column})")
    } else {
        format!("{label}{field}: {message} (line {line}, column {column})")
    }
}

/// The cases of the input text (one case or an array) and whether it is an array. The text is
/// parsed once, straight into the cases (an array when it starts with `[`); only when that
/// fails is it parsed again as a JSON value, to tell bad JSON from a bad field and to name the
/// field (the errors are those of parsing the value first, then the cases).
fn parse_cases(text: &str) -> Result<(Vec<CaseIn>, bool), String> {
    let array = text.trim_start_matches([' ', '\t', '\n', '\r']).starts_with('[');
    let typed = if array {
        serde_json::from_str::<Vec<CaseIn>>(text)
    } else {
        serde_json::from_str::<CaseIn>(text).map(|c| vec![c])
    };
    if let Ok(cases) = typed {
        return Ok((cases, array));
    }
    let value: serde_json::Value =
        serde_json::from_str(text).map_err(|e| format!("invalid JSON: {e}"))?;
    let array = matches!(value, serde_json::Value::Array(_));
    let cases: Vec<CaseIn> = if array {
        serde_json::from_str(text).map_err(|e| input_error(text, &e, true))?
    } else {
        vec![serde_json::from_str(text).map_err(|e| input_error(text, &e, false))?]
    };
    Ok((cases, array))
}

/// Parse the input text (one case or an array) and solve; returns the output JSON text (for
/// the tests: the command itself also prints the warnings).
#[cfg(test)]
pub fn run_text(text: &str, fields: bool) -> Result<String, String> {
    run_text_with_warnings(text, fields).map(|(out, _)| out)
}

/// As [`run_text`], also returning warnings about implausible results (a maximum pressure
/// above [`PRESSURE_WARNING`]), one line each.
pub fn run_text_with_warnings(text: &str, fields: bool) -> Result<(String, Vec<String>), String> {
    let (cases, array) = parse_cases(text)?;
    if cases.is_empty() {
        return Err("the case array is empty".to_string());
    }
    let mut warnings = vec![];
    let mut outs = Vec::with_capacity(cases.len());
    let mut solver = None;
    for (k, case) in cases.iter().enumerate() {
        let label = if array { format!("case {k}: ") } else { String::new() };
        let out = solve_case(case, fields, &mut solver).map_err(|e| format!("{label}{e}"))?;
        if out.max_pressure > PRESSURE_WARNING {
            warnings.push(format!(
                "{label}maximum pressure {:.3} GPa is far beyond steel (above {} GPa): is normal_force = {} N meant in N?",
                out.max_pressure * 1e-9,
                PRESSURE_WARNING * 1e-9,
                case.normal_force
            ));
        }
        outs.push(out);
    }
    let out = if array {
        serde_json::to_string_pretty(&outs)
    } else {
        serde_json::to_string_pretty(&outs[0])
    };
    out.map(|o| (o, warnings)).map_err(|e| format!("writing JSON: {e}"))
}

/// Run the subcommand.
pub fn run(args: &[String]) -> Result<(), String> {
    let mut fields = false;
    let mut path: Option<&str> = None;
    for a in args {
        match a.as_str() {
            "-h" | "--help" => {
                println!("{HELP}");
                return Ok(());
            }
            "--fields" => fields = true,
            p if path.is_none() && (p == "-" || !p.starts_with('-')) => path = Some(p),
            other => {
                return Err(format!(
                    "railwear contact: unexpected argument '{other}' (see railwear contact --help)"
                ))
            }
        }
    }
    let path = path.ok_or_else(|| {
        "railwear contact: missing CASE.json (or - for standard input; see --help)".to_string()
    })?;
    let text = if path == "-" {
        let mut s = String::new();
        std::io::Read::read_to_string(&mut std::io::stdin(), &mut s)
            .map_err(|e| format!("reading standard input: {e}"))?;
        s
    } else {
        std::fs::read_to_string(path).map_err(|e| format!("reading {path}: {e}"))?
    };
    let label = if path == "-" { "<stdin>" } else { path };
    let (out, warnings) =
        run_text_with_warnings(&text, fields).map_err(|e| format!("{label}: {e}"))?;
    for w in warnings {
        eprintln!("warning: {label}: {w}");
    }
    let mut stdout = std::io::stdout().lock();
    match std::io::Write::write_all(&mut stdout, format!("{out}\n").as_bytes()) {
        Ok(()) => Ok(()),
        // A closed pipe (`| head`) is not an error of the calculation.
        Err(e) if e.kind() == std::io::ErrorKind::BrokenPipe => Ok(()),
        Err(e) => Err(format!("writing standard output: {e}")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The contact case the CLI fuzz test mutates (21 x 21 grid, solves quickly).
    const CASE: &str = include_str!("../../../../tests/fixtures/contact_case.json");

    #[test]
    fn issue_example_runs_and_reports_consistent_figures() {
        // Checks: load balance (1e-9), Kalker's sign (fx < 0 for xi > 0), areas add up to the
        // contact area (1e-12), and the wear strips integrate to C_w/rho x frictional work per
        // unit length: sum_j depth_j dy rho / C_w = frictional power / V (1e-9).
        let out: serde_json::Value = serde_json::from_str(&run_text(CASE, false).unwrap()).unwrap();
        let f = |k: &str| out[k].as_f64().unwrap();
        assert!((f("normal_force") - 7e4).abs() < 7e4 * 1e-9);
        assert!(f("fx") < 0.0);
        assert!(
            (f("stick_area") + f("slip_area") - f("contact_area")).abs()
                < 1e-12 * f("contact_area")
        );
        let dy = out["grid"]["dy"].as_f64().unwrap();
        let depth: f64 = out["wear_depth_per_pass"]["depth"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .sum();
        let work_per_length = depth * dy * 7800.0 / 1e-6;
        let expected = f("frictional_power") / 30.0;
        assert!(
            (work_per_length - expected).abs() < 1e-9 * expected,
            "{work_per_length} vs {expected}"
        );
    }

    #[test]
    fn array_gap_transient_and_fields() {
        // An array of two cases: the Hertz one and the same gap given explicitly, transient
        // rolling over 126 steps of dx (6 patch lengths); the two must agree (steady state reached, 1e-3) and
        // --fields must give nx*ny values.
        let hz = Hertz::solve(1.087, 1.6667, 7e4, 8.0769e10 / 0.7).unwrap();
        let grid = Grid { nx: 21, ny: 21, dx: 2.2 * hz.a / 21.0, dy: 2.2 * hz.b / 21.0 };
        let h = grid.quadratic_gap(1.087, 1.6667);
        let gap_case = format!(
            r#"{{"normal_force": 70000.0, "creepage": {{"longitudinal": 0.001, "lateral": 0.0, "spin": 0.0}},
            "friction": {{"static": 0.3, "kinetic": 0.3}}, "material": {{"shear_modulus": 8.0769e10, "poisson": 0.3}},
            "geometry": {{"gap": {{"dx": {}, "dy": {}, "nx": 21, "ny": 21, "h": {:?}}}}},
            "rolling": {{"speed": 30.0, "mode": "transient", "steps": 126, "step_length": {}}}}}"#,
            grid.dx, grid.dy, h, grid.dx
        );
        let text = format!("[{CASE}, {gap_case}]");
        let out: serde_json::Value = serde_json::from_str(&run_text(&text, true).unwrap()).unwrap();
        let (a, b) = (out[0]["fx"].as_f64().unwrap(), out[1]["fx"].as_f64().unwrap());
        assert!((a - b).abs() < 1e-3 * a.abs(), "{a} vs {b}");
        assert_eq!(out[1]["fields"]["pressure"].as_array().unwrap().len(), 441);
        assert_eq!(out[1]["iterations"]["steps"].as_u64().unwrap(), 126);
    }

    /// The cases of a batch share the solver of their grid and material: each case's output
    /// must equal that of the case run alone, to the bit (a gap case on another grid between
    /// two cases of the fixture's grid, so the cached solver is replaced and rebuilt).
    #[test]
    fn batch_cases_equal_single_runs() {
        let other = CASE.replace("\"nx\": 21, \"ny\": 21", "\"nx\": 19, \"ny\": 23");
        let spin = CASE.replace("\"spin\": 0.0", "\"spin\": 0.4");
        let cases = [CASE.to_string(), spin.clone(), other, spin, CASE.to_string()];
        let batch: serde_json::Value =
            serde_json::from_str(&run_text(&format!("[{}]", cases.join(",")), true).unwrap())
                .unwrap();
        for (k, case) in cases.iter().enumerate() {
            let alone: serde_json::Value =
                serde_json::from_str(&run_text(case, true).unwrap()).unwrap();
            assert_eq!(batch[k], alone, "case {k}");
        }
    }

    #[test]
    fn bad_input_gives_clear_errors() {
        let bad = |from: &str, to: &str| run_text(&CASE.replace(from, to), false).unwrap_err();
        assert!(bad("\"normal_force\": 70000.0,", "").contains("normal_force"));
        assert!(bad("70000.0", "-5.0").contains("normal_force = -5"));
        assert!(bad("\"poisson\": 0.3", "\"poisson\": 0.7").contains("poisson"));
        assert!(bad("\"kinetic\": 0.3", "\"kinetic\": 0.4").contains("kinetic"));
        assert!(bad("\"steady\"", "\"sliding\"").contains("sliding"));
        assert!(bad("\"scale\": 1.1", "\"scale\": 0.8").contains("grid.scale"));
        assert!(bad("\"steady\"}", "\"transient\"}").contains("rolling.steps"));
        assert!(run_text("{\"normal_force\": NaN}", false).unwrap_err().contains("invalid JSON"));
        // A gap whose contact patch does not fit: a flat gap puts pressure on the grid's edge.
        let flat = format!(
            r#"{{"normal_force": 1000.0, "creepage": {{"longitudinal": 0.0, "lateral": 0.0, "spin": 0.0}},
            "friction": {{"static": 0.3, "kinetic": 0.3}}, "material": {{"shear_modulus": 8e10, "poisson": 0.3}},
            "geometry": {{"gap": {{"dx": 1e-3, "dy": 1e-3, "nx": 5, "ny": 5, "h": {:?}}}}},
            "rolling": {{"speed": 10.0, "mode": "steady"}}}}"#,
            vec![0.0; 25]
        );
        assert!(run_text(&flat, false).unwrap_err().contains("does not fit the grid"));
    }

    /// A type error names the field (its JSON path), also inside an array of cases.
    #[test]
    fn type_errors_name_the_field() {
        let bad = |from: &str, to: &str| run_text(&CASE.replace(from, to), false).unwrap_err();
        let e = bad("\"b1\": 1.6667", "\"b1\": \"x\"");
        assert!(
            e.starts_with("geometry.hertz.b1: invalid type: string \"x\", expected f64"),
            "{e}"
        );
        let e = bad("\"nx\": 21,", "\"nx\": 2.5,");
        assert!(e.starts_with("grid.nx: invalid type: floating point `2.5`"), "{e}");
        let e = bad("\"spin\": 0.0", "\"spin\": null");
        assert!(e.starts_with("creepage.spin: invalid type: null"), "{e}");
        let e = bad("\"b1\": 1.6667", "\"c\": 1");
        assert!(e.starts_with("geometry.hertz.c: unknown field `c`"), "{e}");
        let e = bad(", \"b1\": 1.6667", "");
        assert!(e.starts_with("geometry.hertz: missing field `b1`"), "{e}");
        let e = bad("\"normal_force\": 70000.0", "\"normal_force\": [1]");
        assert!(e.starts_with("normal_force: invalid type: sequence"), "{e}");
        let e = bad("\"steady\"", "\"sliding\"");
        assert!(e.starts_with("rolling.mode: unknown variant `sliding`"), "{e}");
        let two = format!("[{CASE}, {}]", CASE.replace("\"poisson\": 0.3", "\"poisson\": true"));
        let e = run_text(&two, false).unwrap_err();
        assert!(e.starts_with("case 1: material.poisson: invalid type: boolean `true`"), "{e}");
        for e in [e, bad("30.0", "\"fast\"")] {
            assert!(!e.contains('\n') && e.contains("(line "), "{e}");
        }
        // A string with braces, quotes and escapes before the error does not confuse the path.
        let e = run_text(r#"{"normal_force": 1, "x\"{[": 2}"#, false).unwrap_err();
        assert!(e.starts_with("x\"{[: unknown field `x\"{[`"), "{e}");
    }

    /// A load giving pressures far beyond steel is warned about (the result is still given).
    #[test]
    fn huge_load_warns() {
        let (out, w) = run_text_with_warnings(&CASE.replace("70000.0", "1e9"), false).unwrap();
        assert!(out.contains("max_pressure"));
        assert_eq!(w.len(), 1, "{w:?}");
        assert!(w[0].contains("GPa is far beyond steel (above 10 GPa)"), "{}", w[0]);
        assert!(w[0].contains("normal_force = 1000000000 N"), "{}", w[0]);
        let (_, w) = run_text_with_warnings(CASE, false).unwrap();
        assert!(w.is_empty(), "{w:?}");
        let (_, w) =
            run_text_with_warnings(&format!("[{CASE}, {}]", CASE.replace("70000.0", "1e9")), false)
                .unwrap();
        assert!(w.len() == 1 && w[0].starts_with("case 1: maximum pressure"), "{w:?}");
    }
}
