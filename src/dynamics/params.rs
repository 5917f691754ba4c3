//! The parameter set of the coupled dynamics: read from a JSON file whose entries carry a
//! dotted name, a value, its unit and its source (`resources/parameters/default.json`), with
//! overrides by name; every value is checked against its accepted range.

use crate::track::route::Route;
use crate::vehicle::VehicleParams;
use serde::{Deserialize, Serialize};
use serde_json::{Map, Value};

/// Wheel-rail contact parameters.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ContactParams {
    /// Hertz contact coefficient C_H of eq. (1) (N/m^1.5).
    pub hertz_coefficient: f64,
    /// Friction coefficient f (SHE saturation).
    pub friction: f64,
    /// Shear modulus G (Pa).
    pub shear_modulus: f64,
    /// Poisson's ratio nu.
    pub poisson: f64,
    /// Speed below which the creepages are divided by this speed instead (m/s): keeps the
    /// creepages finite when the train stands.
    pub creep_speed_floor: f64,
    /// Hunt and Crossley's damping alpha of the normal contact (s/m): each contact's load is
    /// C_H delta^1.5 (1 + 3/2 alpha d(delta)/dt) ([`super::wheel_rail::hunt_crossley`]), an
    /// impact at the normal speed v rebounding with the restitution e ~ 1 - alpha v. 0: eq. (1)
    /// of the paper, elastic; the shipped value 1 s/m steadies hard two-point flange contact
    /// (README, Robustness). Absent in a file: 1 s/m.
    #[serde(default = "one")]
    pub normal_damping: f64,
}

/// Parameters of the analytic stand-in geometry (`ConeOnCrown`).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct StandinParams {
    /// Tread slope at the nominal contact.
    pub conicity: f64,
    /// Transverse radius of the hollow tread (m), 0 for a straight cone.
    pub tread_radius: f64,
    /// Rail crown radius (m).
    pub crown_radius: f64,
}

/// Integration and operating point.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct SolverParams {
    /// Running speed V (m/s); it may change between steps.
    pub speed: f64,
    /// Position of the bogie centre along the route at t = 0 (m).
    pub start_position: f64,
    /// Zhai's parameters psi and phi.
    pub zhai_psi: f64,
    pub zhai_phi: f64,
    /// Fraction of Zhai's stability limit used as the internal step, dt = safety x
    /// 2 / (sqrt(omega^2 + c^2) + c) (`system::zhai_step_limit`), in [0.01, 0.9].
    pub step_safety: f64,
    /// 1: the creep forces' damping of the lateral slip velocities (wheelset and rail head) is
    /// integrated linearly implicitly (see `Simulation::substep`), so the light rail head does
    /// not limit the step; 0: fully explicit (the reference). Absent in a file: 1.
    #[serde(default = "one")]
    pub implicit_creep: f64,
    /// 0: the track by Zhai's explicit method with the vehicle (the internal step then follows
    /// the track's top rail mode); 1: the track by Newmark's average acceleration (implicit,
    /// unconditionally stable for the linear track; the vehicle by Zhai as before, the wheel
    /// forces evaluated at each step's end with the track's predictors; `dynamics::newmark`).
    /// Absent in a file: 0.
    #[serde(default)]
    pub track_integrator: f64,
}

fn one() -> f64 {
    1.0
}

/// The whole parameter set.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Params {
    /// Gravitational acceleration g (m/s^2).
    pub gravity: f64,
    pub route: Route,
    pub vehicle: VehicleParams,
    pub contact: ContactParams,
    pub standin: StandinParams,
    pub solver: SolverParams,
}

/// Accepted range of every parameter, by dotted name.
pub const RANGES: &[(&str, f64, f64)] = &[
    ("gravity", 9.0, 10.5),
    ("route.tangent_in", 0.0, 1.0e5),
    ("route.transition_in", 0.0, 1.0e4),
    ("route.circle", 0.0, 1.0e5),
    ("route.transition_out", 0.0, 1.0e4),
    ("route.tangent_out", 0.0, 1.0e5),
    ("route.radius", 50.0, 1.0e6),
    ("route.superelevation", 0.0, 0.25),
    ("route.contact_distance", 0.5, 2.5),
    ("vehicle.carbody_mass", 100.0, 1.0e5),
    ("vehicle.carbody_roll_inertia", 1.0, 1.0e7),
    ("vehicle.bogie_mass", 100.0, 2.0e4),
    ("vehicle.bogie_roll_inertia", 1.0, 1.0e5),
    ("vehicle.bogie_pitch_inertia", 1.0, 1.0e5),
    ("vehicle.bogie_yaw_inertia", 1.0, 1.0e5),
    ("vehicle.wheelset_mass", 100.0, 1.0e4),
    ("vehicle.wheelset_roll_inertia", 1.0, 1.0e4),
    ("vehicle.wheelset_spin_inertia", 1.0, 1.0e4),
    ("vehicle.wheelset_yaw_inertia", 1.0, 1.0e4),
    ("vehicle.primary_kx", 1.0e3, 1.0e9),
    ("vehicle.primary_ky", 1.0e3, 1.0e9),
    ("vehicle.primary_kz", 1.0e3, 1.0e9),
    ("vehicle.primary_cx", 0.0, 1.0e7),
    ("vehicle.primary_cy", 0.0, 1.0e7),
    ("vehicle.primary_cz", 0.0, 1.0e7),
    ("vehicle.secondary_kx", 1.0e2, 1.0e9),
    ("vehicle.secondary_ky", 1.0e2, 1.0e9),
    ("vehicle.secondary_kz", 1.0e2, 1.0e9),
    ("vehicle.secondary_cx", 0.0, 1.0e7),
    ("vehicle.secondary_cy", 0.0, 1.0e7),
    ("vehicle.secondary_cz", 0.0, 1.0e7),
    ("vehicle.half_wheelbase", 0.5, 3.0),
    ("vehicle.primary_half_spacing", 0.3, 1.5),
    ("vehicle.secondary_half_spacing", 0.3, 1.5),
    ("vehicle.carbody_cg_height", 0.5, 4.0),
    ("vehicle.bogie_cg_height", 0.2, 2.0),
    ("vehicle.secondary_height", 0.2, 3.0),
    ("vehicle.wheel_radius", 0.2, 0.7),
    ("contact.hertz_coefficient", 1.0e9, 1.0e13),
    ("contact.friction", 0.0, 1.0),
    ("contact.shear_modulus", 1.0e9, 1.0e12),
    ("contact.poisson", 0.0, 0.5),
    ("contact.creep_speed_floor", 0.01, 10.0),
    ("contact.normal_damping", 0.0, 10.0),
    ("standin.conicity", 0.0, 0.5),
    ("standin.tread_radius", 0.0, 10.0),
    ("standin.crown_radius", 0.05, 5.0),
    ("solver.speed", 0.0, 150.0),
    ("solver.start_position", -1.0e5, 1.0e6),
    ("solver.zhai_psi", 0.0, 0.5),
    ("solver.zhai_phi", 0.0, 0.5),
    ("solver.step_safety", 0.01, 0.9),
    ("solver.implicit_creep", 0.0, 1.0),
    ("solver.track_integrator", 0.0, 1.0),
];

/// The default parameter file, embedded so the FMU needs no file system access.
pub const DEFAULT_JSON: &str = include_str!("../../resources/parameters/default.json");

fn range_of(name: &str) -> Option<(f64, f64)> {
    RANGES.iter().find(|r| r.0 == name).map(|r| (r.1, r.2))
}

/// Check one value against its range.
pub fn check_value(name: &str, value: f64) -> Result<(), String> {
    let (lo, hi) = range_of(name).ok_or_else(|| format!("unknown parameter '{name}'"))?;
    if !value.is_finite() || value < lo || value > hi {
        return Err(format!(
            "parameter '{name}' = {value} is outside the accepted range [{lo}, {hi}]"
        ));
    }
    Ok(())
}

fn insert_dotted(root: &mut Map<String, Value>, name: &str, value: f64) -> Result<(), String> {
    let mut parts = name.split('.').peekable();
    let mut node = root;
    while let Some(p) = parts.next() {
        if parts.peek().is_none() {
            let v = serde_json::Number::from_f64(value)
                .ok_or_else(|| format!("parameter '{name}' = {value} is not a finite number"))?;
            node.insert(p.to_string(), Value::Number(v));
            return Ok(());
        }
        let e = node.entry(p.to_string()).or_insert_with(|| Value::Object(Map::new()));
        node =
            e.as_object_mut().ok_or_else(|| format!("parameter '{name}': '{p}' is not a group"))?;
    }
    Err(format!("empty parameter name '{name}'"))
}

impl Params {
    /// The paper's default case (the embedded `default.json`).
    pub fn paper_default() -> Result<Params, String> {
        Params::from_json(DEFAULT_JSON, "resources/parameters/default.json", &[])
    }

    /// Read a parameter file's text (`origin` names it in messages) and apply overrides.
    /// Format: `{"parameters": [{"name": "vehicle.carbody_mass", "value": 14954.0,
    /// "unit": "kg", "source": "..."}, ...]}`.
    pub fn from_json(
        text: &str,
        origin: &str,
        overrides: &[(&str, f64)],
    ) -> Result<Params, String> {
        let doc: Value = serde_json::from_str(text)
            .map_err(|e| format!("{origin}: line {}, column {}: {e}", e.line(), e.column()))?;
        let list = doc
            .get("parameters")
            .and_then(Value::as_array)
            .ok_or_else(|| format!("{origin}: no 'parameters' array"))?;
        let mut root = Map::new();
        let mut seen = Vec::with_capacity(list.len());
        for (i, entry) in list.iter().enumerate() {
            let name = entry
                .get("name")
                .and_then(Value::as_str)
                .ok_or_else(|| format!("{origin}: parameters[{i}] has no 'name'"))?;
            let value = entry
                .get("value")
                .and_then(Value::as_f64)
                .ok_or_else(|| format!("{origin}: parameter '{name}' has no numeric 'value'"))?;
            for key in ["unit", "source"] {
                if entry.get(key).and_then(Value::as_str).is_none() {
                    return Err(format!("{origin}: parameter '{name}' has no '{key}'"));
                }
            }
            check_value(name, value).map_err(|e| format!("{origin}: {e}"))?;
            insert_dotted(&mut root, name, value)?;
            seen.push(name.to_string());
        }
        for (name, _, _) in RANGES {
            if !seen.iter().any(|s| s == name) {
                return Err(format!("{origin}: parameter '{name}' is missing"));
            }
        }
        for (name, value) in overrides {
            check_value(name, *value).map_err(|e| format!("override: {e}"))?;
            insert_dotted(&mut root, name, *value)?;
        }
        let p: Params =
            serde_json::from_value(Value::Object(root)).map_err(|e| format!("{origin}: {e}"))?;
        p.validate()?;
        Ok(p)
    }

    /// Apply one override by dotted name, with the range check.
    pub fn set(&mut self, name: &str, value: f64) -> Result<(), String> {
        check_value(name, value)?;
        let mut v = serde_json::to_value(&*self).map_err(|e| e.to_string())?;
        let root = v.as_object_mut().ok_or("parameters are not an object")?;
        insert_dotted(root, name, value)?;
        let p: Params = serde_json::from_value(v).map_err(|e| e.to_string())?;
        p.validate()?;
        *self = p;
        Ok(())
    }

    /// Every range, plus the relations between values.
    pub fn validate(&self) -> Result<(), String> {
        let v = serde_json::to_value(self).map_err(|e| e.to_string())?;
        for (name, _, _) in RANGES {
            let x = name
                .split('.')
                .try_fold(&v, |node, p| node.get(p))
                .and_then(Value::as_f64)
                .ok_or_else(|| format!("parameter '{name}' is missing"))?;
            check_value(name, x)?;
        }
        self.route.validate()?;
        let st = &self.standin;
        if st.tread_radius != 0.0 && st.tread_radius <= st.crown_radius {
            return Err(format!(
                "standin.tread_radius = {} must be 0 (cone) or larger than standin.crown_radius = {}",
                st.tread_radius, st.crown_radius
            ));
        }
        let veh = &self.vehicle;
        if veh.secondary_height <= veh.bogie_cg_height - 0.5
            || veh.secondary_height >= veh.carbody_cg_height
        {
            return Err(format!(
                "vehicle.secondary_height = {} must lie below the carbody centre ({}) and not far below the bogie centre ({})",
                veh.secondary_height, veh.carbody_cg_height, veh.bogie_cg_height
            ));
        }
        Ok(())
    }

    /// Static vertical wheel load (N) on tangent track: a quarter of the half vehicle's weight.
    pub fn static_wheel_load(&self) -> f64 {
        0.25 * self.vehicle.total_mass() * self.gravity
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The default file parses, and the half-carbody mass gives the paper's static wheel load
    /// 56.05 kN (Table 1 average) within 0.01 %.
    #[test]
    fn default_parses_with_paper_wheel_load() {
        let p = Params::paper_default().unwrap();
        let q = p.static_wheel_load();
        assert!((q - 56.05e3).abs() / 56.05e3 < 1e-4, "{q}");
    }

    #[test]
    fn overrides_and_refusals() {
        let p = Params::from_json(DEFAULT_JSON, "d", &[("solver.speed", 30.0)]).unwrap();
        assert_eq!(p.solver.speed, 30.0);
        let e = Params::from_json(DEFAULT_JSON, "d", &[("contact.friction", 2.0)]).unwrap_err();
        assert!(e.contains("contact.friction") && e.contains("[0, 1]"), "{e}");
        let e = Params::from_json(DEFAULT_JSON, "d", &[("vehicle.nothing", 2.0)]).unwrap_err();
        assert!(e.contains("unknown parameter"), "{e}");
        let mut p = Params::paper_default().unwrap();
        assert!(p.set("route.radius", 10.0).unwrap_err().contains("route.radius"));
        p.set("route.radius", 600.0).unwrap();
        assert_eq!(p.route.radius, 600.0);
        let broken = DEFAULT_JSON.replacen("\"value\"", "\"valeu\"", 1);
        assert!(Params::from_json(&broken, "f.json", &[]).unwrap_err().contains("f.json"));
    }
}
