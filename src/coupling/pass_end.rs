//! The end of a pass (see the module doc of [`super`]): the staged wear committed under the
//! step guard, the contact table renewed when the circle's minimum wear has grown by
//! `wear.table_rebuild_depth`, and the vehicle restarted at the route start if passes remain.

use super::{wear_err, CurvingRun, SharedGeometry};
use crate::profile::{SampledWear, WearDepth};
use crate::track::route::Section;
use std::sync::Arc;
use std::time::Instant;

impl CurvingRun {
    /// End of a pass: commit (with the step guard), rebuild the table if the circle's wear grew
    /// enough, restart the vehicle if passes remain.
    pub(super) fn end_pass(&mut self) -> Result<(), String> {
        let t = Instant::now();
        let scale = self.commit_scale()?;
        if self.params.wear.coefficient > 0.0 {
            self.state.map.commit_pass(scale).map_err(wear_err)?;
        } else {
            self.state.map.discard_pass();
        }
        for r in 0..2 {
            self.state.fed_work[r] += self.state.pass_work[r] * scale;
            self.state.pass_work[r] = 0.0;
        }
        self.state.scale = scale;
        self.state.real_passes += scale;
        self.state.passes += 1;
        self.timings.wear += t.elapsed().as_secs_f64();
        self.maybe_rebuild_table()?;
        if self.state.passes >= self.params.wear.passes {
            self.state.finished = true;
            self.state.next_sample = [self.samples.len(); 2];
            return Ok(());
        }
        let mut start = self.state.start.clone();
        start.time = self.sim.state().time;
        start.speed = self.sim.state().speed;
        start.inputs = self.sim.state().inputs.clone();
        start.wear_depth = [[0.0; 2]; 2];
        self.sim.set_state(start)?;
        self.state.analysis_distance = [f64::MAX; 2];
        self.state.outputs.wear_volume_at_analysis = [0.0; 4];
        self.state.outputs.dynamics_at_analysis = Default::default();
        self.skip_samples_behind();
        Ok(())
    }

    /// The scale the staged pass would be committed at now: the current scale, divided by the
    /// sub-steps the step guard asks for (`RailWearMap::pass_sub_steps_needed`).
    pub(super) fn commit_scale(&self) -> Result<f64, String> {
        let scale = self.state.scale;
        if self.params.wear.coefficient <= 0.0 {
            return Ok(scale);
        }
        let n = self.state.map.pass_sub_steps_needed(scale).map_err(wear_err)?;
        Ok(if n > 1 { scale / n as f64 } else { scale })
    }

    /// The cell-by-cell minimum wear over the circle's map sections, per rail.
    fn circle_minimum_wear(&self) -> Result<[SampledWear; 2], String> {
        let m = &self.state.map;
        let route = &self.params.dynamics.route;
        let y = m.lateral_centres();
        let dy = m.params().lateral_step;
        let mut out = [SampledWear::default(), SampledWear::default()];
        for (rail, o) in out.iter_mut().enumerate() {
            let mut min: Option<Vec<f64>> = None;
            for sec in 0..m.section_count() {
                let (a, b) = m.section_bounds(sec).map_err(wear_err)?;
                if route.section(a) != Section::Circle || route.section(b - 1e-9) != Section::Circle
                {
                    continue;
                }
                let row = m.section_profile(rail, sec).map_err(wear_err)?;
                min = Some(match min {
                    None => row.to_vec(),
                    Some(v) => v.iter().zip(row).map(|(a, b)| a.min(*b)).collect(),
                });
            }
            *o = SampledWear { y0: y[0], dy, depth: min.unwrap_or_default() };
        }
        Ok(out)
    }

    fn maybe_rebuild_table(&mut self) -> Result<(), String> {
        let target = self.circle_minimum_wear()?;
        let grown = (0..2).any(|r| {
            let old = &self.state.table_wear[r];
            target[r].depth.iter().enumerate().any(|(k, d)| {
                let y = target[r].y0 + k as f64 * target[r].dy;
                d - old.depth(y) > self.params.wear.table_rebuild_depth
            })
        });
        if grown {
            self.rebuild_geometry(&target)?;
            self.state.table_wear = target;
            self.state.outputs.table_builds += 1;
        }
        Ok(())
    }

    /// New geometry and table from the unworn rail worn by `wear` (per rail).
    pub(super) fn rebuild_geometry(&mut self, wear: &[SampledWear; 2]) -> Result<(), String> {
        let t = Instant::now();
        let rails = [
            self.unworn_rail.worn(&wear[0]).map_err(|e| e.to_string())?,
            self.unworn_rail.worn(&wear[1]).map_err(|e| e.to_string())?,
        ];
        let geometry = self.shared.geometry.with_rails(rails)?;
        let table = Arc::new(Self::build_table(&self.params, &geometry)?);
        let key = self.shared.key.clone();
        self.shared = Arc::new(SharedGeometry {
            key,
            table_wear: wear.clone(),
            geometry: Arc::new(geometry),
            table,
        });
        let st = self.sim.state().clone();
        self.sim = Self::build_sim(&self.params, &self.shared, &self.irregularity)?;
        self.sim.set_state(st)?;
        self.timings.table += t.elapsed().as_secs_f64();
        Ok(())
    }
}
