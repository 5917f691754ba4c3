//! The flexible track of the paper's section 2.2.2 (Figs. 5-8), after Zhai's model (Zhai 1996;
//! Zhai, Wang and Lin, JSV 270 (2004)):
//!
//! - each rail an Euler beam of length L with hinged ends; vertical bending z, lateral bending
//!   y and torsion theta by modal superposition, w(x, t) = sum_k q_k(t) sin(k pi x / L),
//!   k = 1..N (Rayleigh-Ritz, the paper's refs. [35, 36]); modal mass m L / 2, modal stiffness
//!   EI (k pi / L)^4 L / 2 (bending) and GK (k pi / L)^2 L / 2 (torsion, inertia rho I_0 L / 2);
//! - rigid sleepers with vertical, lateral and roll motion, joined to each rail seat by the
//!   fastening: two vertical pad springs/dampers at +- `pad_spring_offset` from the rail centre
//!   line under the foot (F_z1i, F_z2i of Fig. 5) and one lateral spring/damper at the foot
//!   (F_yi). The rail's torsion couples to the sleeper through both: the two vertical pad
//!   springs resist the rail's roll relative to the sleeper's roll, and the lateral spring
//!   acts at the foot, `shear_centre_height` below the torsion centre o_r;
//! - the sleeper's lateral restraint by the ballast bed, a spring/damper to the ground (Fig. 6);
//! - one vertical ballast body under each rail seat: ballast spring/damper to the sleeper,
//!   subgrade spring/damper to the ground, shear springs/dampers to the neighbouring bodies
//!   (Fig. 7); eq. (3): the (virtual) ballast bodies next to the two ends of the track, beyond
//!   the first and the last sleeper, are fixed.
//!
//! Sleeper kinematics: the sleeper is a rigid bar whose reference point is the centre of its
//! top surface (the rail-seat plane); its roll phi moves a seat point at lateral position y by
//! phi * y vertically; the sleeper's own height is neglected for the lateral motion of the seat.
//! Gravity on the track is not modelled: displacements are measured from the unloaded track's
//! equilibrium, the wheel loads carry the vehicle's weight.
//!
//! Degrees of freedom (`q`, `v`, `acc`, length `dof()`), see [`DofLayout`]:
//! rail modal coordinates (rail 0 left, 1 right; motion 0 vertical z, 1 lateral y,
//! 2 torsion theta; modes k = 1..N), then per sleeper (Z_s, Y_s, phi_s), then per sleeper the
//! ballast bodies (Z_bL, Z_bR). Rail modal coordinates are in m (bending) and rad (torsion).

use std::sync::{Mutex, OnceLock};

use super::kernels::{dots6, dots_wheels, padded_len, slot, SupportBasis, FIELDS, WHEELS};
use super::params::{TrackError, TrackParams};
use super::{RailMotion, TrackModel, WheelForces};
use crate::geometry::RailOffset;

/// Motion index of the rail's vertical bending.
pub const VERTICAL: usize = 0;
/// Motion index of the rail's lateral bending.
pub const LATERAL: usize = 1;
/// Motion index of the rail's torsion.
pub const TORSION: usize = 2;

/// Where each degree of freedom sits in the state vectors.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct DofLayout {
    /// Modes per rail and motion, N.
    pub modes: usize,
    /// Number of sleepers.
    pub sleepers: usize,
}

impl DofLayout {
    /// Index of modal coordinate `k` (0-based: mode k + 1) of `motion` of `rail` (0 left).
    pub fn rail_mode(&self, rail: usize, motion: usize, k: usize) -> usize {
        (rail * 3 + motion) * self.modes + k
    }
    /// First index of the sleeper block.
    pub fn sleeper_base(&self) -> usize {
        6 * self.modes
    }
    /// Index of sleeper `i`'s motion `c` (0 vertical Z_s, 1 lateral Y_s, 2 roll phi_s).
    pub fn sleeper(&self, i: usize, c: usize) -> usize {
        self.sleeper_base() + 3 * i + c
    }
    /// First index of the ballast block.
    pub fn ballast_base(&self) -> usize {
        self.sleeper_base() + 3 * self.sleepers
    }
    /// Index of the ballast body under sleeper `i`'s rail seat on `side` (0 left).
    pub fn ballast(&self, i: usize, side: usize) -> usize {
        self.ballast_base() + 2 * i + side
    }
    /// Total number of degrees of freedom.
    pub fn dof(&self) -> usize {
        self.ballast_base() + 2 * self.sleepers
    }
}

/// What defines a [`FlexibleTrack`]: its parameters and the wheel positions. A track
/// serializes as this and is rebuilt (and re-validated) from it.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TrackSetup {
    pub params: TrackParams,
    /// Wheel positions from end A (m), `[wheelset][side]`.
    pub wheel_positions: [[f64; 2]; 2],
}

/// The flexible track: two modal rail beams on discrete sleepers and ballast bodies.
/// Build it with [`FlexibleTrack::new`]; the state (q, v) is owned by the integrator.
#[derive(Debug, serde::Serialize, serde::Deserialize)]
#[serde(try_from = "TrackSetup", into = "TrackSetup")]
pub struct FlexibleTrack {
    params: TrackParams,
    layout: DofLayout,
    sleeper_x: Vec<f64>,
    wheel_x: [[f64; 2]; 2],
    /// Mode shapes at the sleepers, sin(k pi x_i / L), folded where they alias
    /// (`kernels::SupportBasis`).
    basis: SupportBasis,
    /// Mode shapes at the wheels, row-major `[wheelset * 2 + side][mode]`.
    phi_wheel: Vec<f64>,
    /// Modal stiffness, `[motion][mode]` (N/m for bending, N m/rad for torsion).
    modal_stiffness: Vec<f64>,
    /// Diagonal mass of every degree of freedom (kg, or kg m^2).
    mass: Vec<f64>,
    inv_mass: Vec<f64>,
    /// Height of the head top above the torsion centre (m): the lever arm of the lateral
    /// wheel force's torsion moment.
    head_lever: f64,
    /// The fastening's constants, shared by the folding and the support forces.
    fastening: Fastening,
    omega_max: OnceLock<f64>,
    damping_max: OnceLock<f64>,
    /// Work space of `generalized_forces` (the combined modal force fields), reused so that
    /// the hot path does not allocate; a call that finds it busy uses its own.
    scratch: Mutex<Workspace>,
}

impl TryFrom<TrackSetup> for FlexibleTrack {
    type Error = TrackError;
    fn try_from(s: TrackSetup) -> Result<Self, TrackError> {
        Self::new(s.params, s.wheel_positions)
    }
}

impl From<FlexibleTrack> for TrackSetup {
    fn from(t: FlexibleTrack) -> Self {
        TrackSetup { params: t.params, wheel_positions: t.wheel_x }
    }
}

impl Clone for FlexibleTrack {
    fn clone(&self) -> Self {
        Self {
            params: self.params.clone(),
            layout: self.layout,
            sleeper_x: self.sleeper_x.clone(),
            wheel_x: self.wheel_x,
            basis: self.basis.clone(),
            phi_wheel: self.phi_wheel.clone(),
            modal_stiffness: self.modal_stiffness.clone(),
            mass: self.mass.clone(),
            inv_mass: self.inv_mass.clone(),
            head_lever: self.head_lever,
            fastening: self.fastening,
            omega_max: self.omega_max.clone(),
            damping_max: self.damping_max.clone(),
            scratch: Mutex::new(Workspace::for_basis(&self.basis)),
        }
    }
}

/// The fastening's constants per rail seat as `generalized_forces` uses them: each of the two
/// vertical pad springs' stiffness and damping (half the seat's, N/m and N s/m), the lateral
/// spring's, the pad springs' offset a from the rail's centre line and the lateral spring's
/// depth d below the torsion centre (m).
#[derive(Clone, Copy, Debug, PartialEq)]
struct Fastening {
    kpv: f64,
    cpv: f64,
    kph: f64,
    cph: f64,
    a: f64,
    d: f64,
}

impl Fastening {
    fn of(p: &TrackParams) -> Fastening {
        Fastening {
            kpv: 0.5 * p.fastening_vertical_stiffness,
            cpv: 0.5 * p.fastening_vertical_damping,
            kph: p.fastening_lateral_stiffness,
            cph: p.fastening_lateral_damping,
            a: p.pad_spring_offset,
            d: p.shear_centre_height,
        }
    }
}

/// Mode shape sin(k pi x / L) for k = 1..n at position x.
fn mode_row(x: f64, length: f64, n: usize) -> impl Iterator<Item = f64> {
    (1..=n).map(move |k| (k as f64 * std::f64::consts::PI * x / length).sin())
}

/// Work space of `generalized_forces`, reused so that the hot path does not allocate.
#[derive(Clone, Debug, Default)]
struct Workspace {
    /// The fastening forces' rail-side parts as modal fields, folded onto the basis's reduced
    /// columns (padded layout of `kernels`).
    fields: Vec<f64>,
    /// The forces of the fastenings on the rails at each sleeper (padded layout).
    seat_forces: Vec<f64>,
    /// Their projection on the reduced columns, `[field][column]`.
    reduced: Vec<f64>,
    /// One rail's three modal fields before folding, `[motion][mode]` (vertical, lateral,
    /// torsion).
    modal: Vec<f64>,
}

impl Workspace {
    fn for_basis(basis: &SupportBasis) -> Workspace {
        Workspace {
            fields: vec![0.0; padded_len(basis.cols)],
            seat_forces: vec![0.0; padded_len(basis.rows)],
            reduced: vec![0.0; FIELDS * basis.cols],
            modal: vec![0.0; 3 * basis.fold.len()],
        }
    }
}

/// `out[k] += g row[k]` over the modes of one rail block: a point load at one point (mode
/// shapes `row`) added to the generalized forces. Compiled also for AVX2.
#[multiversion::multiversion(targets("x86_64+avx2"))]
fn axpy(row: &[f64], g: f64, out: &mut [f64]) {
    for (o, r) in out.iter_mut().zip(row) {
        *o += g * r;
    }
}

impl FlexibleTrack {
    /// Build the track for `params` with the wheels at `wheel_x` (m from end A, `[wheelset]
    /// [side]`, each strictly inside the beam).
    pub fn new(params: TrackParams, wheel_x: [[f64; 2]; 2]) -> Result<Self, TrackError> {
        params.validate()?;
        let l = params.beam_length;
        for (ws, pair) in wheel_x.iter().enumerate() {
            for (side, &x) in pair.iter().enumerate() {
                if !(x.is_finite() && x > 0.0 && x < l) {
                    return Err(TrackError::new(format!(
                        "wheel position [wheelset {ws}][side {side}] = {x} m is out of range \
                         (0, {l}) m (inside the hinged beam)"
                    )));
                }
            }
        }
        let n = params.mode_count;
        let layout = DofLayout { modes: n, sleepers: params.sleeper_count };
        let sleeper_x = params.sleeper_positions();
        let basis = SupportBasis::new(&sleeper_x, l, n);
        let phi_wheel: Vec<f64> =
            wheel_x.iter().flatten().flat_map(|&x| mode_row(x, l, n)).collect();

        let half_l = 0.5 * l;
        let mut modal_stiffness = vec![0.0; 3 * n];
        for k in 0..n {
            let kl = (k + 1) as f64 * std::f64::consts::PI / l;
            modal_stiffness[VERTICAL * n + k] =
                params.youngs_modulus * params.inertia_vertical * kl.powi(4) * half_l;
            modal_stiffness[LATERAL * n + k] =
                params.youngs_modulus * params.inertia_lateral * kl.powi(4) * half_l;
            modal_stiffness[TORSION * n + k] = params.torsional_stiffness * kl * kl * half_l;
        }
        let mut mass = vec![0.0; layout.dof()];
        for rail in 0..2 {
            for k in 0..n {
                mass[layout.rail_mode(rail, VERTICAL, k)] = params.rail_mass_per_length * half_l;
                mass[layout.rail_mode(rail, LATERAL, k)] = params.rail_mass_per_length * half_l;
                mass[layout.rail_mode(rail, TORSION, k)] =
                    params.rail_density * params.polar_inertia * half_l;
            }
        }
        for i in 0..layout.sleepers {
            mass[layout.sleeper(i, 0)] = params.sleeper_mass;
            mass[layout.sleeper(i, 1)] = params.sleeper_mass;
            mass[layout.sleeper(i, 2)] = params.sleeper_roll_inertia;
            mass[layout.ballast(i, 0)] = params.ballast_mass;
            mass[layout.ballast(i, 1)] = params.ballast_mass;
        }
        let inv_mass = mass.iter().map(|m| 1.0 / m).collect();
        let head_lever = params.rail_height - params.shear_centre_height;
        let fastening = Fastening::of(&params);
        Ok(Self {
            fastening,
            params,
            layout,
            sleeper_x,
            wheel_x,
            scratch: Mutex::new(Workspace::for_basis(&basis)),
            basis,
            phi_wheel,
            modal_stiffness,
            mass,
            inv_mass,
            head_lever,
            omega_max: OnceLock::new(),
            damping_max: OnceLock::new(),
        })
    }

    /// The track with the vehicle at the beam's middle (the paper's Fig. 8): leading wheelset
    /// at L/2 + `half_wheelbase`, trailing at L/2 - `half_wheelbase` (the vehicle runs
    /// towards +X, away from end A).
    pub fn centred(params: TrackParams, half_wheelbase: f64) -> Result<Self, TrackError> {
        let c = 0.5 * params.beam_length;
        let lead = c + half_wheelbase;
        let trail = c - half_wheelbase;
        Self::new(params, [[lead, lead], [trail, trail]])
    }

    /// The static displacements q under the wheel forces (K q = F; see
    /// [`super::solve::static_deflection`]): the track's equilibrium, e.g. to start a run.
    pub fn static_deflection(&self, forces: &WheelForces) -> Result<Vec<f64>, TrackError> {
        super::solve::static_deflection(self, forces)
    }

    /// The parameters this track was built with.
    pub fn params(&self) -> &TrackParams {
        &self.params
    }

    /// Where each degree of freedom sits in the state vectors.
    pub fn layout(&self) -> DofLayout {
        self.layout
    }

    /// Sleeper positions from end A (m).
    pub fn sleeper_positions(&self) -> &[f64] {
        &self.sleeper_x
    }

    /// The diagonal mass of every degree of freedom (kg, kg m^2).
    pub fn mass_diagonal(&self) -> &[f64] {
        &self.mass
    }

    /// Height of the rail head's top above the torsion centre (m).
    pub fn head_lever(&self) -> f64 {
        self.head_lever
    }

    /// Generalized forces F(q, v) = F_wheels - K q - C v (before division by the mass), into
    /// `out`. `forces = None` means no wheel loads. Allocation-free. `q`, `v` and `out` must
    /// have length `dof()` (it panics otherwise; `accelerations` checks).
    ///
    /// In four parts: the rails' motion at the fastenings as folded modal fields
    /// (`fold_fastening_fields`), the sleepers' and ballast bodies' forces and the fastenings'
    /// forces on the rails at each sleeper (`support_forces`), those projected on the modes
    /// with the rails' modal stiffness (`rail_modal_forces`), and the wheels' point loads
    /// (`add_wheel_loads`).
    pub fn generalized_forces(
        &self,
        q: &[f64],
        v: &[f64],
        forces: Option<&WheelForces>,
        out: &mut [f64],
    ) {
        let mut guard = self.scratch.try_lock();
        let mut local;
        let ws: &mut Workspace = match guard.as_mut() {
            Ok(g) => g,
            Err(_) => {
                local = Workspace::for_basis(&self.basis);
                &mut local
            }
        };
        let nr = 6 * self.layout.modes;
        self.fold_fastening_fields(&q[..nr], &v[..nr], ws);
        // Every sleeper and ballast entry of `out` is written here, every rail entry below.
        self.support_forces(q, v, ws, out);
        self.rail_modal_forces(&q[..nr], ws, &mut out[..nr]);
        if let Some(forces) = forces {
            self.add_wheel_loads(forces, &mut out[..nr]);
        }
    }

    /// The fastening forces are linear in the rail's motion at the seat, so displacement and
    /// velocity are combined in modal space first (6 fields instead of 12 to sample at the
    /// sleepers): per rail, the pad's vertical force kpv z + cpv z', its moment
    /// a (kpv theta + cpv theta') and the lateral force kph (y - d theta) + cph (y' - d theta').
    /// Modes that sample the sleepers alike are folded onto one reduced column
    /// (`kernels::SupportBasis`): each column's sum is gathered over its modes in increasing
    /// order, into `ws.fields` (padded layout; the padding stays zero).
    fn fold_fastening_fields(&self, qr: &[f64], vr: &[f64], ws: &mut Workspace) {
        let n = self.layout.modes;
        let Fastening { kpv, cpv, kph, cph, a, d } = self.fastening;
        let basis = &self.basis;
        for side in 0..2 {
            let blk = |m: usize| (3 * side + m) * n;
            let (zq, zv) = (&qr[blk(VERTICAL)..][..n], &vr[blk(VERTICAL)..][..n]);
            let (yq, yv) = (&qr[blk(LATERAL)..][..n], &vr[blk(LATERAL)..][..n]);
            let (tq, tv) = (&qr[blk(TORSION)..][..n], &vr[blk(TORSION)..][..n]);
            // The three modal fields of this rail, mode by mode (a loop the compiler
            // vectorises): vertical, lateral, torsion.
            let (fz, rest) = ws.modal.split_at_mut(n);
            let (fy, ft) = rest.split_at_mut(n);
            for k in 0..n {
                fz[k] = kpv * zq[k] + cpv * zv[k];
                ft[k] = a * (kpv * tq[k] + cpv * tv[k]);
                fy[k] = kph * (yq[k] - d * tq[k]) + cph * (yv[k] - d * tv[k]);
            }
            let b = 3 * side;
            for c in 0..basis.cols {
                let mut sum = [0.0; 3];
                for &(k, sg) in basis.column_modes(c) {
                    sum[VERTICAL] += sg * fz[k];
                    sum[LATERAL] += sg * fy[k];
                    sum[TORSION] += sg * ft[k];
                }
                for (m, x) in sum.into_iter().enumerate() {
                    ws.fields[slot(c, b + m)] = x;
                }
            }
        }
    }

    /// The sleepers' and ballast bodies' generalized forces into `out` (every entry from the
    /// sleeper block on), and the forces of the fastenings on the rails at each sleeper into
    /// `ws.seat_forces`: the rail fields are sampled at each sleeper (`kernels::dots6`).
    fn support_forces(&self, q: &[f64], v: &[f64], ws: &mut Workspace, out: &mut [f64]) {
        let p = &self.params;
        let lay = self.layout;
        let Fastening { kpv, cpv, kph, cph, a, d } = self.fastening;
        let seat_y = [-p.rail_half_spacing, p.rail_half_spacing];
        let ns = lay.sleepers;
        for i in 0..ns {
            let r = dots6(self.basis.support_row(i), &ws.fields);
            let si = lay.sleeper(i, 0);
            let (zs, ys, ps) = (q[si], q[si + 1], q[si + 2]);
            let (zsd, ysd, psd) = (v[si], v[si + 1], v[si + 2]);
            let mut sleeper_f = [0.0; 3];
            sleeper_f[1] -= p.sleeper_lateral_stiffness * ys + p.sleeper_lateral_damping * ysd;
            for (side, &y_seat) in seat_y.iter().enumerate() {
                let b = 3 * side;
                // The two vertical pad springs at +-a (compression positive):
                // f+- = kpv (z +- a theta - Z_s - phi_s (y_seat +- a)) + cpv (rates).
                let base = kpv * (zs + ps * y_seat) + cpv * (zsd + psd * y_seat);
                let tilt = a * (kpv * ps + cpv * psd);
                let fp = r[b + VERTICAL] + r[b + TORSION] - base - tilt;
                let fm = r[b + VERTICAL] - r[b + TORSION] - base + tilt;
                // The lateral pad spring at the foot, d below the torsion centre:
                // f_y = kph (y - d theta - Y_s) + cph (rates).
                let fy = r[b + LATERAL] - kph * ys - cph * ysd;
                ws.seat_forces[slot(i, b + VERTICAL)] = -(fp + fm);
                ws.seat_forces[slot(i, b + LATERAL)] = -fy;
                ws.seat_forces[slot(i, b + TORSION)] = -a * (fp - fm) + d * fy;
                sleeper_f[0] += fp + fm;
                sleeper_f[1] += fy;
                sleeper_f[2] += fp * (y_seat + a) + fm * (y_seat - a);
                // Ballast spring between the sleeper's seat and the ballast body.
                let bi = lay.ballast(i, side);
                let (zb, zbd) = (q[bi], v[bi]);
                let db = zs + ps * y_seat - zb;
                let dbd = zsd + psd * y_seat - zbd;
                let fb = p.ballast_stiffness * db + p.ballast_damping * dbd;
                sleeper_f[0] -= fb;
                sleeper_f[2] -= fb * y_seat;
                // Subgrade, and shear to the neighbours (eq. 3: fixed bodies beyond the ends).
                let mut fz = fb - p.subgrade_stiffness * zb - p.subgrade_damping * zbd;
                let (zp, zpd) = if i > 0 {
                    let j = lay.ballast(i - 1, side);
                    (q[j], v[j])
                } else {
                    (0.0, 0.0)
                };
                let (zn, znd) = if i + 1 < ns {
                    let j = lay.ballast(i + 1, side);
                    (q[j], v[j])
                } else {
                    (0.0, 0.0)
                };
                fz -= p.ballast_shear_stiffness * (2.0 * zb - zp - zn)
                    + p.ballast_shear_damping * (2.0 * zbd - zpd - znd);
                out[bi] = fz;
            }
            out[si] = sleeper_f[0];
            out[si + 1] = sleeper_f[1];
            out[si + 2] = sleeper_f[2];
        }
    }

    /// The rails' generalized forces into `out` (the rail block): the modal stiffness
    /// (diagonal, no internal damping) and the modal forces of the fastenings, sum over
    /// sleepers of F_i sin(k pi x_i / L), as a product with the transposed mode-shape matrix
    /// on the reduced columns (one pass per column, no scatter), unfolded.
    fn rail_modal_forces(&self, qr: &[f64], ws: &mut Workspace, out: &mut [f64]) {
        let n = self.layout.modes;
        let basis = &self.basis;
        let cols = basis.cols;
        for c in 0..cols {
            let m = dots6(basis.column_row(c), &ws.seat_forces);
            for (b, x) in m.into_iter().enumerate() {
                ws.reduced[b * cols + c] = x;
            }
        }
        for b in 0..FIELDS {
            let motion = b % 3;
            let ks = &self.modal_stiffness[motion * n..(motion + 1) * n];
            let (ob, qb) = (&mut out[b * n..(b + 1) * n], &qr[b * n..(b + 1) * n]);
            let rb = &ws.reduced[b * cols..(b + 1) * cols];
            // Mode k's force sg_k R_c(k) - K_k q_k, run by run of the fold (contiguous columns).
            for run in &basis.runs {
                let modes = run.first..run.first + run.len;
                let (o, k, x) = (&mut ob[modes.clone()], &ks[modes.clone()], &qb[modes]);
                let (sg, r) = (run.sign, &rb[run.columns()]);
                let terms = o.iter_mut().zip(k).zip(x);
                if run.step < 0 {
                    for (((o, k), x), r) in terms.zip(r.iter().rev()) {
                        *o = sg * r - k * x;
                    }
                } else {
                    for (((o, k), x), r) in terms.zip(r) {
                        *o = sg * r - k * x;
                    }
                }
            }
        }
    }

    /// The wheels' point loads added to the rail block `out`: F sin(k pi x_w / L) on the
    /// modes of their rail.
    fn add_wheel_loads(&self, forces: &WheelForces, out: &mut [f64]) {
        let n = self.layout.modes;
        for (wset, pair) in forces.iter().enumerate() {
            for (side, f) in pair.iter().enumerate() {
                let w = wset * 2 + side;
                let row = &self.phi_wheel[w * n..(w + 1) * n];
                let b = 3 * side;
                // Moment about +X of the vertical force at lever e and the lateral force at the
                // head top, head_lever above o_r (Fig. 5): M = e P + h F_y + M_x.
                let moment =
                    f.contact_offset * f.vertical + self.head_lever * f.lateral + f.roll_moment;
                for (m, g) in [(VERTICAL, f.vertical), (LATERAL, f.lateral), (TORSION, moment)] {
                    axpy(row, g, &mut out[(b + m) * n..(b + m + 1) * n]);
                }
            }
        }
    }

    /// Kinetic and strain energy (J) of a state: T = v' M v / 2, U = q' K q / 2.
    pub fn energy_parts(&self, q: &[f64], v: &[f64]) -> (f64, f64) {
        let kinetic = 0.5 * self.mass.iter().zip(v).map(|(m, v)| m * v * v).sum::<f64>();
        let zero = vec![0.0; q.len()];
        let mut f = vec![0.0; q.len()];
        self.generalized_forces(q, &zero, None, &mut f);
        let strain = -0.5 * q.iter().zip(&f).map(|(q, f)| q * f).sum::<f64>();
        (kinetic, strain)
    }

    /// Displacements of one rail (`side`) at an arbitrary position `x` (m): (lateral of the
    /// head top, vertical, roll), from the modal coordinates `q`.
    pub fn rail_offset_at(&self, q: &[f64], side: usize, x: f64) -> RailOffset {
        let n = self.layout.modes;
        let mut s = [0.0; 3];
        for (k, phi) in mode_row(x, self.params.beam_length, n).enumerate() {
            for (m, sm) in s.iter_mut().enumerate() {
                *sm += phi * q[self.layout.rail_mode(side, m, k)];
            }
        }
        RailOffset {
            lateral: s[LATERAL] + self.head_lever * s[TORSION],
            vertical: s[VERTICAL],
            roll: s[TORSION],
        }
    }

    /// The largest diagonal-scaled Gershgorin row sum of M^-1/2 K M^-1/2 (`damping` false) or
    /// of M^-1/2 C M^-1/2 (`damping` true): an upper bound of the highest squared natural
    /// circular frequency of the undamped track, or of the fastest damping rate (Gershgorin's
    /// circle theorem on the symmetric scaled matrix). K or C is probed column by column
    /// through `generalized_forces` (a unit displacement or a unit velocity).
    fn gershgorin_bound(&self, damping: bool) -> f64 {
        let dof = self.layout.dof();
        let mut rows = vec![0.0; dof];
        let mut unit = vec![0.0; dof];
        let zero = vec![0.0; dof];
        let mut col = vec![0.0; dof];
        let sqrt_m: Vec<f64> = self.mass.iter().map(|m| m.sqrt()).collect();
        for j in 0..dof {
            unit[j] = 1.0;
            if damping {
                self.generalized_forces(&zero, &unit, None, &mut col);
            } else {
                self.generalized_forces(&unit, &zero, None, &mut col);
            }
            unit[j] = 0.0;
            for (i, c) in col.iter().enumerate() {
                rows[i] += c.abs() / (sqrt_m[i] * sqrt_m[j]);
            }
        }
        rows.iter().cloned().fold(0.0, f64::max)
    }

    /// The track's fastest damping rate (1/s), `TrackModel::max_damping_rate`: the largest
    /// eigenvalue of M^-1/2 C M^-1/2 from 80 Lanczos steps (Ritz value plus its residual,
    /// `solve::lanczos_largest_eigenvalue`), and never above the rigorous Gershgorin bound.
    /// For the defaults about 4.8e3 1/s, where the Gershgorin row sums give 2.4e4 (the
    /// coupling of each sleeper with all 120 modes of both rails adds up in absolute value).
    pub fn damping_rate_bound(&self) -> f64 {
        *self.damping_max.get_or_init(|| {
            let gershgorin = self.gershgorin_bound(true);
            let dof = self.layout.dof();
            let inv_sqrt_m: Vec<f64> = self.mass.iter().map(|m| 1.0 / m.sqrt()).collect();
            let zero = vec![0.0; dof];
            let mut v = vec![0.0; dof];
            let lanczos = super::solve::lanczos_largest_eigenvalue(dof, 80, |x, y| {
                // y = M^-1/2 C M^-1/2 x, with C v = -generalized_forces(0, v).
                for ((vi, xi), s) in v.iter_mut().zip(x).zip(&inv_sqrt_m) {
                    *vi = xi * s;
                }
                self.generalized_forces(&zero, &v, None, y);
                for (yi, s) in y.iter_mut().zip(&inv_sqrt_m) {
                    *yi *= -s;
                }
            });
            lanczos.map_or(gershgorin, |l| l.min(gershgorin))
        })
    }
}

impl TrackModel for FlexibleTrack {
    fn dof(&self) -> usize {
        self.layout.dof()
    }

    fn wheel_positions(&self) -> [[f64; 2]; 2] {
        self.wheel_x
    }

    /// Accelerations M^-1 (F_wheels - K q - C v). Slices of a length other than `dof()` give
    /// NaN accelerations (the trait has no error channel; the integrator sees the NaN).
    fn accelerations(&self, q: &[f64], v: &[f64], forces: &WheelForces, acc: &mut [f64]) {
        let dof = self.layout.dof();
        if q.len() != dof || v.len() != dof || acc.len() != dof {
            acc.fill(f64::NAN);
            return;
        }
        self.generalized_forces(q, v, Some(forces), acc);
        for (a, im) in acc.iter_mut().zip(&self.inv_mass) {
            *a *= im;
        }
    }

    /// The rail head under each wheel as a rigid body: `lateral` is the lateral displacement
    /// of the head top's centre (y + h theta, h = `head_lever`), `vertical` the vertical
    /// displacement of the rail's centre line (z), `roll` the rail's roll theta, about that
    /// point; a contact point at lateral offset e then moves vertically by z + e theta.
    fn rail_under_wheels(&self, q: &[f64], v: &[f64]) -> [[RailMotion; 2]; 2] {
        let n = self.layout.modes;
        // r[b][0 | 1][w]: block b (3 side + motion) of q | v at wheel w = 2 wheelset + side.
        let r: [[[f64; WHEELS]; 2]; 6] = std::array::from_fn(|b| {
            dots_wheels(&self.phi_wheel, &q[b * n..(b + 1) * n], &v[b * n..(b + 1) * n])
        });
        let h = self.head_lever;
        let mut out = [[RailMotion::default(); 2]; 2];
        for (ws, pair) in out.iter_mut().enumerate() {
            for (side, m) in pair.iter_mut().enumerate() {
                let w = ws * 2 + side;
                let at = |motion: usize, d: usize| r[3 * side + motion][d][w];
                m.offset = RailOffset {
                    lateral: at(LATERAL, 0) + h * at(TORSION, 0),
                    vertical: at(VERTICAL, 0),
                    roll: at(TORSION, 0),
                };
                m.velocity = RailOffset {
                    lateral: at(LATERAL, 1) + h * at(TORSION, 1),
                    vertical: at(VERTICAL, 1),
                    roll: at(TORSION, 1),
                };
            }
        }
        out
    }

    /// sqrt of a Gershgorin bound of the assembled undamped system (computed on first use,
    /// then cached): at least the true highest natural frequency, which for the defaults is
    /// the top vertical bending mode, sqrt(EI/m) (N pi / L)^2 (about 5.8 kHz for N = 120).
    fn max_circular_frequency(&self) -> f64 {
        *self.omega_max.get_or_init(|| self.gershgorin_bound(false).sqrt())
    }

    /// A Gershgorin bound of the largest eigenvalue of M^-1/2 C M^-1/2 (computed on first use,
    /// then cached): for the defaults the sleepers' and the rails' fastening damping, about
    /// 1.5e3 1/s.
    fn max_damping_rate(&self) -> f64 {
        self.damping_rate_bound()
    }

    fn static_displacements(&self, forces: &WheelForces) -> Result<Vec<f64>, String> {
        self.static_deflection(forces).map_err(|e| e.to_string())
    }

    fn mechanical_energy(&self, q: &[f64], v: &[f64]) -> f64 {
        let (kinetic, strain) = self.energy_parts(q, v);
        kinetic + strain
    }

    fn generalized_forces(
        &self,
        q: &[f64],
        v: &[f64],
        forces: Option<&WheelForces>,
        out: &mut [f64],
    ) {
        FlexibleTrack::generalized_forces(self, q, v, forces, out);
    }

    fn newmark_blocks(&self) -> Result<super::newmark::TrackBlocks, String> {
        super::newmark::TrackBlocks::new(self).map_err(|e| e.to_string())
    }
}
