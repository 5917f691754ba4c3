//! The route through the curve (the paper's section 2.2 and Fig. 15): tangent, entry transition
//! (clothoid: curvature linear in the distance s), circle of radius R0, exit transition, tangent.
//! The super-elevation h ramps linearly along the transitions, so the cant angle follows the
//! curvature. The curve bends to the right (curvature > 0): the left rail is the high rail
//! (docs/physics.md, section Frames and numbering).
//!
//! The cant angle is theta = asin(h / s_c) with s_c the distance between the rails' contact
//! points (about 1.5 m for the 1435 mm gauge).

use serde::{Deserialize, Serialize};

/// Lengths, radius and super-elevation of the route (SI: m).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Route {
    /// Tangent before the curve (m).
    pub tangent_in: f64,
    /// Entry transition (clothoid) length l_ct (m); the paper: 120 m.
    pub transition_in: f64,
    /// Circle length l_c (m); the paper: 200 m.
    pub circle: f64,
    /// Exit transition length (m); the paper: 120 m.
    pub transition_out: f64,
    /// Tangent after the curve (m).
    pub tangent_out: f64,
    /// Circle radius R0 (m); the paper: 800 m. The curve bends to the right.
    pub radius: f64,
    /// Super-elevation h_t of the high (left) rail in the circle (m); the paper: 0.100 m in 3.1.
    pub superelevation: f64,
    /// Distance between the contact points of the two rails s_c (m), the base of the cant angle.
    pub contact_distance: f64,
}

/// Which part of the route a position lies in.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Section {
    TangentIn,
    TransitionIn,
    Circle,
    TransitionOut,
    TangentOut,
}

/// Curvature, cant and their rates at one position s.
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct TrackPoint {
    /// Curvature kappa = 1/R (1/m), positive for a curve to the right.
    pub curvature: f64,
    /// d kappa / ds (1/m^2).
    pub curvature_rate: f64,
    /// Super-elevation of the left rail (m).
    pub superelevation: f64,
    /// Cant angle theta (rad), right-handed about +X (left rail up is positive).
    pub cant: f64,
    /// d theta / ds (rad/m).
    pub cant_rate: f64,
}

impl Default for Route {
    /// The paper's curve (section 2.2 and 3.1): R0 800 m, l_c 200 m, l_ct 120 m, h 100 mm;
    /// tangents of 50 m on either side (not given by the paper).
    fn default() -> Self {
        Route {
            tangent_in: 50.0,
            transition_in: 120.0,
            circle: 200.0,
            transition_out: 120.0,
            tangent_out: 50.0,
            radius: 800.0,
            superelevation: 0.100,
            contact_distance: 1.5,
        }
    }
}

impl Route {
    /// A short route for tests: tangent 5 m, transitions 30 m, circle 40 m.
    pub fn short(radius: f64, superelevation: f64) -> Route {
        Route {
            tangent_in: 5.0,
            transition_in: 30.0,
            circle: 40.0,
            transition_out: 30.0,
            tangent_out: 5.0,
            radius,
            superelevation,
            contact_distance: 1.5,
        }
    }

    /// Check every field: finite, in a physical range, with a message naming field, value and range.
    pub fn validate(&self) -> Result<(), String> {
        let check = |name: &str, v: f64, lo: f64, hi: f64| -> Result<(), String> {
            if !v.is_finite() || v < lo || v > hi {
                Err(format!("route.{name} = {v} is outside the accepted range [{lo}, {hi}]"))
            } else {
                Ok(())
            }
        };
        check("tangent_in", self.tangent_in, 0.0, 1.0e5)?;
        check("transition_in", self.transition_in, 0.0, 1.0e4)?;
        check("circle", self.circle, 0.0, 1.0e5)?;
        check("transition_out", self.transition_out, 0.0, 1.0e4)?;
        check("tangent_out", self.tangent_out, 0.0, 1.0e5)?;
        check("radius", self.radius, 50.0, 1.0e6)?;
        check("contact_distance", self.contact_distance, 0.5, 2.5)?;
        check("superelevation", self.superelevation, 0.0, 0.25)?;
        if self.superelevation >= self.contact_distance {
            return Err(format!(
                "route.superelevation = {} must be smaller than route.contact_distance = {}",
                self.superelevation, self.contact_distance
            ));
        }
        Ok(())
    }

    /// Start of each part: [entry transition, circle, exit transition, exit tangent, end].
    fn marks(&self) -> [f64; 5] {
        let a = self.tangent_in;
        let b = a + self.transition_in;
        let c = b + self.circle;
        let d = c + self.transition_out;
        [a, b, c, d, d + self.tangent_out]
    }

    /// Total length (m).
    pub fn length(&self) -> f64 {
        self.marks()[4]
    }

    /// The analysis section: the middle of the circle (the paper's Fig. 15), in m from the start.
    pub fn analysis_position(&self) -> f64 {
        self.marks()[1] + 0.5 * self.circle
    }

    /// The part of the route at s (positions before 0 count as the entry tangent, after the end
    /// as the exit tangent).
    pub fn section(&self, s: f64) -> Section {
        let m = self.marks();
        if s < m[0] {
            Section::TangentIn
        } else if s < m[1] {
            Section::TransitionIn
        } else if s < m[2] {
            Section::Circle
        } else if s < m[3] {
            Section::TransitionOut
        } else {
            Section::TangentOut
        }
    }

    /// Fraction f in [0, 1] of the full curve at s and its derivative df/ds: curvature
    /// kappa = f / R0 (the clothoid's linear curvature) and h = f h_t (the linear ramp).
    fn ramp(&self, s: f64) -> (f64, f64) {
        let m = self.marks();
        match self.section(s) {
            Section::TangentIn | Section::TangentOut => (0.0, 0.0),
            Section::Circle => (1.0, 0.0),
            Section::TransitionIn => {
                let l = self.transition_in;
                ((s - m[0]) / l, 1.0 / l)
            }
            Section::TransitionOut => {
                let l = self.transition_out;
                (1.0 - (s - m[2]) / l, -1.0 / l)
            }
        }
    }

    /// Curvature, cant and rates at s. The cant angle is theta = asin(h / s_c), its rate
    /// d theta / ds = (dh/ds) / (s_c cos theta).
    pub fn at(&self, s: f64) -> TrackPoint {
        let (f, df) = self.ramp(s);
        let h = f * self.superelevation;
        let dh = df * self.superelevation;
        let cant = (h / self.contact_distance).asin();
        TrackPoint {
            curvature: f / self.radius,
            curvature_rate: df / self.radius,
            superelevation: h,
            cant,
            cant_rate: dh / (self.contact_distance * cant.cos()),
        }
    }

    /// Balance speed of the circle, sqrt(g R h / s_c) (m/s): the speed at which the cant's
    /// share of gravity balances the centrifugal acceleration (small-angle form).
    pub fn balance_speed(&self, g: f64) -> f64 {
        (g * self.radius * self.superelevation / self.contact_distance).sqrt()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The heading change through the curve: integral of the curvature over s equals the
    /// analytic l_c / R + (l_t,in + l_t,out) / (2 R) (a clothoid turns by l / (2R)).
    /// Midpoint rule on 1 cm steps; tolerance 1e-6 rad.
    #[test]
    fn turning_angle_matches_clothoid_and_circle() {
        let r = Route::default();
        let n = (r.length() / 0.01) as usize;
        let ds = r.length() / n as f64;
        let total: f64 = (0..n).map(|i| r.at((i as f64 + 0.5) * ds).curvature * ds).sum();
        let expect = r.circle / r.radius + (r.transition_in + r.transition_out) / (2.0 * r.radius);
        assert!((total - expect).abs() < 1e-6, "turning {total} vs {expect}");
    }

    /// Curvature and super-elevation are continuous at the section boundaries (within 1e-9
    /// relative over +-1 nanometre) and take the circle's values in the circle.
    #[test]
    fn continuity_and_circle_values() {
        let r = Route::default();
        let m = r.marks();
        for &x in &m[..4] {
            let a = r.at(x - 1e-9);
            let b = r.at(x + 1e-9);
            assert!((a.curvature - b.curvature).abs() < 1e-9 / r.radius);
            assert!((a.superelevation - b.superelevation).abs() < 1e-9);
        }
        let c = r.at(r.analysis_position());
        assert_eq!(r.section(r.analysis_position()), Section::Circle);
        assert!((c.curvature - 1.0 / 800.0).abs() < 1e-15);
        assert!((c.cant - (0.1f64 / 1.5).asin()).abs() < 1e-15);
        assert_eq!(c.cant_rate, 0.0);
        // The rate in the entry transition matches a central difference to 1e-9 relative.
        let s = r.tangent_in + 30.0;
        let p = r.at(s);
        let fd = (r.at(s + 1e-3).cant - r.at(s - 1e-3).cant) / 2e-3;
        assert!((p.cant_rate - fd).abs() < 1e-9 * fd.abs());
        let fdk = (r.at(s + 1e-3).curvature - r.at(s - 1e-3).curvature) / 2e-3;
        assert!((p.curvature_rate - fdk).abs() < 1e-9 * fdk.abs());
    }

    /// The paper's sanity figure: balance speed on R 800 m, h 100 mm, s 1.5 m is about 82 km/h
    /// (docs/physics.md, section Parameter set); tolerance 1 km/h.
    #[test]
    fn balance_speed_about_82_kmh() {
        let v = Route::default().balance_speed(9.81) * 3.6;
        assert!((v - 82.0).abs() < 1.0, "{v}");
    }

    #[test]
    fn validate_refuses_bad_fields() {
        assert!(Route::default().validate().is_ok());
        let r = Route { radius: -5.0, ..Route::default() };
        let e = r.validate().unwrap_err();
        assert!(e.contains("radius") && e.contains("-5"), "{e}");
        let r = Route { circle: f64::NAN, ..Route::default() };
        assert!(r.validate().unwrap_err().contains("circle"));
    }
}
