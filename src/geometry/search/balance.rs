//! The pose balance of the paper's section 2.2.5: the wheelset's roll at which the smallest
//! vertical distances of the left and right wheels to their rails are equal, by bracketing and
//! Illinois regula falsi on the candidates the scans found, verified by a scan at the balanced
//! roll.

use super::{GeometryError, Probe, RailFrame, Solution, WheelsetGeometryModel, SIDE_NAMES};
use crate::geometry::{WheelContacts, WheelsetGeometry, WheelsetPose, LEFT, MAX_CONTACTS, RIGHT};
use crate::numeric::Illinois;

/// One side's scan: the probes at the scan parameters (None: off the rail or skipped) and the
/// refined local minima sorted by distance.
type ScanResult = (Vec<Option<Probe>>, Vec<Probe>);

/// Bound on the rail slope |dZ/dY| under a wheel point used to skip far samples in the
/// verification scan (a 79 degree flank; steeper parts cannot carry the tread or flange).
const PRUNE_SLOPE: f64 = 5.0;

impl WheelsetGeometryModel {
    /// Solve roll and height for a pose; height relative to the wheelset frame's zero.
    pub(super) fn solve(&self, pose: &WheelsetPose) -> Result<Solution, GeometryError> {
        self.solve_from(pose, 0.0)
    }

    /// [`Self::solve`] with the roll iteration started at `roll_start` (rad; 0 when it is not
    /// finite or beyond 0.1 rad).
    pub(super) fn solve_from(
        &self,
        pose: &WheelsetPose,
        roll_start: f64,
    ) -> Result<Solution, GeometryError> {
        Self::check_pose(pose)?;
        let frames = [self.rail_frame(pose, LEFT), self.rail_frame(pose, RIGHT)];
        // Full scans find the candidate contacts; the roll iteration then follows only the
        // candidates (each refined near its last position), and a scan at the balanced roll
        // verifies that no other part of the profiles came closer (else repeat from there).
        // The verification scan skips samples that provably stay out of reach: rolling by
        // dphi changes a wheel point's vertical distance by at most
        // (|Y'| + PRUNE_SLOPE |Z'|) |dphi| to first order (Y', Z' from the wheelset centre),
        // taken twice, plus a margin.
        let no_skip = [vec![], vec![]];
        let scan_both = |phi: f64,
                         skip: &[Vec<bool>; 2]|
         -> Result<[ScanResult; 2], GeometryError> {
            let mut out: [ScanResult; 2] = Default::default();
            for side in [LEFT, RIGHT] {
                let probes = self.scan_skipping(pose, phi, side, &frames[side], &skip[side]);
                let minima = self.local_minima_of(pose, phi, side, &frames[side], &probes);
                if minima.is_empty() {
                    return Err(format!("contact search: {} wheel is not above its rail (lateral {} m, yaw {} rad, roll {phi} rad; rail offsets lateral {} / {} m, vertical {} / {} m, roll {} / {} rad)", SIDE_NAMES[side], pose.lateral, pose.yaw, pose.rails[0].lateral, pose.rails[1].lateral, pose.rails[0].vertical, pose.rails[1].vertical, pose.rails[0].roll, pose.rails[1].roll));
                }
                out[side] = (probes, minima);
            }
            Ok(out)
        };
        let mut phi0 =
            if roll_start.is_finite() && roll_start.abs() < 0.1 { roll_start } else { 0.0 };
        let mut scanned = scan_both(phi0, &no_skip)?;
        let mut phi = 0.0;
        let mut verified = false;
        for _ in 0..4 {
            let cands = [scanned[LEFT].1.clone(), scanned[RIGHT].1.clone()];
            let tracked_min = |phi: f64| -> [f64; 2] {
                let mut d = [f64::MAX; 2];
                for side in [LEFT, RIGHT] {
                    for c in &cands[side] {
                        if let Some(p) = self.refine_near(pose, phi, side, &frames[side], c) {
                            d[side] = d[side].min(p.d);
                        }
                    }
                }
                d
            };
            // A roll at which a side's tracked candidates all fail to refine has no tracked
            // distance on that side (f64::MAX): its difference is no sign to bracket with (it
            // sent the bracket to -0.1 rad with a gauge corner contact on irregular rails, and
            // the verification scan there found the wheel off its rail). Then the full scans
            // below take over.
            let tracked = self.balance(pose, phi0, |phi| {
                let d = tracked_min(phi);
                if d[LEFT] == f64::MAX || d[RIGHT] == f64::MAX {
                    return Err("contact search: a tracked candidate was lost".to_string());
                }
                Ok(d[LEFT] - d[RIGHT])
            });
            phi = match tracked {
                Ok(phi) => phi,
                Err(_) => break,
            };
            let d_track = tracked_min(phi);
            let dphi = (phi - phi0).abs();
            let mut skip: [Vec<bool>; 2] = [vec![], vec![]];
            for side in [LEFT, RIGHT] {
                let reach = d_track[side] + self.settings.max_secondary_gap + 2e-4;
                skip[side] = scanned[side]
                    .0
                    .iter()
                    .map(|p| match p {
                        Some(p) => {
                            let arm =
                                (p.point[1] - pose.lateral).abs() + PRUNE_SLOPE * p.point[2].abs();
                            self.settings.prune_verification && p.d - 2.0 * arm * dphi > reach
                        }
                        None => false,
                    })
                    .collect();
            }
            scanned = scan_both(phi, &skip)?;
            let g_full = scanned[LEFT].1[0].d - scanned[RIGHT].1[0].d;
            if g_full.abs() < 1e-12 {
                verified = true;
                break;
            }
            phi0 = phi;
        }
        let mut minima = [scanned[LEFT].1.clone(), scanned[RIGHT].1.clone()];
        if !verified {
            // Robust fallback: every roll iterate scans the whole profiles.
            let full = |phi: f64| {
                scan_both(phi, &no_skip).map(|m| [m[LEFT].1.clone(), m[RIGHT].1.clone()])
            };
            phi =
                self.balance(pose, phi0, |phi| full(phi).map(|m| m[LEFT][0].d - m[RIGHT][0].d))?;
            minima = full(phi)?;
        }
        self.solution_at(pose, &frames, phi, &minima)
    }

    /// The solution at the balanced roll `phi` from each side's local minima (nearest first):
    /// the contact points, their probes and their locations in the track frame.
    fn solution_at(
        &self,
        pose: &WheelsetPose,
        frames: &[RailFrame; 2],
        phi: f64,
        minima: &[Vec<Probe>; 2],
    ) -> Result<Solution, GeometryError> {
        let height = 0.5 * (minima[LEFT][0].d + minima[RIGHT][0].d);
        let mut geometry = WheelsetGeometry { roll: phi, height, ..Default::default() };
        let mut probes: [Vec<Probe>; 2] = [vec![], vec![]];
        for side in [LEFT, RIGHT] {
            let found = self.contacts(side, &minima[side]);
            let mut wc = WheelContacts::default();
            for p in found.iter().take(MAX_CONTACTS) {
                let cp = self.contact_point(pose, phi, side, &frames[side], p, height);
                wc.points[wc.count] = cp;
                wc.count += 1;
                probes[side].push(*p);
            }
            geometry.wheels[side] = wc;
        }
        let mut locations: [Vec<[f64; 3]>; 2] = [vec![], vec![]];
        for side in [LEFT, RIGHT] {
            for p in &probes[side] {
                let r = self.rails[side].at(p.s_r);
                let q = frames[side].to_track(r.y, r.z);
                locations[side].push([p.point[0], q[0], q[1]]);
            }
        }
        Ok(Solution { pose: *pose, geometry, probes, locations, roll: phi, height })
    }

    /// The roll at which g(phi) = d_left - d_right vanishes; g increases with phi (positive
    /// roll lowers the right wheel). Bracketing from `phi0`, then Illinois regula falsi.
    fn balance(
        &self,
        pose: &WheelsetPose,
        phi0: f64,
        g: impl Fn(f64) -> Result<f64, GeometryError>,
    ) -> Result<f64, GeometryError> {
        let lever = 2.0 * self.placement.datum_offset();
        let (mut a, mut ga) = (phi0, g(phi0)?);
        if ga == 0.0 {
            return Ok(a);
        }
        let mut step = -ga / lever;
        let (mut b, mut gb) = (a + step, g(a + step)?);
        let mut tries = 0;
        while ga * gb > 0.0 {
            tries += 1;
            if tries > 40 {
                return Err(format!(
                    "contact search: no roll balances both wheels for lateral {} m",
                    pose.lateral
                ));
            }
            a = b;
            ga = gb;
            step *= 2.0;
            b = a + step;
            gb = g(b)?;
        }
        let mut bracket = Illinois::new((a, ga), (b, gb));
        let mut phi = b;
        for _ in 0..100 {
            if bracket.fb == 0.0 {
                return Ok(bracket.b);
            }
            phi = bracket.next();
            let gp = g(phi)?;
            if gp.abs() < 1e-14 || bracket.width() < 1e-15 {
                break;
            }
            bracket.update(phi, gp);
        }
        Ok(phi)
    }
}
