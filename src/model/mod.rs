//! The simulation as the FMU sees it, with no FFI types.
//!
//! - [`Params`]: every parameter of the model, in SI units.
//! - [`Model`]: parameters + simulation state + time. A plain struct (Clone + serde) so that the
//!   FMU can snapshot and serialize the whole simulation ([`snapshot`]).
//! - [`variables`]: the ONE variable table that drives value references, get/set dispatch, start
//!   values, units, the modelDescription.xml ([`xml`]) and the documentation ([`doc`]).
//!
//! Physics parts (geometry, rolling contact, track, vehicle dynamics, wear) are built in their own
//! modules; when one lands, its state goes into [`Model`] and its outputs into the table. Until
//! then the variables it would feed are absent: the FMU never reports a number no model computed.
//!
//! Plugging in a physics part (e.g. the coupled run): keep its plain serde state in a field of
//! [`Model`] (rebuild caches and trait objects from [`Params`] in [`Model::initialize`], which also
//! knows `resources_dir`), advance it in [`Model::do_step`] (sub-stepping internally: the
//! communication step is whatever the importer chooses), and add its outputs as rows in
//! [`variables::table`] (per wheel with [`variables::per_index`], value references as documented
//! there), then regenerate the XML with `cargo run -p fmubuild -- --xml-only`. Snapshots,
//! serialization, Reset and the XML follow from the struct and the table.

pub mod doc;
pub mod doc_groups;
pub mod inputs;
pub mod outputs;
pub mod run;
pub mod snapshot;
pub mod variables;
pub mod xml;

#[cfg(test)]
mod run_tests;

use crate::coupling::CurvingParams;
use run::RunSlot;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// Geometry of the curve of the paper's section 2.1 (Fig. 3): tangent, entry transition
/// (clothoid), circle, exit transition, tangent. Lengths in m.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CurveParams {
    /// Circle radius R_0 (paper: 800 m).
    pub radius: f64,
    /// Length of the circular arc l_c (paper: 200 m).
    pub circle_length: f64,
    /// Length of each transition curve l_ct (paper: 120 m).
    pub transition_length: f64,
    /// Length of the tangent track before and after the curve (not in the paper; 50 m).
    pub tangent_length: f64,
}

/// The wear loop's pass settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct WearSettings {
    /// Simulated vehicle passes of one simulation (`wear.passes`).
    pub passes: i32,
    /// Real passes each simulated pass stands for (`wear.scale`).
    pub scale: f64,
    /// Length (m) of the route interval, centred on the analysis section, that the wear loop
    /// (contact samples and wear map) covers; 0: the whole route (`wear.window`). A pass ends
    /// when the trailing wheelset leaves it.
    pub window: f64,
}

/// Track gauge and wheelset back-to-back (m). A depth or distance of 0 takes the profile
/// pair's own (EN practice 14 mm and 1360 mm; Chinese practice, CHN60 rails and LM or LMA
/// wheels, 16 mm and 1353 mm).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PlacementSettings {
    /// Track gauge between the gauge points (`track.gauge`).
    pub gauge: f64,
    /// Depth of the gauge point below the rail top (`track.gauge_depth`); 0: the rail's own.
    pub gauge_depth: f64,
    /// Back-to-back distance of the wheels (`wheelset.back_to_back`); 0: the wheel's own.
    pub back_to_back: f64,
}

impl Default for PlacementSettings {
    fn default() -> Self {
        PlacementSettings { gauge: 1.435, gauge_depth: 0.0, back_to_back: 0.0 }
    }
}

/// The track model's settings.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TrackSettings {
    /// Modes per rail and direction of the flexible track (paper: 120).
    pub modes: i32,
    /// true: the flexible track of the paper's section 2.2.2; false: a rigid track.
    pub flexible: bool,
    /// true: the flexible track integrated by Newmark's average acceleration
    /// (`solver.track_integrator` 1 of the dynamics' parameter set); false (default): by Zhai's
    /// explicit method with the vehicle.
    #[serde(default)]
    pub newmark: bool,
    /// Track irregularities (not in the paper; default none): a standard spectrum, a file.
    #[serde(default)]
    pub irregularity: crate::track::irregularity::source::IrregularitySettings,
}

/// The rolling-contact solver's grid and the contact sampling along the route.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ContactSettings {
    /// Elements in the rolling direction and across (paper: 21 x 21).
    pub nx: i32,
    pub ny: i32,
    /// Element size in both directions, m (paper: 0.8 mm).
    pub element_size: f64,
    /// Contact sample spacing along the route, m (default 0.1 m).
    pub sample_spacing: f64,
    /// Contact sample spacing inside the analysis section, m (default one element, 0.8 mm).
    pub analysis_sample_spacing: f64,
    /// Transient rolling (the paper's Fig. 13) instead of steady rolling at the analysis section.
    pub transient_at_analysis: bool,
    /// Lateral wheelset positions of the contact-geometry table over -12..12 mm (default 241,
    /// 0.1 mm apart); fewer build faster (the table is built at ExitInitializationMode).
    pub table_points: i32,
    /// Solve the contact samples on worker threads (one per wheelset) beside the dynamics (bit-identical
    /// results; off: one thread, e.g. when many instances run side by side).
    #[serde(default = "worker_thread_default")]
    pub worker_thread: bool,
    /// Hunt and Crossley's damping alpha of the wheel-rail normal contact, s/m (default 1; 0:
    /// the paper's elastic eq. (1); `contact.normal_damping` of the dynamics' parameter set).
    #[serde(default = "normal_damping_default")]
    pub normal_damping: f64,
}

fn worker_thread_default() -> bool {
    true
}

fn normal_damping_default() -> f64 {
    1.0
}

/// All parameters of RailWear, SI units. Defaults: the paper's Table 1 case at 100 km/h.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Params {
    /// Vehicle speed v in m/s (paper: 80, 100, 120 km/h).
    pub speed: f64,
    /// Super-elevation h_t of the outer rail in m (paper: 100-180 mm).
    pub superelevation: f64,
    /// Rail cant alpha_t as a number: 1/40 = 0.025 (paper: 1/20, 1/30, 1/40).
    pub rail_cant: f64,
    /// Coulomb friction coefficient f = f' between wheel and rail (paper: 0.3).
    pub friction_coefficient: f64,
    /// Wear coefficient C_w in kg/J (docs/physics.md: 1e-6 kg/J reproduces the paper's
    /// magnitudes; the paper's 1e-9 kg/(N m) read with work in N/mm).
    pub wear_coefficient: f64,
    /// The curve.
    pub curve: CurveParams,
    /// Wheel profile: a resource name (e.g. "S1002") or a file path.
    pub wheel_profile: String,
    /// Rail profile: a resource name (e.g. "60E1") or a file path.
    pub rail_profile: String,
    /// Passes and scale of the wear loop.
    pub wear: WearSettings,
    /// Track model.
    pub track: TrackSettings,
    /// Where rails and wheels sit: gauge, gauge-point depth, back-to-back (0: the profile
    /// pair's own value, see [`crate::geometry::placement::pair_defaults`]).
    #[serde(default)]
    pub placement: PlacementSettings,
    /// Contact grid and sampling.
    pub contact: ContactSettings,
    /// Where to write the chosen wheel's pressure, traction and stick/slip fields at the analysis
    /// section (CSV, or JSON by the extension); empty: not written.
    pub fields_file: String,
    /// The wheel (1..4) whose fields are kept.
    pub fields_wheel: i32,
    /// true: the vehicle runs at the input `speed_input` (set between steps); false: at the
    /// parameter `speed`.
    #[serde(default)]
    pub speed_from_input: bool,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            speed: 100.0 / 3.6,
            superelevation: 0.100,
            rail_cant: 1.0 / 40.0,
            friction_coefficient: 0.3,
            wear_coefficient: 1.0e-6,
            curve: CurveParams {
                radius: 800.0,
                circle_length: 200.0,
                transition_length: 120.0,
                tangent_length: 50.0,
            },
            wheel_profile: "S1002".to_string(),
            rail_profile: "60E1".to_string(),
            wear: WearSettings { passes: 1, scale: 1.0, window: 0.0 },
            track: TrackSettings {
                modes: 120,
                flexible: true,
                newmark: false,
                irregularity: Default::default(),
            },
            placement: PlacementSettings::default(),
            contact: ContactSettings {
                nx: 21,
                ny: 21,
                element_size: 0.8e-3,
                sample_spacing: 0.1,
                analysis_sample_spacing: 0.8e-3,
                transient_at_analysis: false,
                table_points: 241,
                worker_thread: true,
                normal_damping: normal_damping_default(),
            },
            fields_file: String::new(),
            fields_wheel: 1,
            speed_from_input: false,
        }
    }
}

/// A count parameter (already range-checked by the table) as usize.
fn count(name: &str, v: i32) -> Result<usize, String> {
    usize::try_from(v).map_err(|_| format!("{name} = {v} must not be negative"))
}

impl Params {
    /// Total length of the route: two tangents, two transitions and the circle, in m.
    pub fn route_length(&self) -> f64 {
        2.0 * self.curve.tangent_length
            + 2.0 * self.curve.transition_length
            + self.curve.circle_length
    }

    /// The analysis section's position: the middle of the circle (the paper's Fig. 15), m.
    pub fn analysis_position(&self) -> f64 {
        self.curve.tangent_length + self.curve.transition_length + 0.5 * self.curve.circle_length
    }

    /// The route interval (m) of the wear loop: the whole route, or `wear.window` around the
    /// analysis section.
    pub fn wear_range(&self) -> Option<(f64, f64)> {
        let a = self.analysis_position();
        (self.wear.window > 0.0).then_some((a - 0.5 * self.wear.window, a + 0.5 * self.wear.window))
    }

    /// Simulated time of all passes, s: each pass runs the bogie centre from the route start
    /// until the trailing wheelset has left the wear loop's interval (its end + half the
    /// wheelbase), at the current speed.
    pub fn run_duration(&self, half_wheelbase: f64) -> f64 {
        let end = self.wear_range().map_or(self.route_length(), |r| r.1);
        self.wear.passes.max(1) as f64 * (end + half_wheelbase) / self.speed
    }

    /// The profile name handed to the coupled run: a built-in name as it is, else the resolved
    /// file, else the name (the run then says it was not found).
    fn profile_arg(name: &str, resolved: Option<&Path>) -> String {
        if crate::profile::builtin(name).is_some() {
            return name.trim().to_string();
        }
        resolved.map_or_else(|| name.to_string(), |p| p.to_string_lossy().into_owned())
    }

    /// The coupled run's parameters: the vehicle-track set from `resources/parameters/default.json`
    /// (or the embedded copy when there are no resources), every FMU parameter mapped onto it.
    pub fn curving_params(
        &self,
        resources: Option<&Path>,
        wheel_file: Option<&Path>,
        rail_file: Option<&Path>,
    ) -> Result<CurvingParams, String> {
        let mut c = CurvingParams::paper_default()?;
        if let Some(file) = resources.map(|d| d.join("parameters").join("default.json")) {
            if file.is_file() {
                let text = std::fs::read_to_string(&file)
                    .map_err(|e| format!("{}: {e}", file.display()))?;
                c.dynamics =
                    crate::dynamics::Params::from_json(&text, &file.display().to_string(), &[])?;
            }
        }
        c.dynamics.solver.speed = self.speed;
        let r = &mut c.dynamics.route;
        r.radius = self.curve.radius;
        r.circle = self.curve.circle_length;
        r.transition_in = self.curve.transition_length;
        r.transition_out = self.curve.transition_length;
        r.tangent_in = self.curve.tangent_length;
        r.tangent_out = self.curve.tangent_length;
        r.superelevation = self.superelevation;
        // Rail cant 1/N: the inclination angle atan(1/N) (the placement's convention).
        c.placement.cant = self.rail_cant.atan();
        let pl = &self.placement;
        c.placement.gauge = pl.gauge;
        // 0 takes the pair's own; a value set must be a real one (the table's ranges start at 0
        // for the sentinel and cannot say "0 or from 5 mm").
        if pl.gauge_depth > 0.0 && pl.gauge_depth < 0.005 {
            return Err(format!(
                "track.gauge_depth = {} mm: 0 (the profile pair's own) or 5 to 50 mm below the rail top",
                pl.gauge_depth * 1e3
            ));
        }
        if pl.back_to_back > 0.0 && pl.back_to_back < 1.0 {
            return Err(format!(
                "wheelset.back_to_back = {} mm: 0 (the wheel profile's own) or 1000 to 1600 mm",
                pl.back_to_back * 1e3
            ));
        }
        let set = |v: f64| (v > 0.0).then_some(v);
        c.place_pair(
            &self.wheel_profile,
            &self.rail_profile,
            set(pl.gauge_depth),
            set(pl.back_to_back),
        );
        c.dynamics.contact.friction = self.friction_coefficient;
        c.contact.friction_static = self.friction_coefficient;
        c.contact.friction_kinetic = self.friction_coefficient;
        c.wear.coefficient = self.wear_coefficient;
        c.wear.passes = count("wear.passes", self.wear.passes)?;
        c.wear.scale = self.wear.scale;
        let (s0, s1) = self.wear_range().unwrap_or((0.0, c.dynamics.route.length()));
        c.wear.map.s_begin = s0;
        c.wear.map.s_end = s1;
        c.track.mode_count = count("track.modes", self.track.modes)?;
        c.flexible_track = self.track.flexible;
        if self.track.newmark {
            c.dynamics.solver.track_integrator = 1.0;
        }
        c.contact.nx = count("contact.nx", self.contact.nx)?;
        c.contact.ny = count("contact.ny", self.contact.ny)?;
        c.contact.dx = self.contact.element_size;
        c.contact.dy = self.contact.element_size;
        c.sampling.spacing = self.contact.sample_spacing;
        c.sampling.analysis_spacing = self.contact.analysis_sample_spacing;
        c.sampling.transient_at_analysis = self.contact.transient_at_analysis;
        c.sampling.contact_thread = self.contact.worker_thread;
        c.dynamics.contact.normal_damping = self.contact.normal_damping;
        c.table.y_count = count("contact.table_points", self.contact.table_points)?;
        c.sampling.field_wheel = count("fields_wheel", self.fields_wheel)?;
        c.wheel_profile = Self::profile_arg(&self.wheel_profile, wheel_file);
        c.rail_profile = Self::profile_arg(&self.rail_profile, rail_file);
        // Generated (and its file read) by the run, which knows the resources directory.
        c.irregularity = self.track.irregularity.clone();
        c.validate()?;
        Ok(c)
    }
}

/// File extensions tried when a profile is given as a bare resource name.
pub const PROFILE_EXTENSIONS: [&str; 6] = ["prw", "prr", "whl", "ban", "dat", "txt"];

/// The whole simulation: parameters, state and time.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Model {
    /// The parameters.
    pub params: Params,
    /// Simulation time in s.
    pub time: f64,
    /// Position of the bogie centre along the route, in m (s in the paper's route coordinate);
    /// it restarts at the route start with every pass.
    pub position: f64,
    /// Resolved wheel profile file, when the name or path points to an existing file.
    pub wheel_profile_file: Option<PathBuf>,
    /// Resolved rail profile file, when the name or path points to an existing file.
    pub rail_profile_file: Option<PathBuf>,
    /// The coupled run (vehicle-track dynamics, contact, wear map): live, or parked as its
    /// plain state in a snapshot (rebuilt at the next step). Empty before initialization.
    pub run: RunSlot,
    /// The dynamics' outputs at the current time (wheel loads, creep forces, body motions).
    pub dynamics: crate::dynamics::Outputs,
    /// (passes, route position) of the contact fields last written to `fields_file`.
    pub fields_written: Option<(usize, f64)>,
    /// The inputs (set between steps, held over each step).
    #[serde(default)]
    pub inputs: inputs::Inputs,
    /// Route position of each wheelset (m along the route, restarting with each pass).
    #[serde(default)]
    pub wheelset_positions: [f64; 2],
    /// The unzipped `resources/` directory of the FMU, if any. Not part of the serialized state:
    /// it belongs to the instance that loads a snapshot.
    #[serde(skip)]
    pub resources_dir: Option<PathBuf>,
}

impl Model {
    /// A model with the given parameters at time 0 and position 0.
    pub fn new(params: Params) -> Model {
        Model {
            params,
            time: 0.0,
            position: 0.0,
            wheel_profile_file: None,
            rail_profile_file: None,
            run: RunSlot::Empty,
            dynamics: Default::default(),
            fields_written: None,
            inputs: inputs::Inputs::default(),
            wheelset_positions: [0.0; 2],
            resources_dir: None,
        }
    }

    /// The speed the vehicle runs at in the next step (m/s): the input `speed_input` when
    /// `speed_from_input`, else the parameter `speed`.
    pub fn running_speed(&self) -> f64 {
        if self.params.speed_from_input {
            self.inputs.speed
        } else {
            self.params.speed
        }
    }

    /// Set where the FMU's resources are (None when the importer gave none or it is absent).
    pub fn set_resources_dir(&mut self, dir: Option<PathBuf>) {
        self.resources_dir = dir;
    }

    /// Validates every parameter (ranges of the variable table and the cross checks of the
    /// coupled run), resolves the profile names against the resources directory and builds the
    /// coupled run at its start (quasi-static equilibrium at the route start).
    pub fn initialize(&mut self) -> Result<(), String> {
        self.initialize_with(&variables::table())
    }

    /// [`Model::initialize`] against the rows `vars` (the whole variable table).
    pub fn initialize_with(&mut self, vars: &[Variable]) -> Result<(), String> {
        self.validate_with(vars)?;
        self.wheel_profile_file =
            resolve_profile(&self.params.wheel_profile, self.resources_dir.as_deref());
        self.rail_profile_file =
            resolve_profile(&self.params.rail_profile, self.resources_dir.as_deref());
        let mut cp = self.curving_params()?;
        cp.dynamics.solver.speed = self.running_speed();
        let mut run = crate::coupling::CurvingRun::new(cp, self.resources_dir.as_deref())?;
        run.start_with_inputs(&self.inputs.to_dynamics())?;
        self.run = RunSlot::Live(Box::new(run));
        self.fields_written = None;
        self.after_step()
    }

    /// What initialization tells the user besides errors: (warning?, text) lines, e.g. which
    /// placement the profile pair brought and that the LM wheel is approximate.
    pub fn initialization_notes(&self) -> Vec<(bool, String)> {
        let mut notes = vec![];
        if let Ok(c) = self.curving_params() {
            let pl = &self.params.placement;
            let source = |set: bool| if set { "set" } else { "the profile pair's default" };
            notes.push((
                false,
                format!(
                    "placement: gauge {:.1} mm, gauge point {:.1} mm below the rail top ({}), back-to-back {:.1} mm ({}), contact distance {:.1} mm",
                    c.placement.gauge * 1e3,
                    c.placement.gauge_depth * 1e3,
                    source(pl.gauge_depth > 0.0),
                    c.placement.back_to_back * 1e3,
                    source(pl.back_to_back > 0.0),
                    c.dynamics.route.contact_distance * 1e3
                ),
            ));
        }
        for name in [&self.params.wheel_profile, &self.params.rail_profile] {
            if let Some(b) = crate::profile::builtin(name).filter(|b| b.approximate) {
                notes.push((
                    true,
                    format!(
                        "profile {}: {} is APPROXIMATE (no exact public definition; built from a digitised copy's arcs, see docs/profiles.md)",
                        b.names[0], b.what
                    ),
                ));
            }
        }
        if let Some((begin, length)) = self.run.state().and_then(|st| st.start.irregularity_fade) {
            notes.push((
                true,
                format!(
                    "track irregularity: no quasi-static start on it at the start position; it is faded in from s = {begin} m over {length} m (the run starts on the design track)"
                ),
            ));
        }
        notes
    }

    /// The coupled run's parameters for the current parameters and resources.
    pub fn curving_params(&self) -> Result<CurvingParams, String> {
        self.params.curving_params(
            self.resources_dir.as_deref(),
            self.wheel_profile_file.as_deref(),
            self.rail_profile_file.as_deref(),
        )
    }

    /// Checks every variable of the table against its accepted range, and the state. Builds
    /// the table: a caller that keeps one (an FMU instance) calls [`Model::validate_with`].
    pub fn validate(&self) -> Result<(), String> {
        self.validate_with(&variables::table())
    }

    /// [`Model::validate`] against the rows `vars` (the whole table).
    pub fn validate_with(&self, vars: &[Variable]) -> Result<(), String> {
        for v in vars {
            if v.has_start() && v.set.is_some() {
                v.check(&(v.get)(self, v.index))
                    .map_err(|e| format!("variable '{}': {}", v.name, e))?;
            }
        }
        if !self.time.is_finite() || !self.position.is_finite() {
            return Err(format!(
                "state: time {} s and position {} m must be finite",
                self.time, self.position
            ));
        }
        Ok(())
    }

    /// Sets the start time before the first step (fmi2SetupExperiment's startTime).
    pub fn set_start_time(&mut self, t0: f64) {
        self.time = t0;
    }

    /// Advances the simulation from `t` by `dt` (both in s): the coupled run moves the vehicle
    /// along the route with the speed of this step (speed is tunable between steps), solving
    /// the contacts and wearing the rails on the way.
    ///
    /// Builds the variable table for the speed's range: a caller that keeps the table (an FMU
    /// instance, at every fmi2DoStep) calls [`Model::do_step_with`].
    pub fn do_step(&mut self, t: f64, dt: f64) -> Result<(), String> {
        let vars = variables::table();
        let rows = SpeedRows::of(&vars);
        self.do_step_with(t, dt, rows)
    }

    /// [`Model::do_step`] with the speed's rows of the variable table (the accepted range of the
    /// one in use is checked: the parameter is tunable and the input may change between steps);
    /// a row of None skips that check.
    pub fn do_step_with(&mut self, t: f64, dt: f64, speed: SpeedRows<'_>) -> Result<(), String> {
        if !dt.is_finite() || dt <= 0.0 {
            return Err(format!("do_step: step size {dt} s must be finite and > 0"));
        }
        if !t.is_finite() {
            return Err(format!("do_step: time {t} s must be finite"));
        }
        let (speed_name, row) = if self.params.speed_from_input {
            ("speed_input", speed.input)
        } else {
            ("speed", speed.parameter)
        };
        let speed = self.running_speed();
        row.map_or(Ok(()), |v| v.check(&Value::Real(speed)))
            .map_err(|e| format!("do_step: {speed_name}: {e}"))?;
        let dir = self.resources_dir.as_deref();
        let (params, wheel, rail) =
            (&self.params, &self.wheel_profile_file, &self.rail_profile_file);
        let make = || params.curving_params(dir, wheel.as_deref(), rail.as_deref());
        let run = self.run.live(speed, make, dir)?;
        run.set_inputs(&self.inputs.to_dynamics()).map_err(|e| format!("do_step: {e}"))?;
        run.step(dt)?;
        self.time = t + dt;
        self.after_step()
    }

    /// Copies the run's figures the getters read, and writes the fields file when new fields
    /// arrived.
    fn after_step(&mut self) -> Result<(), String> {
        let RunSlot::Live(run) = &self.run else {
            return Ok(());
        };
        self.dynamics = run.simulation().outputs().clone();
        self.position = run.simulation().state().s;
        let veh = &run.params().dynamics.vehicle;
        self.wheelset_positions = [0, 1].map(|i| self.position + veh.wheelset_offset(i));
        let path = self.params.fields_file.trim();
        if path.is_empty() {
            return Ok(());
        }
        if let Some(f) = &run.state().fields {
            let key = (run.state().passes, f.s);
            if self.fields_written != Some(key) {
                run.write_fields(Path::new(path))
                    .map_err(|e| format!("fields_file '{path}': {e}"))?;
                self.fields_written = Some(key);
            }
        }
        Ok(())
    }
}

use variables::{Value, Variable};

/// Resolves a profile given as a path or as a resource name: an existing file path is taken as
/// it is; otherwise `resources/NAME`, `resources/profiles/NAME` and
/// `resources/profiles/NAME.EXT` for the extensions in [`PROFILE_EXTENSIONS`] are tried.
pub fn resolve_profile(name: &str, resources: Option<&Path>) -> Option<PathBuf> {
    let direct = Path::new(name);
    if direct.is_file() {
        return Some(direct.to_path_buf());
    }
    let res = resources?;
    let mut candidates = vec![res.join(name), res.join("profiles").join(name)];
    for ext in PROFILE_EXTENSIONS {
        candidates.push(res.join("profiles").join(format!("{name}.{ext}")));
    }
    candidates.into_iter().find(|p| p.is_file())
}

/// A quick case for tests and smoke runs, as (FMI variable name, value): a coarser contact
/// table (61 lateral positions, 0.4 mm apart), a rigid track, contact samples every 0.5 m and
/// the wear loop over the 4 m around the analysis section. Initialization takes a third of the
/// default case's time and stepping a tenth; the route, speed and the paper's parameters stay
/// the defaults. Integer and Boolean variables take the value as a number (nonzero: true).
pub const QUICK_CASE: [(&str, f64); 5] = [
    ("contact.table_points", 61.0),
    ("track.flexible", 0.0),
    ("contact.sample_spacing", 0.5),
    ("contact.analysis_sample_spacing", 0.1),
    ("wear.window", 4.0),
];

/// The reduced case for tests: the coupled run's short route (tangent 5 m, transitions 30 m,
/// circle 40 m), rigid track, 20 modes, the wear loop over the 4 m around the analysis section,
/// samples every 0.5 m (0.1 m in the analysis section), the paper's 100 mm and 1:40, at `kmh`.
#[cfg(test)]
pub(crate) fn reduced_params(kmh: f64) -> Params {
    let mut p = Params { speed: kmh / 3.6, ..Default::default() };
    p.curve.tangent_length = 5.0;
    p.curve.transition_length = 30.0;
    p.curve.circle_length = 40.0;
    p.track = TrackSettings {
        modes: 20,
        flexible: false,
        newmark: false,
        irregularity: Default::default(),
    };
    p.contact.sample_spacing = 0.5;
    p.contact.analysis_sample_spacing = 0.1;
    p.wear.window = 4.0;
    p
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A track irregularity that stops the quick case's start (a 1 mm lateral ramp of the left
    /// rail over the first 10 m) is faded in, and initialization says so with a warning naming
    /// where the fade starts and its length; the design track raises none.
    #[test]
    fn a_faded_irregularity_is_a_warning_of_initialization() {
        let dir = std::env::temp_dir().join(format!("rw-model-fade-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("ramp.csv"), "s,ll,lv,rl,rv\n0,0,0,0,0\n10,0.001,0,0,0\n").unwrap();
        let mut p = Params::default();
        p.contact.table_points = 61;
        p.track.flexible = false;
        p.track.irregularity.file = dir.join("ramp.csv").display().to_string();
        let mut m = Model::new(p);
        m.initialize().unwrap();
        std::fs::remove_dir_all(&dir).ok();
        let notes = m.initialization_notes();
        let fade: Vec<_> = notes.iter().filter(|(w, t)| *w && t.contains("faded in")).collect();
        assert_eq!(fade.len(), 1, "{notes:?}");
        assert!(fade[0].1.contains("from s = 1.25 m over 20 m"), "{}", fade[0].1);
    }

    /// The profile pair brings its placement where none is set (LM on CHN60: gauge point 16 mm
    /// below the top, back-to-back 1353 mm, so the tread datums are 1493 mm apart; S1002 on
    /// 60E1: 14 mm, 1360 mm, 1500 mm), values set by the user win, and LM is flagged
    /// approximate in the initialization notes.
    #[test]
    fn profile_pair_brings_its_placement() {
        let mut p = Params::default();
        let c = p.curving_params(None, None, None).unwrap();
        assert_eq!((c.placement.gauge_depth, c.placement.back_to_back), (0.014, 1.360));
        assert!((c.dynamics.route.contact_distance - 1.5).abs() < 1e-12);
        p.wheel_profile = "LM".into();
        p.rail_profile = "chn60".into();
        let c = p.curving_params(None, None, None).unwrap();
        assert_eq!((c.placement.gauge_depth, c.placement.back_to_back), (0.016, 1.353));
        assert!((c.dynamics.route.contact_distance - 1.493).abs() < 1e-12);
        p.placement.gauge_depth = 0.014;
        p.placement.back_to_back = 1.36;
        let c = p.curving_params(None, None, None).unwrap();
        assert_eq!((c.placement.gauge_depth, c.placement.back_to_back), (0.014, 1.36));
        let notes = Model::new(p.clone()).initialization_notes();
        assert!(notes.iter().any(|(w, t)| *w && t.contains("LM") && t.contains("APPROXIMATE")));
        for (depth, b2b, what) in [(0.001, 0.0, "track.gauge_depth"), (0.0, 0.5, "back_to_back")] {
            let q = Params {
                placement: PlacementSettings {
                    gauge: 1.435,
                    gauge_depth: depth,
                    back_to_back: b2b,
                },
                ..p.clone()
            };
            let e = q.curving_params(None, None, None).unwrap_err();
            assert!(e.contains(what) && e.contains("0 (the"), "{e}");
        }
        assert!(notes.iter().any(|(w, t)| !*w && t.contains("back-to-back 1360.0 mm (set)")));
        let notes = Model::new(Params::default()).initialization_notes();
        assert!(notes.iter().all(|(w, _)| !*w), "S1002 / 60E1 raise no warning: {notes:?}");
    }

    /// Every built-in name initializes the coupled run with a resources directory that holds no
    /// file of that name (the FMU's case: built-in names are generated, never looked up).
    #[test]
    fn builtin_pair_initializes_with_resources() {
        let dir = std::env::temp_dir().join(format!("railwear-builtin-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let mut p = reduced_params(100.0);
        p.contact.table_points = 61;
        p.wheel_profile = "LM".into();
        p.rail_profile = "CHN60".into();
        let mut m = Model::new(p);
        m.set_resources_dir(Some(dir.clone()));
        m.initialize().unwrap();
        std::fs::remove_dir_all(&dir).ok();
    }

    #[test]
    fn defaults_are_valid_and_route_length_adds_up() {
        let mut m = Model::new(Params::default());
        m.initialize().unwrap();
        // 2 x 50 + 2 x 120 + 200 = 540 m, exact in binary floating point.
        assert_eq!(m.params.route_length(), 540.0);
    }

    #[test]
    fn position_is_speed_times_time_with_changing_speed() {
        // Analytic reference: the bogie centre starts at s = 0 and moves s = sum v_i dt_i (the
        // speed of each step reaches the dynamics). Tolerance 1e-12 relative (rounding of the
        // sums of the internal sub-steps).
        let mut m = Model::new(reduced_params(100.0));
        m.initialize().unwrap();
        let mut t = 0.0;
        let mut expected = 0.0;
        for (i, kmh) in [100.0, 100.0, 90.0, 90.0, 110.0].into_iter().enumerate() {
            let v = kmh / 3.6;
            m.params.speed = v;
            let dt = 0.02 + 0.01 * i as f64;
            m.do_step(t, dt).unwrap();
            t += dt;
            expected += v * dt;
            assert_eq!(m.run.state().unwrap().sim.speed, v, "step {i}: the run has the new speed");
        }
        assert!(
            (m.position - expected).abs() <= 1e-12 * expected,
            "{} vs {}",
            m.position,
            expected
        );
        assert!((m.time - t).abs() < 1e-12);
    }

    #[test]
    fn stop_time_covers_the_passes() {
        // One pass: route length plus half the wheelbase (trailing wheelset off the route).
        let mut p = Params { speed: 20.0, ..Default::default() };
        p.wear.passes = 3;
        assert_eq!(p.run_duration(1.25), 3.0 * (540.0 + 1.25) / 20.0);
        // A 4 m window around the middle of the circle (50 + 120 + 100 = 270 m): ends at 272 m.
        p.wear.window = 4.0;
        assert_eq!(p.wear_range(), Some((268.0, 272.0)));
        assert_eq!(p.run_duration(1.25), 3.0 * (272.0 + 1.25) / 20.0);
    }

    #[test]
    fn bad_steps_are_refused() {
        let mut m = Model::new(Params::default());
        assert!(m.do_step(0.0, 0.0).is_err());
        assert!(m.do_step(0.0, -1.0).is_err());
        assert!(m.do_step(0.0, f64::NAN).is_err());
        assert!(m.do_step(f64::INFINITY, 0.1).is_err());
        assert_eq!(m.position, 0.0);
    }

    #[test]
    fn validation_names_variable_and_range() {
        let mut m = Model::new(Params::default());
        m.params.friction_coefficient = 5.0;
        let e = m.initialize().unwrap_err();
        assert!(e.contains("friction_coefficient") && e.contains('5'), "{e}");
        let mut m = Model::new(Params::default());
        m.params.wheel_profile.clear();
        let e = m.initialize().unwrap_err();
        assert!(e.contains("wheel_profile"), "{e}");
    }

    #[test]
    fn profiles_resolve_against_resources() {
        let dir = std::env::temp_dir().join(format!("rw-model-res-{}", std::process::id()));
        std::fs::create_dir_all(dir.join("profiles")).unwrap();
        std::fs::write(dir.join("profiles").join("S1002.prw"), "x").unwrap();
        let mut m = Model::new(Params::default());
        m.set_resources_dir(Some(dir.clone()));
        m.initialize().unwrap();
        assert_eq!(m.wheel_profile_file, Some(dir.join("profiles").join("S1002.prw")));
        assert_eq!(m.rail_profile_file, None, "60E1 absent: left unresolved");
        std::fs::remove_dir_all(&dir).unwrap();
    }
}

/// The variable table's rows of the two speed sources, for the range check at every step.
#[derive(Clone, Copy, Default)]
pub struct SpeedRows<'a> {
    /// The tunable parameter `speed`.
    pub parameter: Option<&'a Variable>,
    /// The input `speed_input` (used when `speed_from_input` is true).
    pub input: Option<&'a Variable>,
}

impl<'a> SpeedRows<'a> {
    /// Finds both rows in a table.
    pub fn of(vars: &'a [Variable]) -> Self {
        SpeedRows {
            parameter: vars.iter().find(|v| v.name == "speed"),
            input: vars.iter().find(|v| v.name == "speed_input"),
        }
    }
}
