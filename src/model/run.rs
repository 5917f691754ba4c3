//! The coupled run as the model holds it: live (the [`CurvingRun`] with its caches and trait
//! objects) or parked (its plain serde [`CurvingState`], as in an FMU state or a serialized
//! blob). Cloning or serializing parks; the next step rebuilds the live run from the parked
//! state with [`CurvingRun::from_state_shared`] (track and solver rebuilt from the parameters;
//! the state, wear map and warm starts restored as they were). A clone of a live run keeps a
//! shared handle on the run's contact geometry and table ([`SharedGeometry`], immutable), so
//! that restoring it (fmi2GetFMUstate / fmi2SetFMUstate) builds no new table when the state's
//! table wear is that geometry's; a deserialized blob has none and is rebuilt in full.

use crate::coupling::{CurvingOutputs, CurvingParams, CurvingRun, CurvingState, SharedGeometry};
use serde::{Deserialize, Deserializer, Serialize, Serializer};
use std::fmt;
use std::path::Path;
use std::sync::Arc;

/// A parked run: its plain state, and the contact geometry of the run it was taken from (None
/// after deserialization).
pub struct ParkedRun {
    pub state: CurvingState,
    pub shared: Option<Arc<SharedGeometry>>,
}

/// The coupled run of a model.
pub enum RunSlot {
    /// Not initialized yet.
    Empty,
    /// Running.
    Live(Box<CurvingRun>),
    /// A plain state waiting to be rebuilt.
    Parked(Box<ParkedRun>),
}

impl RunSlot {
    /// The plain state, live or parked.
    pub fn state(&self) -> Option<&CurvingState> {
        match self {
            RunSlot::Empty => None,
            RunSlot::Live(r) => Some(r.state()),
            RunSlot::Parked(p) => Some(&p.state),
        }
    }

    /// The run's figures (defaults before initialization: every output reads 0).
    pub fn outputs(&self) -> Option<&CurvingOutputs> {
        self.state().map(|s| &s.outputs)
    }

    /// The live run at `speed` (m/s), rebuilt from the parked state when needed with the
    /// parameters `params()` makes. The speed is the one parameter that changes between steps
    /// (tunable): a live run takes it by [`CurvingRun::set_speed`] (no rebuild), a parked one
    /// is rebuilt with it.
    pub fn live(
        &mut self,
        speed: f64,
        params: impl FnOnce() -> Result<CurvingParams, String>,
        resources: Option<&Path>,
    ) -> Result<&mut CurvingRun, String> {
        let rebuild = match self {
            RunSlot::Empty => {
                return Err("the model is not initialized (no fmi2ExitInitializationMode)".into())
            }
            RunSlot::Live(r) => {
                if r.state().sim.speed != speed {
                    r.set_speed(speed)?;
                }
                false
            }
            RunSlot::Parked(_) => true,
        };
        if rebuild {
            let params = params()?;
            let RunSlot::Parked(parked) = self else {
                return Err("internal: the coupled run is not parked".into());
            };
            let mut state = parked.state.clone();
            state.sim.speed = speed;
            let run =
                CurvingRun::from_state_shared(params, resources, state, parked.shared.as_ref())?;
            *self = RunSlot::Live(Box::new(run));
        }
        match self {
            RunSlot::Live(r) => Ok(r),
            _ => Err("internal: the coupled run was not rebuilt".into()),
        }
    }

    /// The contact geometry the slot's run has (live) or was taken with (parked).
    pub fn shared_geometry(&self) -> Option<&Arc<SharedGeometry>> {
        match self {
            RunSlot::Empty => None,
            RunSlot::Live(r) => Some(r.shared_geometry()),
            RunSlot::Parked(p) => p.shared.as_ref(),
        }
    }

    /// For a parked slot without a geometry (a deserialized state): take `other`'s (e.g. the
    /// instance's current run) when it carries the parked state's table wear, so that the
    /// rebuild needs no new table. Profiles, placement and table settings are checked again
    /// at the rebuild (a mismatching geometry is not used).
    pub fn share_geometry_from(&mut self, other: &RunSlot) {
        if let (RunSlot::Parked(p), Some(g)) = (&mut *self, other.shared_geometry()) {
            if p.shared.is_none() && g.table_wear == p.state.table_wear {
                p.shared = Some(Arc::clone(g));
            }
        }
    }
}

impl Clone for RunSlot {
    /// A clone is parked: its plain state (rebuilt into a live run at its first step) and the
    /// shared contact geometry.
    fn clone(&self) -> Self {
        match self.state() {
            None => RunSlot::Empty,
            Some(s) => RunSlot::Parked(Box::new(ParkedRun {
                state: s.clone(),
                shared: self.shared_geometry().cloned(),
            })),
        }
    }
}

impl PartialEq for RunSlot {
    /// Equal when the plain states are (live or parked alike).
    fn eq(&self, other: &Self) -> bool {
        self.state() == other.state()
    }
}

impl fmt::Debug for RunSlot {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let kind = match self {
            RunSlot::Empty => "Empty",
            RunSlot::Live(_) => "Live",
            RunSlot::Parked(_) => "Parked",
        };
        match self.state() {
            None => write!(f, "RunSlot::{kind}"),
            Some(s) => write!(
                f,
                "RunSlot::{kind} {{ t: {} s, s: {} m, passes: {} }}",
                s.sim.time, s.sim.s, s.passes
            ),
        }
    }
}

impl Serialize for RunSlot {
    fn serialize<S: Serializer>(&self, ser: S) -> Result<S::Ok, S::Error> {
        self.state().serialize(ser)
    }
}

impl<'de> Deserialize<'de> for RunSlot {
    fn deserialize<D: Deserializer<'de>>(de: D) -> Result<Self, D::Error> {
        Ok(match Option::<CurvingState>::deserialize(de)? {
            None => RunSlot::Empty,
            Some(s) => RunSlot::Parked(Box::new(ParkedRun { state: s, shared: None })),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::{reduced_params, snapshot, Model};

    fn geometry_of(m: &Model) -> Arc<SharedGeometry> {
        Arc::clone(m.run.shared_geometry().expect("initialized"))
    }

    /// A speed change of a live model is taken by `CurvingRun::set_speed` (the run stays live,
    /// same contact geometry); a clone (fmi2GetFMUstate) restored and stepped at the new speed
    /// reuses the geometry it was taken with, and so does a deserialized copy given the live
    /// run's geometry (`share_geometry_from`); all three continue bit-identically (serialized
    /// snapshots equal) to a deserialized copy rebuilt in full.
    #[test]
    fn speed_change_and_restore_keep_the_contact_table() {
        let mut a = Model::new(reduced_params(100.0));
        a.initialize().unwrap();
        // Into the wear window (53-57 m at 100 km/h: 1.95 s puts the leading wheelset at 55.4 m).
        a.do_step(0.0, 1.95).unwrap();
        let g = geometry_of(&a);
        let mut clone = a.clone();
        let blob = snapshot::encode(&a).unwrap();
        let mut full: Model = snapshot::decode(&blob).unwrap();
        let mut shared: Model = snapshot::decode(&blob).unwrap();
        assert!(full.run.shared_geometry().is_none());
        shared.run.share_geometry_from(&a.run);
        let mut t = 1.95;
        for m in [&mut a, &mut clone, &mut full, &mut shared] {
            m.params.speed = 110.0 / 3.6;
        }
        for _ in 0..3 {
            for m in [&mut a, &mut clone, &mut full, &mut shared] {
                m.do_step(t, 0.05).unwrap();
            }
            t += 0.05;
        }
        assert!(matches!(a.run, RunSlot::Live(_)));
        for (name, m) in [("live", &a), ("clone", &clone), ("deserialized + shared", &shared)] {
            assert!(Arc::ptr_eq(&g, &geometry_of(m)), "{name}: the contact table was rebuilt");
        }
        assert!(!Arc::ptr_eq(&g, &geometry_of(&full)));
        let reference = snapshot::encode(&full).unwrap();
        for (name, m) in [("live", &a), ("clone", &clone), ("deserialized + shared", &shared)] {
            assert!(
                snapshot::encode(m).unwrap() == reference,
                "{name}: differs from the full rebuild"
            );
        }
        assert_eq!(a.run.state().unwrap().sim.speed, 110.0 / 3.6);
    }
}
