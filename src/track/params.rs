//! Parameters of the flexible track (the paper's section 2.2.2, Figs. 5-8), all SI, with the
//! defaults of docs/physics.md, section Parameter set (rail 60 kg/m, fastening, sleeper,
//! ballast after Zhai et al., JSV 270 (2004)) and the 60E1 cross-section dimensions this model
//! needs for the torsion.

use std::fmt;

/// A track parameter or input that is out of its accepted range.
#[derive(Clone, Debug, PartialEq)]
pub struct TrackError {
    /// What was wrong: the field or input named, its value and the accepted range.
    pub message: String,
}

impl TrackError {
    pub(crate) fn new(message: impl Into<String>) -> Self {
        Self { message: message.into() }
    }
}

impl fmt::Display for TrackError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "track: {}", self.message)
    }
}

impl std::error::Error for TrackError {}

/// Every value of the flexible track model (SI units).
///
/// Frames as in docs/physics.md: X along the track from end A of the beams, Y right, Z down.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct TrackParams {
    // --- the rail beams (Euler beams, hinged ends, modal superposition) ---
    /// Length of the calculated rail beams l_er (m); the paper uses 36 m.
    pub beam_length: f64,
    /// Number of modes sin(k pi x / L), k = 1..N, per rail and per motion (vertical bending,
    /// lateral bending, torsion); the paper uses 120.
    pub mode_count: usize,
    /// Young's modulus of the rail E (Pa).
    pub youngs_modulus: f64,
    /// Rail mass per length m_r (kg/m).
    pub rail_mass_per_length: f64,
    /// Second moment of area for vertical bending I_y (m^4).
    pub inertia_vertical: f64,
    /// Second moment of area for lateral bending I_z (m^4).
    pub inertia_lateral: f64,
    /// Torsional stiffness G K of the rail (N m^2).
    pub torsional_stiffness: f64,
    /// Polar second moment of area I_0 of the rail about its torsion centre (m^4).
    pub polar_inertia: f64,
    /// Rail steel density rho (kg/m^3); the torsional inertia per length is rho I_0.
    pub rail_density: f64,
    /// Rail height, foot to head top (m); 60E1: 0.172.
    pub rail_height: f64,
    /// Height of the rail's torsion (shear) centre o_r above the foot (m). Not tabulated in
    /// EN 13674-1; estimated with the thin-walled I-section rule (the shear centre divides the
    /// distance between the flange centroids in the ratio of the flanges' lateral second
    /// moments): 60E1 head about 72 mm x 37 mm at 154 mm, foot about 150 mm x 15 mm at 8 mm,
    /// gives about 0.040 m. (typical)
    pub shear_centre_height: f64,
    /// Lateral offset of each of the two vertical pad springs from the rail centre line (m):
    /// the fastening's vertical stiffness is split into two springs at +- this offset
    /// (the forces F_z1i and F_z2i of the paper's Fig. 5). The default 0.150 / (2 sqrt 3)
    /// = 0.0433 m gives the rotational stiffness k b^2 / 12 of a uniform pad under the
    /// 150 mm 60E1 foot. (typical)
    pub pad_spring_offset: f64,
    /// Lateral distance of each rail's centre line (and rail seat) from the track centre (m):
    /// half of gauge 1.435 m plus the 72 mm head width, 0.7535 m.
    pub rail_half_spacing: f64,

    // --- fastening, per rail seat ---
    /// Vertical fastening (pad) stiffness K_pv per rail seat (N/m).
    pub fastening_vertical_stiffness: f64,
    /// Vertical fastening damping C_pv per rail seat (N s/m).
    pub fastening_vertical_damping: f64,
    /// Lateral fastening stiffness K_ph per rail seat (N/m). (typical)
    pub fastening_lateral_stiffness: f64,
    /// Lateral fastening damping C_ph per rail seat (N s/m). (typical)
    pub fastening_lateral_damping: f64,

    // --- sleepers ---
    /// Number of sleepers (the paper: 59).
    pub sleeper_count: usize,
    /// Sleeper pitch l_0 (m); the sleepers are centred on the beam.
    pub sleeper_spacing: f64,
    /// Mass of one whole sleeper M_s (kg).
    pub sleeper_mass: f64,
    /// Roll inertia of one sleeper about the track's X axis (kg m^2). (typical)
    pub sleeper_roll_inertia: f64,
    /// Lateral restraint of one sleeper by the ballast bed K_sb (N/m). (typical)
    pub sleeper_lateral_stiffness: f64,
    /// Lateral damping of one sleeper by the ballast bed C_sb (N s/m). (typical)
    pub sleeper_lateral_damping: f64,

    // --- ballast bodies, one under each rail seat (vertical only) ---
    /// Mass of one equivalent ballast body M_b (kg).
    pub ballast_mass: f64,
    /// Ballast stiffness K_b between sleeper and ballast body, per rail seat (N/m).
    pub ballast_stiffness: f64,
    /// Ballast damping C_b, per rail seat (N s/m).
    pub ballast_damping: f64,
    /// Subgrade stiffness K_f between ballast body and ground (N/m).
    pub subgrade_stiffness: f64,
    /// Subgrade damping C_f (N s/m).
    pub subgrade_damping: f64,
    /// Shear stiffness K_w between neighbouring ballast bodies (N/m). (typical)
    pub ballast_shear_stiffness: f64,
    /// Shear damping C_w between neighbouring ballast bodies (N s/m). (typical)
    pub ballast_shear_damping: f64,
}

impl Default for TrackParams {
    fn default() -> Self {
        Self {
            beam_length: 36.0,
            mode_count: 120,
            youngs_modulus: 2.059e11,
            rail_mass_per_length: 60.64,
            inertia_vertical: 3.217e-5,
            inertia_lateral: 5.24e-6,
            torsional_stiffness: 1.9587e5,
            polar_inertia: 3.741e-5,
            rail_density: 7800.0,
            rail_height: 0.172,
            shear_centre_height: 0.040,
            pad_spring_offset: 0.150 / (2.0 * 1.732_050_807_568_877_2),
            rail_half_spacing: 0.7535,
            fastening_vertical_stiffness: 6.5e7,
            fastening_vertical_damping: 7.5e4,
            fastening_lateral_stiffness: 1.5e7,
            fastening_lateral_damping: 5.0e4,
            sleeper_count: 59,
            sleeper_spacing: 0.6,
            sleeper_mass: 251.0,
            sleeper_roll_inertia: 141.0,
            sleeper_lateral_stiffness: 5.0e7,
            sleeper_lateral_damping: 4.0e4,
            ballast_mass: 531.4,
            ballast_stiffness: 1.3775e8,
            ballast_damping: 5.88e4,
            subgrade_stiffness: 7.75e7,
            subgrade_damping: 3.115e4,
            ballast_shear_stiffness: 7.84e7,
            ballast_shear_damping: 8.0e4,
        }
    }
}

/// Check `lo <= value <= hi` (and finite); the error names the field, value and range.
fn check_range(name: &str, value: f64, lo: f64, hi: f64, unit: &str) -> Result<(), TrackError> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(())
    } else {
        Err(TrackError::new(format!("{name} = {value} {unit} is out of range [{lo}, {hi}] {unit}")))
    }
}

/// The default track with every damping off (the tests' energy checks).
#[cfg(test)]
impl TrackParams {
    pub(crate) fn undamped(mode_count: usize) -> TrackParams {
        TrackParams {
            mode_count,
            fastening_vertical_damping: 0.0,
            fastening_lateral_damping: 0.0,
            sleeper_lateral_damping: 0.0,
            ballast_damping: 0.0,
            subgrade_damping: 0.0,
            ballast_shear_damping: 0.0,
            ..TrackParams::default()
        }
    }
}

impl TrackParams {
    /// Check every value against its physically sensible range; the error names the field,
    /// its value and the accepted range.
    pub fn validate(&self) -> Result<(), TrackError> {
        if self.mode_count < 1 || self.mode_count > 2000 {
            return Err(TrackError::new(format!(
                "mode_count = {} is out of range [1, 2000]",
                self.mode_count
            )));
        }
        if self.sleeper_count < 2 || self.sleeper_count > 1000 {
            return Err(TrackError::new(format!(
                "sleeper_count = {} is out of range [2, 1000]",
                self.sleeper_count
            )));
        }
        let positive: [(&str, f64, f64, f64, &str); 13] = [
            ("beam_length", self.beam_length, 1.0, 1000.0, "m"),
            ("youngs_modulus", self.youngs_modulus, 1e9, 1e12, "Pa"),
            ("rail_mass_per_length", self.rail_mass_per_length, 1.0, 1000.0, "kg/m"),
            ("inertia_vertical", self.inertia_vertical, 1e-8, 1e-2, "m^4"),
            ("inertia_lateral", self.inertia_lateral, 1e-8, 1e-2, "m^4"),
            ("torsional_stiffness", self.torsional_stiffness, 1e2, 1e9, "N m^2"),
            ("polar_inertia", self.polar_inertia, 1e-8, 1e-2, "m^4"),
            ("rail_density", self.rail_density, 1000.0, 20000.0, "kg/m^3"),
            ("rail_height", self.rail_height, 0.05, 0.5, "m"),
            ("sleeper_spacing", self.sleeper_spacing, 0.1, 5.0, "m"),
            ("sleeper_mass", self.sleeper_mass, 1.0, 10000.0, "kg"),
            ("sleeper_roll_inertia", self.sleeper_roll_inertia, 0.01, 1e5, "kg m^2"),
            ("ballast_mass", self.ballast_mass, 1.0, 1e5, "kg"),
        ];
        for (name, v, lo, hi, unit) in positive {
            check_range(name, v, lo, hi, unit)?;
        }
        check_range("shear_centre_height", self.shear_centre_height, 0.0, self.rail_height, "m")?;
        check_range("pad_spring_offset", self.pad_spring_offset, 0.0, 0.5, "m")?;
        check_range("rail_half_spacing", self.rail_half_spacing, 0.3, 2.0, "m")?;
        let springs: [(&str, f64); 12] = [
            ("fastening_vertical_stiffness", self.fastening_vertical_stiffness),
            ("fastening_vertical_damping", self.fastening_vertical_damping),
            ("fastening_lateral_stiffness", self.fastening_lateral_stiffness),
            ("fastening_lateral_damping", self.fastening_lateral_damping),
            ("sleeper_lateral_stiffness", self.sleeper_lateral_stiffness),
            ("sleeper_lateral_damping", self.sleeper_lateral_damping),
            ("ballast_stiffness", self.ballast_stiffness),
            ("ballast_damping", self.ballast_damping),
            ("subgrade_stiffness", self.subgrade_stiffness),
            ("subgrade_damping", self.subgrade_damping),
            ("ballast_shear_stiffness", self.ballast_shear_stiffness),
            ("ballast_shear_damping", self.ballast_shear_damping),
        ];
        for (name, v) in springs {
            let unit = if name.ends_with("damping") { "N s/m" } else { "N/m" };
            check_range(name, v, 0.0, 1e12, unit)?;
        }
        // The sleepers must lie strictly inside the hinged beam.
        let span = (self.sleeper_count - 1) as f64 * self.sleeper_spacing;
        if span >= self.beam_length {
            return Err(TrackError::new(format!(
                "sleeper_count = {} at sleeper_spacing = {} m spans {span} m, which does not fit \
                 inside beam_length = {} m",
                self.sleeper_count, self.sleeper_spacing, self.beam_length
            )));
        }
        Ok(())
    }

    /// Positions of the sleepers from end A (m), centred on the beam: 0.6 m .. 35.4 m for the
    /// defaults.
    pub fn sleeper_positions(&self) -> Vec<f64> {
        let span = (self.sleeper_count - 1) as f64 * self.sleeper_spacing;
        let first = 0.5 * (self.beam_length - span);
        (0..self.sleeper_count).map(|i| first + i as f64 * self.sleeper_spacing).collect()
    }

    /// Equivalent vertical support stiffness per length of rail (N/m^2): pad, ballast and
    /// subgrade springs of one rail seat in series, divided by the sleeper pitch (the Winkler
    /// foundation modulus k of Timoshenko's / Hetenyi's beam on an elastic foundation; the
    /// ballast shear springs are not included).
    pub fn winkler_modulus(&self) -> f64 {
        let compliance = 1.0 / self.fastening_vertical_stiffness
            + 1.0 / self.ballast_stiffness
            + 1.0 / self.subgrade_stiffness;
        1.0 / compliance / self.sleeper_spacing
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn defaults_validate_and_sleepers_are_centred() {
        let p = TrackParams::default();
        p.validate().unwrap();
        let x = p.sleeper_positions();
        assert_eq!(x.len(), 59);
        // 59 sleepers at 0.6 m on 36 m: first at 0.6 m, last at 35.4 m (to 1e-12 m).
        assert!((x[0] - 0.6).abs() < 1e-12 && (x[58] - 35.4).abs() < 1e-12);
    }

    #[test]
    fn out_of_range_values_are_refused_with_name_and_range() {
        let p = TrackParams { ballast_stiffness: -1.0, ..TrackParams::default() };
        let e = p.validate().unwrap_err().message;
        assert!(e.contains("ballast_stiffness") && e.contains("-1") && e.contains("[0"), "{e}");
        let p = TrackParams { sleeper_count: 61, ..TrackParams::default() };
        let e = p.validate().unwrap_err().message;
        assert!(e.contains("sleeper_count") && e.contains("beam_length"), "{e}");
        let p = TrackParams { mode_count: 0, ..TrackParams::default() };
        assert!(p.validate().unwrap_err().message.contains("mode_count"));
        let p = TrackParams { youngs_modulus: f64::NAN, ..TrackParams::default() };
        assert!(p.validate().unwrap_err().message.contains("youngs_modulus"));
    }
}
