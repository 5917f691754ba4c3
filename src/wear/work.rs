//! Frictional work density on the contact grid -> wear depth per lateral strip (eqs. 9-12).
//!
//! The paper's wear law (eq. 9, after its refs. [32, 33]): the mass lost per unit area is
//! proportional to the frictional work per unit area, Delta m = C_w f_w, with
//! f_w = |S_1 p_1 + S_2 p_2| per element (eq. 10, S the total slip of eq. 11 over one time step,
//! p the tangential traction). The depth after one passage is w_3 = C_w f_w / rho (eq. 12).
//!
//! Which work a rail particle receives in one wheel passage. The contact grid (nx x ny
//! elements of dx x dy, x rolling, layout h[j*nx + i], centres x_i = (i + 0.5 - nx/2) dx,
//! y_j = (j + 0.5 - ny/2) dy about the grid centre) moves along the rail. In the paper's
//! transient rolling (Fig. 13) every step advances the wheel by one element length dx, so a rail
//! particle in lateral strip j is under element (i, j) for exactly one step for each i; the work
//! per unit area it receives in one passage is W_j = sum_i f_w(i, j), with f_w the work density
//! of one step (eq. 10). For a steady rolling solution with frictional power density P(x, y)
//! (W/m^2, |tau . slip velocity|) and rolling speed V, the particle spends dx / V under each
//! element: W_j = sum_i P(i, j) dx / V (the discrete form of integral P dx / V). Then
//! depth_j = C_w W_j / rho (eq. 12), and the frictional work per metre of rail is
//! sum_j W_j dy (J/m); per unit time it equals the patch's total frictional power / V.
//!
//! Wear coefficient: C_w in kg/J, default 1e-6 (the paper's 1e-9 kg/(N m) read as kg/(N mm),
//! which reproduces its Table 1 magnitudes; docs/physics.md, section Wear coefficient unit);
//! rho = 7800 kg/m^3 (after eq. 12).

use super::map::RailWearMap;
use super::remap::StripDepths;
use super::{check_finite, check_non_negative, check_positive, invalid, WearError};

/// Material constants of the wear law.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct WearMaterial {
    /// Wear coefficient C_w (kg/J), eq. (9).
    pub wear_coefficient: f64,
    /// Rail density rho (kg/m^3), eq. (12).
    pub density: f64,
}

impl Default for WearMaterial {
    fn default() -> Self {
        WearMaterial { wear_coefficient: 1.0e-6, density: 7800.0 }
    }
}

impl WearMaterial {
    pub fn validate(&self) -> Result<(), WearError> {
        check_positive("wear coefficient C_w (kg/J)", self.wear_coefficient)?;
        check_positive("rail density rho (kg/m^3)", self.density)?;
        Ok(())
    }
}

/// Where the contact grid lies and how it is divided.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ContactGridSpec {
    /// Elements in the rolling direction.
    pub nx: usize,
    /// Elements across (strips).
    pub ny: usize,
    /// Element length in the rolling direction (m), the paper's 0.8e-3.
    pub dx: f64,
    /// Element width across (m), the paper's 0.8e-3, measured in the contact plane.
    pub dy: f64,
    /// Lateral coordinate of the grid centre on the rail profile (m).
    pub y_offset: f64,
    /// Contact angle (rad): the contact plane's lateral axis is inclined to the rail profile's
    /// y by it, so strip centres and widths project on y with cos(angle). 0 on a flat crown.
    pub contact_angle: f64,
}

impl ContactGridSpec {
    /// The paper's grid: 21 x 21 elements of 0.8 mm, flat (angle 0), centred at `y_offset`.
    pub fn paper(y_offset: f64) -> Self {
        ContactGridSpec { nx: 21, ny: 21, dx: 0.8e-3, dy: 0.8e-3, y_offset, contact_angle: 0.0 }
    }

    pub fn validate(&self) -> Result<(), WearError> {
        if self.nx == 0 || self.ny == 0 {
            return Err(invalid(
                "contact grid nx * ny",
                (self.nx * self.ny) as f64,
                "nx >= 1 and ny >= 1",
            ));
        }
        check_positive("contact grid dx", self.dx)?;
        check_positive("contact grid dy", self.dy)?;
        check_finite("contact grid y_offset", self.y_offset)?;
        let a = check_finite("contact angle", self.contact_angle)?;
        if a.abs() >= 1.5 {
            return Err(invalid("contact angle (rad)", a, "|angle| < 1.5 rad (about 86 deg)"));
        }
        Ok(())
    }

    /// Centre of strip j in the contact plane, relative to the grid centre (m).
    pub fn strip_centre(&self, j: usize) -> f64 {
        (j as f64 + 0.5 - 0.5 * self.ny as f64) * self.dy
    }

    fn check_field(&self, name: &str, field: &[f64]) -> Result<(), WearError> {
        self.validate()?;
        if field.len() != self.nx * self.ny {
            return Err(invalid(
                format!("{name} length"),
                field.len() as f64,
                &format!("nx * ny = {}", self.nx * self.ny),
            ));
        }
        for (n, &v) in field.iter().enumerate() {
            check_non_negative(
                format_args!("{name}[{n}] (i = {}, j = {})", n % self.nx, n / self.nx),
                v,
            )?;
        }
        Ok(())
    }
}

/// Frictional work per unit area received in one passage by each lateral strip (J/m^2), from
/// the work density of one rolling step of dx per element (eq. 10, J/m^2, layout j*nx + i):
/// W_j = sum_i f_w(i, j).
pub fn strip_work_from_step_work(
    grid: &ContactGridSpec,
    step_work: &[f64],
) -> Result<Vec<f64>, WearError> {
    grid.check_field("frictional work density", step_work)?;
    Ok(step_work.chunks(grid.nx).map(|row| row.iter().sum()).collect())
}

/// Frictional work per unit area received in one passage by each lateral strip (J/m^2), from a
/// steady solution's frictional power density (W/m^2, layout j*nx + i) at rolling speed V
/// (m/s): W_j = sum_i P(i, j) dx / V.
pub fn strip_work_from_power(
    grid: &ContactGridSpec,
    power: &[f64],
    speed: f64,
) -> Result<Vec<f64>, WearError> {
    grid.check_field("frictional power density", power)?;
    let v = check_positive("rolling speed V (m/s)", speed)?;
    Ok(power.chunks(grid.nx).map(|row| row.iter().sum::<f64>() * grid.dx / v).collect())
}

/// Frictional work per metre of rail of one passage (J/m): sum_j W_j dy (dy in the contact plane).
pub fn work_per_metre(grid: &ContactGridSpec, strip_work: &[f64]) -> f64 {
    strip_work.iter().sum::<f64>() * grid.dy
}

/// Wear depth of each strip after one passage, eq. (12): w_3j = C_w W_j / rho, with the strips
/// placed on the rail profile's y (centres y_offset + y_j cos(angle), width dy cos(angle)).
pub fn strip_depths(
    grid: &ContactGridSpec,
    strip_work: &[f64],
    material: &WearMaterial,
) -> Result<StripDepths, WearError> {
    grid.validate()?;
    material.validate()?;
    if strip_work.len() != grid.ny {
        return Err(invalid(
            "strip work length",
            strip_work.len() as f64,
            &format!("ny = {}", grid.ny),
        ));
    }
    let c = grid.contact_angle.cos();
    let mut depth = Vec::with_capacity(grid.ny);
    for (j, &w) in strip_work.iter().enumerate() {
        check_non_negative(format_args!("strip work[{j}]"), w)?;
        depth.push(material.wear_coefficient * w / material.density);
    }
    let y = (0..grid.ny).map(|j| grid.y_offset + grid.strip_centre(j) * c).collect();
    Ok(StripDepths { y, depth, width: grid.dy * c })
}

impl RailWearMap {
    /// The accumulated wear depth w_3j at the centre of every element of a contact grid at
    /// route position `s` (layout j*nx + i, m, constant along x within a section), for the gap
    /// of eq. (5): the solver uses h_j + w_3j (removed material opens the gap). Element centres
    /// are placed on the rail profile's y as in [`strip_depths`]; the section is the one
    /// containing s (piecewise constant in s, like the section's worn profile).
    pub fn wear_on_contact_grid(
        &self,
        rail: usize,
        s: f64,
        grid: &ContactGridSpec,
    ) -> Result<Vec<f64>, WearError> {
        grid.validate()?;
        let c = grid.contact_angle.cos();
        let mut w = Vec::with_capacity(grid.nx * grid.ny);
        for j in 0..grid.ny {
            let d = self.depth_at(rail, s, grid.y_offset + grid.strip_centre(j) * c)?;
            w.extend(std::iter::repeat_n(d, grid.nx));
        }
        Ok(w)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::wear::WearMapParams;

    /// A steady frictional power density: an elliptic patch a x b with
    /// P = P0 sqrt(1 - x^2/a^2 - y^2/b^2) (the shape of a Hertz pressure times a uniform slip
    /// velocity).
    fn elliptic_power(grid: &ContactGridSpec, a: f64, b: f64, p0: f64) -> Vec<f64> {
        let mut p = vec![0.0; grid.nx * grid.ny];
        for j in 0..grid.ny {
            let y = grid.strip_centre(j);
            for i in 0..grid.nx {
                let x = (i as f64 + 0.5 - 0.5 * grid.nx as f64) * grid.dx;
                let r = 1.0 - (x / a).powi(2) - (y / b).powi(2);
                p[j * grid.nx + i] = if r > 0.0 { p0 * r.sqrt() } else { 0.0 };
            }
        }
        p
    }

    /// Convergence study against the analytic strip integral: for the elliptic power density,
    /// W(y) = integral P dx / V = P0 (pi/2) a (1 - y^2/b^2) / V, and the total work per metre
    /// integral P dA / V = P0 (2/3) pi a b / V. On the paper's 0.8 mm grid (a = 6 mm, b = 4 mm)
    /// the centre strip is within 1 % and the total within 2 %; refining the grid 8 times must
    /// cut both errors at least 16-fold (order >= 4/3: the midpoint rule on the square-root edge
    /// of the patch converges as h^1.5 or better; measured 62 and 179).
    #[test]
    fn strip_work_converges_to_analytic_integral() {
        let (a, b, p0, v) = (6.0e-3, 4.0e-3, 2.0e9, 33.0);
        let exact_centre = p0 * std::f64::consts::FRAC_PI_2 * a / v;
        let exact_total = p0 * 2.0 / 3.0 * std::f64::consts::PI * a * b / v;
        let (mut centre_err, mut total_err) = (vec![], vec![]);
        for refine in [1usize, 8] {
            let n = 21 * refine;
            let h = 0.8e-3 / refine as f64;
            let g =
                ContactGridSpec { nx: n, ny: n, dx: h, dy: h, y_offset: 0.0, contact_angle: 0.0 };
            let w = strip_work_from_power(&g, &elliptic_power(&g, a, b, p0), v).unwrap();
            centre_err.push(((w[n / 2] - exact_centre) / exact_centre).abs());
            total_err.push(((work_per_metre(&g, &w) - exact_total) / exact_total).abs());
        }
        assert!(centre_err[0] < 1e-2, "paper grid centre strip error {:e}", centre_err[0]);
        assert!(total_err[0] < 2e-2, "paper grid total work error {:e}", total_err[0]);
        assert!(centre_err[1] < centre_err[0] / 16.0, "no convergence: {centre_err:?}");
        assert!(total_err[1] < total_err[0] / 16.0, "no convergence: {total_err:?}");
    }

    /// The transient (step work) and steady (power) routes agree when f_w = P dx / V (one step
    /// of dx lasts dx / V); relative 1e-14.
    #[test]
    fn step_work_and_power_routes_agree() {
        let g = ContactGridSpec::paper(0.002);
        let v = 27.7;
        let p = elliptic_power(&g, 5e-3, 3e-3, 1e9);
        let f: Vec<f64> = p.iter().map(|x| x * g.dx / v).collect();
        let a = strip_work_from_power(&g, &p, v).unwrap();
        let b = strip_work_from_step_work(&g, &f).unwrap();
        for (x, y) in a.iter().zip(&b) {
            assert!((x - y).abs() <= 1e-14 * x.abs().max(1e-300), "{x} vs {y}");
        }
    }

    /// Conservation: after deposits, worn area x section length x rho equals C_w x
    /// the total frictional work on that section, relative 1e-12. Deposits at several grid
    /// offsets and scales, with the default smoothing.
    #[test]
    fn worn_area_times_length_times_density_equals_cw_times_work() {
        let mat = WearMaterial::default();
        let mut map = RailWearMap::new(WearMapParams::over(0.0, 10.0)).unwrap();
        let section = map.section_index(5.2).unwrap();
        let (s0, s1) = map.section_bounds(section).unwrap();
        let length = s1 - s0;
        let mut total_work = 0.0; // J on the section
        for (n, &(offset, scale)) in
            [(0.0, 1.0), (1.234e-3, 2.0), (-3.3e-3 * 2f64.sqrt(), 0.5)].iter().enumerate()
        {
            let g = ContactGridSpec::paper(offset);
            let p = elliptic_power(&g, 6e-3, 4e-3, 3.0e7 * (n + 1) as f64);
            let w = strip_work_from_power(&g, &p, 33.0).unwrap();
            total_work += scale * work_per_metre(&g, &w) * length;
            let strips = strip_depths(&g, &w, &mat).unwrap();
            map.deposit(0, 5.2, &strips, scale).unwrap();
        }
        let lhs = map.worn_area(0, section).unwrap() * length * mat.density;
        let rhs = mat.wear_coefficient * total_work;
        assert!(rhs > 0.0);
        assert!(((lhs - rhs) / rhs).abs() < 1e-12, "{lhs:e} vs {rhs:e}");
        assert!((map.total_volume(0).unwrap() * mat.density - rhs).abs() < 1e-12 * rhs);
        assert_eq!(map.total_volume(1).unwrap(), 0.0);
    }

    /// Conservation at pass level: five contact samples of 0.1 m each (different patches and
    /// offsets) staged in one 0.5 m section and committed at scale 3: worn area x section length
    /// x rho = C_w x scale x sum over samples of (work per metre x 0.1 m), relative 1e-12.
    #[test]
    fn conservation_with_staged_samples() {
        let mat = WearMaterial::default();
        let mut map = RailWearMap::new(WearMapParams::over(0.0, 10.0)).unwrap();
        let mut work = 0.0;
        for n in 0..5 {
            let g = ContactGridSpec::paper(-4e-3 + 1.7e-3 * n as f64);
            let p = elliptic_power(&g, 5e-3 + 2e-4 * n as f64, 4e-3, 2.0e7 * (1 + n % 2) as f64);
            let w = strip_work_from_power(&g, &p, 33.0).unwrap();
            work += work_per_metre(&g, &w) * 0.1;
            map.stage(1, 7.05 + 0.1 * n as f64, &strip_depths(&g, &w, &mat).unwrap(), 0.1).unwrap();
        }
        let r = map.commit_pass(3.0).unwrap();
        let rhs = mat.wear_coefficient * 3.0 * work;
        let lhs = map.worn_area(1, 14).unwrap() * 0.5 * mat.density;
        assert!(((lhs - rhs) / rhs).abs() < 1e-12, "{lhs:e} vs {rhs:e}");
        assert!((r.volume[1] * mat.density - rhs).abs() < 1e-12 * rhs && r.volume[0] == 0.0);
    }

    /// On an inclined contact the strips project on y with cos(angle): the integral of depth
    /// over y is cos(angle) times C_w W / rho per metre (the area along the surface is kept);
    /// relative 1e-12.
    #[test]
    fn inclined_contact_projects_strips() {
        let mat = WearMaterial::default();
        let g = ContactGridSpec { contact_angle: 0.6, ..ContactGridSpec::paper(0.01) };
        let p = elliptic_power(&g, 6e-3, 4e-3, 1e9);
        let w = strip_work_from_power(&g, &p, 20.0).unwrap();
        let s = strip_depths(&g, &w, &mat).unwrap();
        let expect = 0.6f64.cos() * mat.wear_coefficient * work_per_metre(&g, &w) / mat.density;
        assert!((s.area() - expect).abs() < 1e-12 * expect);
        assert!((s.y[20] - s.y[0] - 20.0 * 0.8e-3 * 0.6f64.cos()).abs() < 1e-15);
    }

    /// The wear seen by the contact grid: on a linear depth profile d = alpha + beta y it is
    /// exact at the element centres (1e-15 relative), constant along x, with the centres
    /// projected by cos(angle); a bad grid or s is an error.
    #[test]
    fn wear_on_contact_grid_samples_the_section() {
        let mut map = RailWearMap::new(WearMapParams::over(0.0, 2.0)).unwrap();
        let lin: Vec<f64> = map.lateral_centres().iter().map(|y| 4e-6 + 1e-4 * y).collect();
        map.set_section_profile(0, 1, &lin).unwrap();
        let g = ContactGridSpec { contact_angle: 0.3, ..ContactGridSpec::paper(0.012) };
        let w = map.wear_on_contact_grid(0, 0.7, &g).unwrap();
        assert_eq!(w.len(), 441);
        for j in 0..21 {
            let y = 0.012 + g.strip_centre(j) * 0.3f64.cos();
            for i in 0..21 {
                assert!((w[j * 21 + i] - (4e-6 + 1e-4 * y)).abs() < 1e-15 * 4e-6 * 2.0);
            }
        }
        assert!(map.wear_on_contact_grid(0, 2.5, &g).is_err());
        assert!(map.wear_on_contact_grid(0, 0.7, &ContactGridSpec { dy: 0.0, ..g }).is_err());
    }

    /// Bad inputs are errors with the field named.
    #[test]
    fn bad_inputs_are_errors() {
        let g = ContactGridSpec::paper(0.0);
        let good = vec![0.0; 441];
        assert!(strip_work_from_power(&g, &good[..440], 30.0).is_err());
        assert!(strip_work_from_power(&g, &good, 0.0).is_err());
        assert!(strip_work_from_power(&g, &good, f64::NAN).is_err());
        let mut bad = good.clone();
        bad[30] = f64::NAN;
        let e = strip_work_from_step_work(&g, &bad).unwrap_err().to_string();
        assert!(e.contains("i = 9, j = 1"), "{e}");
        bad[30] = -1.0;
        assert!(strip_work_from_step_work(&g, &bad).is_err());
        for g in [
            ContactGridSpec { dx: 0.0, ..g },
            ContactGridSpec { dy: -1.0, ..g },
            ContactGridSpec { nx: 0, ..g },
            ContactGridSpec { y_offset: f64::INFINITY, ..g },
            ContactGridSpec { contact_angle: 2.0, ..g },
        ] {
            assert!(strip_work_from_step_work(&g, &good).is_err(), "{g:?}");
        }
        let w = vec![1.0; 21];
        assert!(strip_depths(&g, &w[..20], &WearMaterial::default()).is_err());
        let m = WearMaterial { wear_coefficient: -1.0, ..Default::default() };
        assert!(strip_depths(&g, &w, &m).is_err());
        let m = WearMaterial { density: 0.0, ..Default::default() };
        assert!(strip_depths(&g, &w, &m).is_err());
    }
}
