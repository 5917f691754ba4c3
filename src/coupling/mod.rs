//! The coupled curving run: the paper's Fig. 2 loop closed.
//!
//! [`CurvingRun`] holds the vehicle-track dynamics ([`crate::dynamics::Simulation`]), the contact
//! geometry (direct search [`WheelsetGeometryModel`] and the [`ContactTable`]; the dynamics sees
//! both as [`TableWithSearch`]: the table, and the search at the wheelset's roll near the flank),
//! one Kalker solver ([`ContactSolver`], warm-started per wheel) and the rail wear map
//! ([`RailWearMap`]). Its plain serde state is [`CurvingState`]; the trait objects and caches are
//! rebuilt from [`CurvingParams`] ([`CurvingRun::from_state`]), the contact geometry and table
//! reused ([`SharedGeometry`], [`CurvingRun::from_state_shared`], [`CurvingRun::restore`]) when
//! the state's table wear is theirs. The speed changes without a rebuild
//! ([`CurvingRun::set_speed`]).
//!
//! The loop, per contact sample (a route position of a wheelset: every `sampling.spacing`,
//! every `sampling.analysis_spacing` in the analysis section; each sample stands for the rail
//! length between its neighbours' midpoints, the samples of a wear-map section covering it
//! exactly once):
//! 1. the dynamics is advanced in uniform steps (no longer than its internal step); a sample is
//!    taken at the end of the step that crossed it (at most one internal step late);
//! 2. for both wheels of the wheelset: normal load (primary contact), creepages and contact
//!    angle from the dynamics' outputs; the gap grid from the direct search at the wheelset's
//!    current pose (lateral, yaw and rail offsets of the track) plus the rail's current wear on
//!    the grid (eq. 5's w, `RailWearMap::wear_on_contact_grid`); normal then steady tangential
//!    (or transient, the analysis-section option of Fig. 13);
//! 3. frictional power -> strip depths (`wear::work`, eqs. 9-12) -> `stage` into the map;
//! 4. the accumulated wear depth at each wheel's contact point (`depth_at_smooth_s`) is the
//!    dynamics' U_wk (eq. 1, `Simulation::set_wear_depth`).
//!
//! The dynamics takes the sub-steps that provably end before the next sample in one call (one
//! evaluation of its outputs per call). Rows of a (widened) gap grid beside the rail head carry
//! no contact (`GapGrid::off_rail`, e.g. at cant 1:20 where the tread and gauge-corner
//! contacts lie 22 mm apart). The rail wear outputs show the current pass so far (the staged
//! wear at the scale it would be committed at); the gap and U_wk see committed wear only.
//!
//! At the end of a pass (the trailing wheelset past the route's end) the staged pass is
//! committed at the current scale; when the step guard refuses it (`StepTooLarge`), it is
//! committed at `scale / sub_steps` and the following passes run at that smaller scale (the
//! real passes represented are counted). If passes remain, the vehicle restarts at the route
//! start (its initial quasi-static state) on the worn rails.
//!
//! Worn profile in the contact search (a decision the brief leaves open). The table the
//! dynamics sees, and the direct search for the gap grids, use the rail profile worn by a
//! reference wear `table_wear`: the cell-by-cell minimum of the wear over the circle's map
//! sections, i.e. the worn profile every circle section has at least. It starts at zero and is
//! renewed (table rebuilt, a few hundred direct searches) at the end of a pass when that
//! minimum has grown by `wear.table_rebuild_depth` (default 0.1 mm) anywhere. The exact local
//! wear enters through the residual `local - table_wear`, >= 0 in the circle: added to the gap
//! (eq. 5) and used as U_wk (eq. 1). Outside the circle (transitions, tangents with less wear)
//! the residual would be negative; it is clipped at 0 there, so these sections see the circle's
//! reference profile (error bounded by `table_wear`, zero until the first rebuild).
//!
//! Known simplifications: only the primary (tread) contact of a wheel is solved by Kalker's
//! method (a flange contact's own creepages are not reported by the dynamics); the table ignores
//! gauge widening and rail roll (the gap grid's direct search does not); the flexible track
//! starts undeflected (the first metres of tangent settle it); after a wheelset's last sample
//! its U_wk keeps the last value until the pass ends (at most half a sample length inside the
//! map, then beyond it). S1002 on 60E1 often touches at the tread and the gauge corner at once
//! (one non-Hertzian patch wider than the paper's 16.8 mm grid): such samples are solved on a
//! grid of more elements of the same size (`CurvingOutputs::enlarged_samples` counts them).

pub mod params;
mod pass_end;
mod pipeline;
pub mod sample;

#[cfg(test)]
mod friction_tests;
#[cfg(test)]
mod tests;

pub use params::{ContactLoopParams, CurvingParams, SamplingParams, TableParams, WearLoopParams};
pub use sample::{ContactFields, SampleInput, WheelSample};

use crate::contact::{ContactSolver, Grid, Material};
use crate::dynamics::{SimState, Simulation};
use crate::geometry::{
    ContactTable, SearchSettings, TableWithSearch, TrackPlacement, WheelsetGeometryModel,
    WheelsetPose,
};
use crate::profile::{self, Profile, ProfileKind, SampledWear};
use crate::track::irregularity::source::TrackIrregularity;
use crate::track::RigidTrack;
use crate::track::{FlexibleTrack, TrackModel};
use crate::wear::{RailWearMap, WearError, WearMaterial};
use sample::Warm;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Instant;

/// Per-wheelset figures.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct WheelsetFigures {
    /// Lateral displacement (m) and attack angle (rad).
    pub lateral: f64,
    pub attack_angle: f64,
}

/// Per-rail wear figures at the analysis section and over the route: the committed wear plus
/// the current pass so far (see `CurvingRun::refresh_outputs`).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct RailFigures {
    /// Wear depth across the head (m) at the lateral positions `y` (m, rail profile frame),
    /// analysis section.
    pub y: Vec<f64>,
    pub depth: Vec<f64>,
    /// Worn area of the analysis section (m^2 = m^3 per m of rail) and its largest depth (m).
    pub worn_area: f64,
    pub max_depth: f64,
    /// Cumulative wear volume of the whole mapped rail (m^3).
    pub cumulative_volume: f64,
}

/// Everything the run reports (the FMU's outputs later).
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct CurvingOutputs {
    /// Simulated passes completed, and the real passes they stand for (sum of committed scales).
    pub passes: usize,
    pub real_passes: f64,
    /// Scale of the current pass.
    pub scale: f64,
    /// The latest sample of each wheel k = 1..4 (index k - 1).
    pub wheels: [WheelSample; 4],
    /// The sample nearest the analysis position, held (current pass, or the last one).
    pub wheels_at_analysis: [WheelSample; 4],
    /// Wear volume of the analysis section this pass (m^3 per m of rail) by each wheel: the
    /// samples' wear areas weighted by the rail length each stands for, over the section length.
    pub wear_volume_at_analysis: [f64; 4],
    /// Wheelset lateral displacement and attack angle: current and at the analysis position.
    pub wheelsets: [WheelsetFigures; 2],
    pub wheelsets_at_analysis: [WheelsetFigures; 2],
    /// Per rail (0 left / high, 1 right / low).
    pub rails: [RailFigures; 2],
    /// The dynamics' outputs at the analysis position (Table 1's loads, creep forces, ...).
    pub dynamics_at_analysis: crate::dynamics::Outputs,
    /// Contact samples solved so far and contact table builds.
    pub samples: u64,
    pub table_builds: u64,
    /// Wheel samples solved on a widened grid.
    pub enlarged_samples: u64,
    /// Wheel samples whose grid had rows beside the rail head (no contact there).
    pub clipped_samples: u64,
}

/// Time spent in each part of the loop (s), for the benchmark; not part of the state.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Timings {
    pub dynamics: f64,
    pub geometry: f64,
    pub contact: f64,
    pub wear: f64,
    pub table: f64,
    /// Wheel solves retried on another grid (the patch did not fit, or a ray missed a
    /// profile): wasted geometry and contact work.
    pub retried_solves: u64,
    /// Time of the output refresh after each communication step (s).
    pub outputs: f64,
}

/// A contact sample position: route position and the rail length it stands for.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
struct SamplePoint {
    s: f64,
    length: f64,
    analysis: bool,
}

/// What went into the chosen wheel's analysis-section solve (for users, and for the check
/// that a standalone solve reproduces it exactly).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct HeldSample {
    pub wheel: usize,
    pub pose: WheelsetPose,
    pub input: SampleInput,
    /// Transient steps (0: steady), the grid used and the contact it is centred on.
    pub transient_steps: usize,
    pub nx: usize,
    pub ny: usize,
    pub centre_contact: usize,
    /// The rail wear on the grid (eq. 5's w, m) and the warm start used.
    pub wear: Vec<f64>,
    pub warm: Option<Warm>,
}

/// The plain state of a run (serializable; restore with [`CurvingRun::from_state`]).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CurvingState {
    pub sim: SimState,
    /// The vehicle's state at the start of a pass (quasi-static at the route start).
    pub start: SimState,
    pub map: RailWearMap,
    /// Passes completed and the scale of the current pass.
    pub passes: usize,
    pub scale: f64,
    pub real_passes: f64,
    /// Index of the next contact sample of each wheelset.
    pub next_sample: [usize; 2],
    /// Warm starts per wheel.
    pub warm: Vec<Option<Warm>>,
    /// The wear the table's rail profiles carry, per rail (see the module doc).
    pub table_wear: [SampledWear; 2],
    /// Distance of each wheelset's analysis-nearest sample from the analysis position (m) in
    /// this pass (to hold the nearest).
    pub analysis_distance: [f64; 2],
    /// Frictional work fed to each rail this run, projected on the rail's y (J): sum over
    /// samples of work per metre x cos(contact plane inclination) x sample length x scale.
    pub fed_work: [f64; 2],
    /// Same, staged in the current pass (before scale).
    pub pass_work: [f64; 2],
    /// True when all passes are done (the dynamics then runs on without the wear loop).
    pub finished: bool,
    pub outputs: CurvingOutputs,
    /// Grid of each wheel's next solve (nx, ny, contact the grid is centred on).
    pub grid_hint: Vec<(usize, usize, usize)>,
    /// The chosen wheel's fields at the analysis position, and what went into its solve.
    pub fields: Option<ContactFields>,
    pub held: Option<HeldSample>,
}

/// What a run's contact geometry is built from, besides the table wear: profiles (names or
/// paths, and the directory relative names are resolved in), placement, table settings.
#[derive(Clone, Debug, PartialEq)]
struct GeometryKey {
    wheel_profile: String,
    rail_profile: String,
    resources_dir: Option<PathBuf>,
    placement: TrackPlacement,
    table: TableParams,
}

impl GeometryKey {
    fn of(params: &CurvingParams, resources_dir: Option<&Path>) -> Self {
        GeometryKey {
            wheel_profile: params.wheel_profile.clone(),
            rail_profile: params.rail_profile.clone(),
            resources_dir: resources_dir.map(Path::to_path_buf),
            placement: params.placement,
            table: params.table.clone(),
        }
    }
}

/// The contact geometry of a run: the direct-search model and the contact table the dynamics
/// sees, both from the unworn rail worn by `table_wear` (see the module doc). Immutable once
/// built and shared (`Arc`) between a run and the parked copies of its states, so that a state
/// restored with the same table wear needs no new table (the table build is most of a run's
/// construction time: about 1 s of the default case's 1.1 s in release).
#[derive(Debug)]
pub struct SharedGeometry {
    key: GeometryKey,
    /// The wear (per rail) the rail profiles of `geometry` and `table` carry.
    pub table_wear: [SampledWear; 2],
    pub geometry: Arc<WheelsetGeometryModel>,
    pub table: Arc<ContactTable>,
}

/// The coupled curving run.
pub struct CurvingRun {
    params: CurvingParams,
    resources_dir: Option<PathBuf>,
    unworn_rail: Profile,
    shared: Arc<SharedGeometry>,
    /// The track irregularity along the route (none by default), regenerated from the
    /// parameters whenever the run is built (a restored state gets the same track).
    irregularity: Option<Arc<TrackIrregularity>>,
    sim: Simulation,
    /// Contact solvers of each wheelset: the paper's grid, then the widened grids (see
    /// `pipeline::Sampler::solve_enlarging`).
    solvers: [Vec<((usize, usize), ContactSolver)>; 2],
    samples: Vec<SamplePoint>,
    material: WearMaterial,
    state: CurvingState,
    pub timings: Timings,
}

/// [`CurvingRun::pass_end`] of a run's parameters and wear map.
fn pass_end_of(params: &CurvingParams, map: &RailWearMap) -> f64 {
    map.params().s_end - params.dynamics.vehicle.wheelset_offset(1)
}

fn wear_err(e: WearError) -> String {
    e.to_string()
}

fn resolve_profile(name: &str, kind: ProfileKind, dir: Option<&Path>) -> Result<Profile, String> {
    if profile::builtin(name).is_some() || Path::new(name).is_absolute() || dir.is_none() {
        return profile::resolve(name, kind).map_err(|e| e.to_string());
    }
    let path = dir.map(|d| d.join(name)).unwrap_or_default();
    profile::resolve(&path.to_string_lossy(), kind).map_err(|e| e.to_string())
}

/// The contact samples over the map: each section gets n equal parts (n from the spacing that
/// applies there), one sample at each part's centre.
fn sample_points(
    map: &RailWearMap,
    analysis_section: usize,
    spacing: f64,
    analysis_spacing: f64,
) -> Result<Vec<SamplePoint>, String> {
    let mut out = Vec::new();
    for i in 0..map.section_count() {
        let (a, b) = map.section_bounds(i).map_err(wear_err)?;
        let analysis = i == analysis_section;
        let h = if analysis { analysis_spacing } else { spacing };
        let n = (((b - a) / h) - 1e-9).ceil().max(1.0) as usize;
        let len = (b - a) / n as f64;
        for k in 0..n {
            out.push(SamplePoint { s: a + (k as f64 + 0.5) * len, length: len, analysis });
        }
    }
    Ok(out)
}

/// The most internal (Zhai) steps one call of [`CurvingRun::step`] may take.
pub const MAX_SUBSTEPS_PER_CALL: f64 = 2.0e7;

impl CurvingRun {
    /// Build a run: profiles (built-in S1002 / 60E1, or files relative to `resources_dir`), the
    /// geometry model and its contact table, the track (flexible or rigid), the dynamics, the
    /// contact solver and the wear map over the route.
    pub fn new(params: CurvingParams, resources_dir: Option<&Path>) -> Result<Self, String> {
        Self::build(params, resources_dir, None)
    }

    /// [`Self::new`], with the contact geometry `shared` instead of a new one when it was built
    /// for the same profiles, placement and table settings (its table wear is then the run's:
    /// only for [`Self::from_state_shared`], whose state replaces the start state).
    fn build(
        params: CurvingParams,
        resources_dir: Option<&Path>,
        shared: Option<&Arc<SharedGeometry>>,
    ) -> Result<Self, String> {
        params.validate()?;
        let wheel = resolve_profile(&params.wheel_profile, ProfileKind::Wheel, resources_dir)
            .map_err(|e| format!("wheel_profile: {e}"))?;
        let rail = resolve_profile(&params.rail_profile, ProfileKind::Rail, resources_dir)
            .map_err(|e| format!("rail_profile: {e}"))?;
        let key = GeometryKey::of(&params, resources_dir);
        let shared = match shared {
            Some(g) if g.key == key => Arc::clone(g),
            _ => {
                let geometry = WheelsetGeometryModel::with_sides(
                    [wheel.clone(), wheel],
                    [rail.clone(), rail.clone()],
                    params.placement,
                    SearchSettings::default(),
                )?;
                let table = Arc::new(Self::build_table(&params, &geometry)?);
                Arc::new(SharedGeometry {
                    key,
                    table_wear: Default::default(),
                    geometry: Arc::new(geometry),
                    table,
                })
            }
        };
        let w = &params.wear;
        let map = RailWearMap::new(w.map.clone()).map_err(wear_err)?;
        let irregularity = Self::build_irregularity(&params, resources_dir)?;
        let mut sim = Self::build_sim(&params, &shared, &irregularity)?;
        // Derive the internal step now, so that the start state is all finite (serializable).
        sim.internal_step()?;
        let start = sim.state().clone();
        let base = (params.contact.nx, params.contact.ny);
        let solvers = [
            vec![(base, Self::build_solver(&params.contact)?)],
            vec![(base, Self::build_solver(&params.contact)?)],
        ];
        let analysis_section = map.section_index(params.analysis_position()).map_err(wear_err)?;
        let samples = sample_points(
            &map,
            analysis_section,
            params.sampling.spacing,
            params.sampling.analysis_spacing,
        )?;
        let material = WearMaterial {
            wear_coefficient: w.coefficient.max(f64::MIN_POSITIVE),
            density: w.density,
        };
        let state = CurvingState {
            sim: start.clone(),
            start,
            map,
            passes: 0,
            scale: w.scale,
            real_passes: 0.0,
            next_sample: [0, 0],
            warm: vec![None; 4],
            table_wear: [SampledWear::default(), SampledWear::default()],
            analysis_distance: [f64::MAX; 2],
            fed_work: [0.0; 2],
            pass_work: [0.0; 2],
            finished: false,
            outputs: CurvingOutputs { scale: w.scale, table_builds: 1, ..Default::default() },
            fields: None,
            held: None,
            grid_hint: vec![(params.contact.nx, params.contact.ny, 0); 4],
        };
        let resources_dir = resources_dir.map(Path::to_path_buf);
        let mut run = CurvingRun {
            params,
            resources_dir,
            unworn_rail: rail,
            shared,
            irregularity,
            sim,
            solvers,
            samples,
            material,
            state,
            timings: Timings::default(),
        };
        run.skip_samples_behind();
        run.refresh_outputs()?;
        Ok(run)
    }

    fn build_table(
        params: &CurvingParams,
        geometry: &WheelsetGeometryModel,
    ) -> Result<ContactTable, String> {
        let t = &params.table;
        ContactTable::build(geometry, (t.y_min, t.y_max), t.y_count, &t.yaw)
    }

    /// The dynamics on the shared geometry: its table, with the direct search at the actual
    /// roll near the flange ([`TableWithSearch`]).
    fn build_sim(
        params: &CurvingParams,
        shared: &SharedGeometry,
        irregularity: &Option<Arc<TrackIrregularity>>,
    ) -> Result<Simulation, String> {
        Self::build_sim_with(params, shared, irregularity, &Default::default())
    }

    /// The irregularity the parameters ask for over the route, with 30 m to spare at both
    /// ends (the wheelsets run ahead of and behind the bogie centre).
    fn build_irregularity(
        params: &CurvingParams,
        resources_dir: Option<&Path>,
    ) -> Result<Option<Arc<TrackIrregularity>>, String> {
        const MARGIN: f64 = 30.0;
        let end = params.dynamics.route.length() + MARGIN;
        TrackIrregularity::build(&params.irregularity, resources_dir, -MARGIN, end)
            .map(|t| t.map(Arc::new))
            .map_err(|e| e.to_string())
    }

    /// [`Self::build_sim`] with inputs in force at the start equilibrium.
    fn build_sim_with(
        params: &CurvingParams,
        shared: &SharedGeometry,
        irregularity: &Option<Arc<TrackIrregularity>>,
        inputs: &crate::dynamics::ExternalInputs,
    ) -> Result<Simulation, String> {
        let geometry =
            Arc::new(TableWithSearch::new(Arc::clone(&shared.table), Arc::clone(&shared.geometry)));
        let half = params.dynamics.vehicle.half_wheelbase;
        let track: Box<dyn TrackModel> = if params.flexible_track {
            Box::new(FlexibleTrack::centred(params.track.clone(), half).map_err(|e| e.to_string())?)
        } else {
            Box::new(RigidTrack::new(half))
        };
        Simulation::with_irregularity(
            params.dynamics.clone(),
            track,
            geometry,
            inputs,
            irregularity.clone(),
        )
    }

    fn build_solver(c: &ContactLoopParams) -> Result<ContactSolver, String> {
        ContactSolver::new(
            Grid { nx: c.nx, ny: c.ny, dx: c.dx, dy: c.dy },
            Material { shear_modulus: c.shear_modulus, poisson: c.poisson },
        )
        .map_err(String::from)
    }

    /// Rebuild a run from its parameters and a state (a snapshot): the geometry and table from
    /// the state's table wear, the dynamics, the solver.
    pub fn from_state(
        params: CurvingParams,
        resources_dir: Option<&Path>,
        state: CurvingState,
    ) -> Result<Self, String> {
        Self::from_state_shared(params, resources_dir, state, None)
    }

    /// [`Self::from_state`] reusing the contact geometry `shared` (of this or another run, see
    /// [`Self::shared_geometry`]) when it was built for the same profiles, placement and table
    /// settings and carries the state's table wear: no table is built then. The result is the
    /// same, bit for bit (the geometry and table are functions of those inputs).
    pub fn from_state_shared(
        params: CurvingParams,
        resources_dir: Option<&Path>,
        state: CurvingState,
        shared: Option<&Arc<SharedGeometry>>,
    ) -> Result<Self, String> {
        let reuse = shared.filter(|g| g.table_wear == state.table_wear);
        let mut run = CurvingRun::build(params, resources_dir, reuse)?;
        if state.map.params() != run.state.map.params() {
            return Err(
                "curving state: its wear map does not match the parameters' route and map settings"
                    .into(),
            );
        }
        let worn = state.table_wear.iter().any(|w| w.depth.iter().any(|d| *d > 0.0));
        if run.shared.table_wear != state.table_wear && worn {
            run.rebuild_geometry(&state.table_wear)?;
        }
        run.sim.set_state(state.sim.clone())?;
        run.state = state;
        Ok(run)
    }

    /// Restore a state of this run (same parameters) in place: the contact geometry and table
    /// are kept when the state's table wear is the current one, else rebuilt for it. Continues
    /// bit-identically to [`Self::from_state`] with the same state.
    pub fn restore(&mut self, state: CurvingState) -> Result<(), String> {
        if state.map.params() != self.state.map.params() {
            return Err(
                "curving state: its wear map does not match the parameters' route and map settings"
                    .into(),
            );
        }
        if state.table_wear != self.shared.table_wear {
            let fresh =
                Self::from_state(self.params.clone(), self.resources_dir.as_deref(), state)?;
            *self = fresh;
            return Ok(());
        }
        self.sim.set_state(state.sim.clone())?;
        self.state = state;
        Ok(())
    }

    /// Set the running speed (m/s) for the next steps (the FMU's tunable `speed`): the
    /// dynamics' state takes it (outputs re-evaluated at it), nothing is rebuilt. Bit-identical
    /// to rebuilding the run from its state with the new speed.
    pub fn set_speed(&mut self, speed: f64) -> Result<(), String> {
        let mut st = self.sim.state().clone();
        st.speed = speed;
        crate::dynamics::params::check_value("solver.speed", speed)?;
        self.sim.set_state(st)?;
        self.state.sim = self.sim.state().clone();
        let t = Instant::now();
        let r = self.refresh_outputs();
        self.timings.outputs += t.elapsed().as_secs_f64();
        r
    }

    /// Set the dynamics' inputs for the next steps (the FMU's inputs, held over each step):
    /// the outputs are re-evaluated with them; equal inputs change nothing.
    pub fn set_inputs(&mut self, inputs: &crate::dynamics::ExternalInputs) -> Result<(), String> {
        if *inputs == self.sim.state().inputs {
            return Ok(());
        }
        self.sim.set_inputs(inputs)?;
        self.state.sim = self.sim.state().clone();
        let t = Instant::now();
        let r = self.refresh_outputs();
        self.timings.outputs += t.elapsed().as_secs_f64();
        r
    }

    /// At the start (before the first step): place the vehicle in its start equilibrium with
    /// `inputs` in force (the inputs set before fmi2ExitInitializationMode), which is then also
    /// the start of every further pass. Default inputs leave the run as built.
    pub fn start_with_inputs(
        &mut self,
        inputs: &crate::dynamics::ExternalInputs,
    ) -> Result<(), String> {
        if *inputs == self.sim.state().inputs {
            return Ok(());
        }
        let mut sim = Self::build_sim_with(&self.params, &self.shared, &self.irregularity, inputs)?;
        sim.internal_step()?;
        self.sim = sim;
        self.state.sim = self.sim.state().clone();
        self.state.start = self.sim.state().clone();
        self.refresh_outputs()
    }

    /// The contact geometry and table of the run, shareable with a restored run.
    pub fn shared_geometry(&self) -> &Arc<SharedGeometry> {
        &self.shared
    }

    pub fn params(&self) -> &CurvingParams {
        &self.params
    }
    pub fn state(&self) -> &CurvingState {
        &self.state
    }
    pub fn outputs(&self) -> &CurvingOutputs {
        &self.state.outputs
    }
    pub fn simulation(&self) -> &Simulation {
        &self.sim
    }
    pub fn geometry(&self) -> &WheelsetGeometryModel {
        &self.shared.geometry
    }
    pub fn wear_map(&self) -> &RailWearMap {
        &self.state.map
    }
    /// The route position where a pass ends (bogie centre: the trailing wheelset past the map).
    pub fn pass_end(&self) -> f64 {
        pass_end_of(&self.params, &self.state.map)
    }

    /// Advance samples that lie behind the wheelsets (at the start of a pass).
    fn skip_samples_behind(&mut self) {
        let s = self.sim.state().s;
        for i in 0..2 {
            let sw = s + self.params.dynamics.vehicle.wheelset_offset(i);
            let n = self.samples.partition_point(|p| p.s < sw - 1e-9);
            self.state.next_sample[i] = n;
        }
    }

    /// Advance the run by dt (s): the dynamics in equal steps no longer than its internal step,
    /// each followed by the contact samples its end has crossed (at most one internal step,
    /// about 1.5 mm of travel at 120 km/h, late) and, at the route's end, the pass logic. The
    /// dynamics' steps stay uniform within a communication step, as without the loop (splitting
    /// them at the sample positions gave irregular Zhai steps).
    pub fn step(&mut self, dt: f64) -> Result<(), String> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(format!("curving run: step dt = {dt} s must be positive and finite"));
        }
        let h_max = self.sim.internal_step()?;
        // A step that needs more internal steps than a call can take in reasonable time (~10
        // minutes at ~30 us each) is refused at once instead of hanging the importer.
        if dt / h_max > MAX_SUBSTEPS_PER_CALL {
            return Err(format!(
                "curving run: a step of {dt} s needs {:.3e} internal steps of {h_max:.3e} s, more than the \
                 {MAX_SUBSTEPS_PER_CALL:.0e} one call may take: split it into smaller communication steps",
                dt / h_max
            ));
        }
        let n = (dt / h_max).ceil().max(1.0) as usize;
        let h = dt / n as f64;
        let mut left = n;
        while left > 0 {
            if self.run_segment(h, &mut left)? {
                self.end_pass()?;
            }
        }
        self.state.sim = self.sim.state().clone();
        let t = Instant::now();
        let r = self.refresh_outputs();
        self.timings.outputs += t.elapsed().as_secs_f64();
        r
    }

    /// Sub-steps of `h` until `left` is 0 or the pass end is reached (true): the dynamics here,
    /// the contact samples on one sampler per wheelset (each on a worker thread when
    /// `sampling.contact_thread`, see [`pipeline`]), their results applied afterwards in
    /// sample order.
    fn run_segment(&mut self, h: f64, left: &mut usize) -> Result<bool, String> {
        let (warm0, warm1) = self.state.warm.split_at_mut(2);
        let (hint0, hint1) = self.state.grid_hint.split_at_mut(2);
        let [solvers0, solvers1] = &mut self.solvers;
        let sampler = |wheelset, solvers, warm, grid_hint| pipeline::Sampler {
            wheelset,
            shared: &self.shared,
            params: &self.params,
            material: &self.material,
            map: &self.state.map,
            table_wear: &self.state.table_wear,
            solvers,
            warm,
            grid_hint,
            timings: Timings::default(),
        };
        let samplers = [sampler(0, solvers0, warm0, hint0), sampler(1, solvers1, warm1, hint1)];
        let mut drive = pipeline::Drive {
            params: &self.params,
            shared: &self.shared,
            samples: &self.samples,
            sim: &mut self.sim,
            map: &self.state.map,
            table_wear: &self.state.table_wear,
            next_sample: &mut self.state.next_sample,
            analysis_distance: &mut self.state.analysis_distance,
            outputs: &mut self.state.outputs,
            timings: &mut self.timings,
            finished: self.state.finished,
            recorded: 0,
        };
        let threaded = self.params.sampling.contact_thread && drive.expects_samples(h, *left);
        let (ended, results, failure, t) = pipeline::run(&mut drive, samplers, h, left, threaded);
        self.timings.geometry += t.geometry;
        self.timings.contact += t.contact;
        self.timings.retried_solves += t.retried_solves;
        let ta = Instant::now();
        let applied = results.into_iter().try_for_each(|r| self.apply_sample(r));
        self.timings.wear += ta.elapsed().as_secs_f64();
        let ended = ended?;
        failure?;
        applied?;
        Ok(ended)
    }

    /// A wheelset's solved sample into the map's staged pass and the outputs.
    fn apply_sample(&mut self, r: pipeline::SampleResult) -> Result<(), String> {
        let point = r.point;
        for (side, wheel) in r.wheels.into_iter().enumerate() {
            let k = 2 * r.i + side;
            let ws = match wheel {
                None => WheelSample { s: point.s, ..Default::default() },
                Some(w) => {
                    if self.params.wear.coefficient > 0.0 {
                        self.state
                            .map
                            .stage(side, point.s, &w.strips, point.length)
                            .map_err(wear_err)?;
                    }
                    self.state.pass_work[side] += w.sample.work_per_metre * w.cosa * point.length;
                    if point.analysis {
                        let sec = self.state.map.section_index(point.s).map_err(wear_err)?;
                        let l = self.state.map.section_bounds(sec).map_err(wear_err)?;
                        self.state.outputs.wear_volume_at_analysis[k] +=
                            w.sample.wear_area * point.length / (l.1 - l.0);
                    }
                    self.state.outputs.enlarged_samples += u64::from(w.enlarged);
                    self.state.outputs.clipped_samples += u64::from(w.clipped);
                    if w.fields.is_some() {
                        self.state.fields = w.fields;
                    }
                    if w.held.is_some() {
                        self.state.held = w.held;
                    }
                    w.sample
                }
            };
            self.state.outputs.wheels[k] = ws;
            if r.nearer {
                self.state.outputs.wheels_at_analysis[k] = ws;
            }
        }
        Ok(())
    }

    /// Refresh the current-value outputs from the dynamics and the map. The rail figures
    /// include the current pass so far: the staged wear at the scale it would be committed at
    /// now ([`Self::commit_scale`]), so that they grow as the wheels pass and do not jump at
    /// the pass end (when the guard's sub-step count does not change in between).
    fn refresh_outputs(&mut self) -> Result<(), String> {
        let staged_scale = if self.state.map.has_pending() { self.commit_scale()? } else { 0.0 };
        let out = self.sim.outputs();
        let o = &mut self.state.outputs;
        for i in 0..2 {
            o.wheelsets[i] = WheelsetFigures {
                lateral: out.wheelsets[i].lateral,
                attack_angle: out.wheelsets[i].attack_angle,
            };
        }
        o.passes = self.state.passes;
        o.real_passes = self.state.real_passes;
        o.scale = self.state.scale;
        let a = self.params.analysis_position();
        for rail in 0..2 {
            let f = self
                .state
                .map
                .section_figures_with_staged(rail, a, staged_scale)
                .map_err(wear_err)?;
            o.rails[rail] = RailFigures {
                y: f.y,
                depth: f.depth,
                worn_area: f.worn_area,
                max_depth: f.max_depth,
                cumulative_volume: self
                    .state
                    .map
                    .total_volume_with_staged(rail, staged_scale)
                    .map_err(wear_err)?,
            };
        }
        Ok(())
    }

    /// Whether all passes are done.
    pub fn finished(&self) -> bool {
        self.state.finished
    }

    /// Run until all passes are done (or `max_time` s of simulated time), in communication
    /// steps of `dt`.
    pub fn run_to_end(&mut self, dt: f64, max_time: f64) -> Result<(), String> {
        let t0 = self.sim.state().time;
        while !self.state.finished {
            if self.sim.state().time - t0 > max_time {
                return Err(format!(
                    "curving run: not finished after {max_time} s of simulated time"
                ));
            }
            self.step(dt)?;
        }
        Ok(())
    }

    /// Write the chosen wheel's analysis-section fields (CSV, or JSON by extension).
    pub fn write_fields(&self, path: &Path) -> Result<(), String> {
        match &self.state.fields {
            Some(f) => f.write(path),
            None => Err(
                "curving run: no contact fields yet (the analysis section has not been reached)"
                    .into(),
            ),
        }
    }
}
