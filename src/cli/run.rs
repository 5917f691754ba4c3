//! `railwear run`: a coupled curving run (dynamics, contact geometry, Kalker's rolling contact
//! and the rail wear map over passes) with a summary like the paper's Table 1.

use crate::coupling::{CurvingOutputs, CurvingParams, CurvingRun};
use std::path::PathBuf;
use std::time::Instant;

/// Help text: every option.
pub const HELP: &str = "railwear run: the coupled vehicle-track-contact-wear run through the curve

Usage: railwear run [OPTIONS]

Case (defaults: the paper's case 3.1 and resources/parameters/default.json):
  --speed KMH              running speed (default 120)
  --superelevation MM      super-elevation of the circle (default 100)
  --cant N                 rail cant 1:N (default 40)
  --radius M               circle radius (default 800)
  --passes N               simulated vehicle passes (wear.passes, default 1)
  --scale S                real passes per simulated pass (wear.scale, default 1)
  --wear-coefficient C     wear coefficient C_w in kg/J (default 1e-6, see docs/physics.md)
  --modes N                rail modes of the flexible track (default 120)
  --rigid                  rigid track instead of the flexible one
  --spacing M              contact sample spacing (default 0.1 m)
  --analysis-spacing M     spacing in the analysis section (default 0.0008 m, one element)
  --transient              transient rolling (Fig. 13) at the analysis section
  --field-wheel K          wheel (1..4) whose contact fields are kept (default 1)
  --friction F             friction coefficient f = f' (dynamics, rolling contact; default 0.3)
  --wheel NAME|FILE        wheel profile (default S1002; built-in S1002, LMA, LM = the
                           paper's wheel, approximate)
  --rail NAME|FILE         rail profile (default 60E1; built-in 60E1, UIC60, CHN60)
  --gauge-depth MM         gauge point below the rail top (default: the profile pair's, 14 or 16)
  --back-to-back MM        wheel back-to-back (default: the profile pair's, 1360 or 1353)
  --window M               wear loop and contact samples only over M metres around the
                           analysis section (default: the whole route; --short: 4 m)
  --set NAME=VALUE         override one value of the vehicle-track parameter set by its name
                           in resources/parameters/default.json (SI), e.g.
                           --set vehicle.primary_kx=5.84e6; repeatable
  --short                  the reduced test case (short route, rigid track, wear loop over
                           the 4 m around the analysis section)
Output:
  --fields PATH            write the field wheel's pressure/traction/stick-slip at the analysis
                           section (CSV, or JSON when PATH ends in .json)
  --json                   print all outputs as JSON instead of the table
  -h, --help               this text

The table lists, at the middle of the circle (the paper's analysis section), per wheel 1..4:
normal load, lateral and longitudinal creep forces (Kalker), maximum pressure, maximum lateral
and longitudinal tractions, contact/stick/slip areas, the wear volume of the last pass; per
wheelset: lateral displacement and attack angle; per rail: worn area and largest depth.";

fn value<'a>(args: &'a [String], i: usize, name: &str) -> Result<&'a str, String> {
    args.get(i + 1).map(String::as_str).ok_or_else(|| format!("run: {name} needs a value"))
}

fn number(args: &[String], i: usize, name: &str) -> Result<f64, String> {
    let v = value(args, i, name)?;
    v.parse::<f64>().map_err(|_| format!("run: {name} = '{v}' is not a number"))
}

fn count(args: &[String], i: usize, name: &str) -> Result<usize, String> {
    let v = value(args, i, name)?;
    v.parse::<usize>().map_err(|_| format!("run: {name} = '{v}' is not a whole number >= 0"))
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
            "--speed" => o.speed = Some(number(args, i, a)?),
            "--superelevation" => o.superelevation = Some(number(args, i, a)?),
            "--cant" => o.cant = Some(number(args, i, a)?),
            "--radius" => o.radius = Some(number(args, i, a)?),
            "--passes" => o.passes = Some(count(args, i, a)?),
            "--scale" => o.scale = Some(number(args, i, a)?),
            "--wear-coefficient" => o.coefficient = Some(number(args, i, a)?),
            "--modes" => o.modes = Some(count(args, i, a)?),
            "--spacing" => o.spacing = Some(number(args, i, a)?),
            "--analysis-spacing" => o.analysis_spacing = Some(number(args, i, a)?),
            "--field-wheel" => o.field_wheel = Some(count(args, i, a)?),
            "--friction" => o.friction = Some(number(args, i, a)?),
            "--wheel" => o.wheel = Some(value(args, i, a)?.to_string()),
            "--rail" => o.rail = Some(value(args, i, a)?.to_string()),
            "--gauge-depth" => o.gauge_depth = Some(number(args, i, a)? * 1e-3),
            "--back-to-back" => o.back_to_back = Some(number(args, i, a)? * 1e-3),
            "--window" => o.window = Some(number(args, i, a)?),
            "--set" => o.set.push(assignment(args, i)?),
            other => return Err(format!("run: unknown option '{other}'\n\n{HELP}")),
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
    if let Some(w) = o.window {
        let a = p.analysis_position();
        p.wear.map.s_begin = a - 0.5 * w;
        p.wear.map.s_end = a + 0.5 * w;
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
    p.validate()?;
    Ok(p)
}

/// Run the subcommand.
pub fn run(args: &[String]) -> Result<(), String> {
    let Some(o) = parse(args)? else {
        println!("{HELP}");
        return Ok(());
    };
    let p = params_of(&o)?;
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

/// A summary like the paper's Table 1 at the analysis section (rows as in the paper, columns
/// wheels 1..4, then wheelsets and rails).
pub fn table(p: &CurvingParams, o: &CurvingOutputs) -> String {
    let w = &o.wheels_at_analysis;
    let d = &o.dynamics_at_analysis;
    let mut s = format!(
        "Analysis section s = {:.1} m: v = {:.0} km/h, h = {:.0} mm, rail cant 1:{:.0}, R = {:.0} m; passes {} (real {:.3})\n",
        p.analysis_position(),
        p.dynamics.solver.speed * 3.6,
        p.dynamics.route.superelevation * 1e3,
        1.0 / p.placement.cant.tan(),
        p.dynamics.route.radius,
        o.passes,
        o.real_passes
    );
    s.push_str(&format!(
        "{:<44}{:>12}{:>12}{:>12}{:>12}\n",
        "", "wheel 1", "wheel 2", "wheel 3", "wheel 4"
    ));
    let row = |name: &str, f: &dyn Fn(usize) -> f64, fmt: &dyn Fn(f64) -> String| {
        let mut r = format!("{name:<44}");
        for k in 0..4 {
            r.push_str(&format!("{:>12}", fmt(f(k))));
        }
        r.push('\n');
        r
    };
    let f1 = |v: f64| format!("{v:.1}");
    let f3 = |v: f64| format!("{v:.3}");
    let e = |v: f64| format!("{v:.3e}");
    s += &row("Normal load (kN)", &|k| w[k].normal_load * 1e-3, &f1);
    s += &row("Vertical load, dynamics (kN)", &|k| d.wheels[k].vertical_load * 1e-3, &f1);
    s += &row("Lateral creep force (kN)", &|k| w[k].creep_force_lat * 1e-3, &f1);
    s += &row("Longitudinal creep force (kN)", &|k| w[k].creep_force_long * 1e-3, &f1);
    s += &row("Maximum normal pressure (MPa)", &|k| w[k].max_pressure * 1e-6, &f1);
    s += &row("Maximum lateral traction (MPa)", &|k| w[k].max_traction_lat * 1e-6, &f1);
    s += &row("Maximum longitudinal traction (MPa)", &|k| w[k].max_traction_long * 1e-6, &f1);
    s += &row("Contact / stick / slip area (mm2)", &|k| w[k].contact_area * 1e6, &f1);
    s += &row("  stick area (mm2)", &|k| w[k].stick_area * 1e6, &f1);
    s += &row("  slip area (mm2)", &|k| w[k].slip_area * 1e6, &f1);
    s += &row("Contact angle (rad)", &|k| w[k].contact_angle, &f3);
    s += &row("Contact position on the rail (mm)", &|k| w[k].rail_y * 1e3, &f1);
    s += &row("Wear volume, last pass (mm3/mm)", &|k| o.wear_volume_at_analysis[k] * 1e6, &e);
    s.push_str(&format!("{:<44}{:>12}{:>12}\n", "", "wheelset 1", "wheelset 2"));
    let ws = &o.wheelsets_at_analysis;
    s.push_str(&format!(
        "{:<44}{:>12.3}{:>12.3}\n",
        "Wheelset lateral displacement (mm)",
        ws[0].lateral * 1e3,
        ws[1].lateral * 1e3
    ));
    s.push_str(&format!(
        "{:<44}{:>12.3}{:>12.3}\n",
        "Wheelset attack angle (deg)",
        ws[0].attack_angle.to_degrees(),
        ws[1].attack_angle.to_degrees()
    ));
    s.push_str(&format!("{:<44}{:>12}{:>12}\n", "", "left/high", "right/low"));
    let r = &o.rails;
    s.push_str(&format!(
        "{:<44}{:>12.3e}{:>12.3e}\n",
        "Worn area, analysis section (mm2)",
        r[0].worn_area * 1e6,
        r[1].worn_area * 1e6
    ));
    s.push_str(&format!(
        "{:<44}{:>12.3e}{:>12.3e}\n",
        "Largest wear depth (mm)",
        r[0].max_depth * 1e3,
        r[1].max_depth * 1e3
    ));
    s.push_str(&format!(
        "{:<44}{:>12.3e}{:>12.3e}",
        "Cumulative wear volume (mm3)",
        r[0].cumulative_volume * 1e9,
        r[1].cumulative_volume * 1e9
    ));
    s
}
