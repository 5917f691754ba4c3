//! [`RailWearMap`]: the accumulated wear depth of both rails on route sections x lateral cells.
//!
//! Grid. Along the route, sections of `section_length` (default 0.5 m) from `s_begin`;
//! the last section is cut at `s_end`. Across the head, cells of `lateral_step` (default
//! 0.2 mm) from `y_min`; the lateral range is extended up to a whole number of cells. Each cell
//! holds the cell average of the wear depth along the rail surface normal (m), the w_3j of
//! eq. (5) and the U_wk of eq. (1), accumulated over all passes ("after k passages the total
//! wear depth is the sum of each wear depth", after eq. 12).
//!
//! Lookups. In y: linear between cell centres (exact on a linear profile), constant in the
//! outer half cells, zero outside the map (no wear can be deposited there). In s: piecewise
//! constant, the section containing s ([`RailWearMap::depth_at`], what the geometry and the
//! gap of that section see), or linear between section centres
//! ([`RailWearMap::depth_at_smooth_s`], for the Hertz spring, so that U_wk has no jumps at
//! section ends that would excite the dynamics).
//!
//! Updates. A contact sample represents a length of rail (the coupled run: every 0.1 m, so
//! five per 0.5 m section); its strip depths times length / section length are the section
//! average it adds. Two ways in:
//! - pass-level (what the coupled run's wear loop uses): [`RailWearMap::stage`] each sample of a
//!   simulated pass into a pending layer that lookups do not see, then
//!   [`RailWearMap::commit_pass`] with `wear.scale` once the pass is over: the worn profile
//!   changes between passes, every wheel of a pass sees the same rails, and the result does
//!   not depend on the order of the wheels;
//! - immediate: [`RailWearMap::deposit_over`] / [`RailWearMap::deposit`] (a whole section).
//!
//! Step guard. An update (one immediate deposit, or one committed pass) that would
//! add more than `max_step_depth` anywhere is refused with [`WearError::StepTooLarge`], which
//! says into how many sub-steps to split it; the map (and the pending pass) is then unchanged:
//! commit at `scale / sub_steps` instead and run the following passes at that scale. The
//! default limit, 10 um, is about 1/7 of the Hertz approach at the paper's 56 kN wheel load
//! (82 um at 70 kN, the published Hertz case, scaled by (56/70)^(2/3): about 70 um); as
//! Hertz's p0 ~ approach^(1/2), one update changes the local pressure by at most about 7 %.
//! With the paper's wear magnitudes (Table 1: up to 7.8e-3 mm^3/mm per wheel over a band of
//! about 8 mm, i.e. about 1 um per wheel pass) this allows a `wear.scale` of a few real
//! passes per simulated pass; larger scales are split by the guard.
//! Smoothing: each deposit is convolved with a box of `smoothing_width` (default 0.8 mm, the
//! paper's element width): see [`super::remap`]. Smoothing each deposit (a linear operation)
//! rather than the accumulated profile keeps N passes at scale 2s equal to 2N passes at scale s.

use super::remap::{add_strips, LateralGrid, StripDepths};
use super::{
    check_finite, check_non_negative, check_positive, check_rail, invalid, WearError, RAILS,
};
use std::sync::{Mutex, MutexGuard};

/// Parameters of the map (SI).
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct WearMapParams {
    /// Start of the mapped route (m of route coordinate s).
    pub s_begin: f64,
    /// End of the mapped route (m), > s_begin.
    pub s_end: f64,
    /// Length of a route section (m), default 0.5.
    pub section_length: f64,
    /// Lower end of the lateral range on the rail profile's y (m), default -0.040.
    pub y_min: f64,
    /// Upper end of the lateral range (m), default +0.040.
    pub y_max: f64,
    /// Lateral cell width (m), default 0.2e-3.
    pub lateral_step: f64,
    /// Width of the conservative box smoothing applied to each deposit (m), default 0.8e-3
    /// (the contact element width); 0 for none.
    pub smoothing_width: f64,
    /// Largest depth one update may add anywhere (m), default 10e-6; infinity disables.
    pub max_step_depth: f64,
}

impl WearMapParams {
    /// Default grid over [s_begin, s_end].
    pub fn over(s_begin: f64, s_end: f64) -> Self {
        WearMapParams {
            s_begin,
            s_end,
            section_length: 0.5,
            y_min: -0.040,
            y_max: 0.040,
            lateral_step: 0.2e-3,
            smoothing_width: 0.8e-3,
            max_step_depth: 10e-6,
        }
    }

    /// Checks every field.
    pub fn validate(&self) -> Result<(), WearError> {
        check_axis(
            ("s_begin", self.s_begin),
            ("s_end", self.s_end),
            ("section_length", self.section_length),
        )?;
        check_axis(
            ("y_min", self.y_min),
            ("y_max", self.y_max),
            ("lateral_step", self.lateral_step),
        )?;
        check_non_negative("smoothing_width", self.smoothing_width)?;
        if self.max_step_depth.is_nan() || self.max_step_depth <= 0.0 {
            return Err(invalid("max_step_depth", self.max_step_depth, "> 0 (infinity disables)"));
        }
        let sections = self.count(self.s_end - self.s_begin, self.section_length);
        let lateral = self.count(self.y_max - self.y_min, self.lateral_step);
        let cells = sections as f64 * lateral as f64;
        if cells > 2e7 {
            return Err(invalid(
                format!("number of map cells per rail ({sections} sections x {lateral} lateral)"),
                cells,
                "at most 2e7 (use longer sections, a coarser lateral step or a shorter range)",
            ));
        }
        Ok(())
    }

    /// Number of steps of `step` covering `length`, ignoring a rounding excess of 1e-9 steps.
    fn count(&self, length: f64, step: f64) -> usize {
        ((length / step - 1e-9).ceil() as usize).max(1)
    }
}

/// Adds the row `inc` to section `section` of `layer` (rows of `inc.len()` cells).
fn add_row(layer: &mut [f64], section: usize, inc: &[f64]) {
    let n = inc.len();
    for (d, i) in layer[section * n..(section + 1) * n].iter_mut().zip(inc) {
        *d += i;
    }
}

/// Checks one axis of the grid: finite ends, end > begin, step finite and > 0.
fn check_axis(begin: (&str, f64), end: (&str, f64), step: (&str, f64)) -> Result<(), WearError> {
    check_finite(begin.0, begin.1)?;
    check_finite(end.0, end.1)?;
    if end.1 <= begin.1 {
        return Err(invalid(end.0, end.1, &format!("> {} = {}", begin.0, begin.1)));
    }
    check_positive(step.0, step.1)?;
    Ok(())
}

/// What one deposit or staged sample added (before `scale` for a staged sample).
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct DepositReport {
    /// Section index the deposit went to.
    pub section: usize,
    /// Worn area added to the section (m^2): integral over y of the added section-average
    /// depth, i.e. the wear volume per metre of the section (m^3/m).
    pub area: f64,
    /// Largest section-average depth added (m).
    pub max_increment: f64,
    /// Lateral position of the largest increment (m).
    pub y_of_max: f64,
}

/// What one committed pass added.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PassReport {
    /// Wear volume added to each rail over the whole map (m^3).
    pub volume: [f64; RAILS],
    /// Largest depth added anywhere (m), and where: rail, section, y (m).
    pub max_increment: f64,
    pub rail_of_max: usize,
    pub section_of_max: usize,
    pub y_of_max: f64,
}

/// The figures of one section of one rail (cumulative over all updates so far).
#[derive(Clone, Debug, Default, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SectionFigures {
    pub rail: usize,
    pub section: usize,
    /// Route interval of the section (m).
    pub s_start: f64,
    pub s_end: f64,
    /// Worn area (m^2) = cumulative wear volume per metre of rail (m^3/m).
    pub worn_area: f64,
    /// Largest depth (m) and where it is (m).
    pub max_depth: f64,
    pub y_of_max: f64,
    /// Real wheel passes the section's wear stands for: sum over updates of scale x the
    /// fraction of the section the samples covered (two wheels per rail per vehicle pass).
    pub wheel_passes: f64,
    /// Depth across the head (m) at `y` (m): the lateral cell centres.
    pub y: Vec<f64>,
    pub depth: Vec<f64>,
}

/// Per-rail layers of the map, each `sections x lateral` (or `sections`) long.
type Layers = [Vec<f64>; RAILS];

/// Accumulated wear depth of both rails. Plain data: clone or serialize it to snapshot (a
/// pending pass is part of the state); a deserialized map is checked (parameters, sizes,
/// values finite and >= 0) and refused with a message if inconsistent.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(try_from = "RailWearMapData", into = "RailWearMapData")]
pub struct RailWearMap {
    params: WearMapParams,
    sections: usize,
    lateral: usize,
    /// depth[rail][section * lateral + k] (m).
    depth: Layers,
    /// Staged section-average depth of the current simulated pass, before scale (m).
    pending: Layers,
    /// Staged covered fraction of each section in the current pass.
    pending_cover: Layers,
    /// Real wheel passes represented by each section's wear.
    wheel_passes: Layers,
    /// Number of updates applied (immediate deposits and committed passes).
    updates: u64,
    /// Per-row figures of the whole-map scans, kept between calls (derived data).
    rows: RowCache,
}

/// Per-row figures the whole-map scans need at every communication step (the staged volume
/// sums and the staged row maxima: a scan of every cell cost about 1 ms a step, 7 % of a
/// coupled pass), cached per (rail, section) and dropped when that row changes. Each entry is
/// computed by exactly the code the scan ran before, so the figures are bit-identical. Derived
/// data: not serialized (a deserialized map starts empty) and ignored by `PartialEq`. Behind a
/// mutex so that a map can be read from two threads (the coupling's contact worker).
#[derive(Debug, Default)]
struct RowCache(Mutex<RowCacheData>);

#[derive(Clone, Debug, Default)]
struct RowCacheData {
    /// (bits of the scale, sum of depth + scale x pending over the row).
    sums: [Vec<Option<(u64, f64)>>; RAILS],
    /// (largest pending depth of the row, its cell).
    pending_max: [Vec<Option<(f64, usize)>>; RAILS],
}

impl RowCache {
    fn new(sections: usize) -> Self {
        RowCache(Mutex::new(RowCacheData {
            sums: std::array::from_fn(|_| vec![None; sections]),
            pending_max: std::array::from_fn(|_| vec![None; sections]),
        }))
    }

    /// The cached rows (a panic elsewhere while they were held leaves them consistent: every
    /// entry is written whole).
    fn rows(&self) -> MutexGuard<'_, RowCacheData> {
        self.0.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// Row (rail, section) changed.
    fn drop_row(&mut self, rail: usize, section: usize) {
        let d = self.0.get_mut().unwrap_or_else(|e| e.into_inner());
        d.sums[rail][section] = None;
        d.pending_max[rail][section] = None;
    }

    fn drop_all(&mut self) {
        let d = self.0.get_mut().unwrap_or_else(|e| e.into_inner());
        d.sums.iter_mut().flatten().for_each(|c| *c = None);
        d.pending_max.iter_mut().flatten().for_each(|c| *c = None);
    }
}

impl Clone for RowCache {
    fn clone(&self) -> Self {
        RowCache(Mutex::new(self.rows().clone()))
    }
}

impl PartialEq for RowCache {
    /// Derived data: two maps are equal when their data are.
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

/// The serialized form of [`RailWearMap`], checked on the way in.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
struct RailWearMapData {
    params: WearMapParams,
    depth: Layers,
    pending: Layers,
    pending_cover: Layers,
    wheel_passes: Layers,
    updates: u64,
}

impl From<RailWearMap> for RailWearMapData {
    fn from(m: RailWearMap) -> Self {
        RailWearMapData {
            params: m.params,
            depth: m.depth,
            pending: m.pending,
            pending_cover: m.pending_cover,
            wheel_passes: m.wheel_passes,
            updates: m.updates,
        }
    }
}

/// Checks one serialized layer: its length and that every value is finite and >= 0.
fn check_layer(name: &str, layer: &Layers, len: usize) -> Result<(), WearError> {
    for (rail, v) in layer.iter().enumerate() {
        if v.len() != len {
            return Err(invalid(
                format!("serialized wear map: {name}[{rail}] length"),
                v.len() as f64,
                &len.to_string(),
            ));
        }
        for (n, &x) in v.iter().enumerate() {
            check_non_negative(format_args!("serialized wear map: {name}[{rail}][{n}]"), x)?;
        }
    }
    Ok(())
}

impl TryFrom<RailWearMapData> for RailWearMap {
    type Error = WearError;
    fn try_from(d: RailWearMapData) -> Result<Self, WearError> {
        let m = RailWearMap::new(d.params)?;
        let cells = m.sections * m.lateral;
        check_layer("depth", &d.depth, cells)?;
        check_layer("pending", &d.pending, cells)?;
        check_layer("pending_cover", &d.pending_cover, m.sections)?;
        check_layer("wheel_passes", &d.wheel_passes, m.sections)?;
        Ok(RailWearMap {
            depth: d.depth,
            pending: d.pending,
            pending_cover: d.pending_cover,
            wheel_passes: d.wheel_passes,
            updates: d.updates,
            ..m
        })
    }
}

impl RailWearMap {
    /// An unworn map.
    pub fn new(params: WearMapParams) -> Result<Self, WearError> {
        params.validate()?;
        let sections = params.count(params.s_end - params.s_begin, params.section_length);
        let lateral = params.count(params.y_max - params.y_min, params.lateral_step);
        let layer = |n: usize| [vec![0.0; n], vec![0.0; n]];
        Ok(RailWearMap {
            params,
            sections,
            lateral,
            depth: layer(sections * lateral),
            pending: layer(sections * lateral),
            pending_cover: layer(sections),
            wheel_passes: layer(sections),
            updates: 0,
            rows: RowCache::new(sections),
        })
    }

    pub fn params(&self) -> &WearMapParams {
        &self.params
    }
    pub fn section_count(&self) -> usize {
        self.sections
    }
    pub fn lateral_count(&self) -> usize {
        self.lateral
    }
    /// Number of updates applied so far (immediate deposits and committed passes).
    pub fn update_count(&self) -> u64 {
        self.updates
    }

    fn grid(&self) -> LateralGrid {
        LateralGrid { y0: self.params.y_min, dy: self.params.lateral_step, n: self.lateral }
    }

    /// Lateral cell centres (m): the y values of [`Self::depth_profile`].
    pub fn lateral_centres(&self) -> Vec<f64> {
        let g = self.grid();
        (0..self.lateral).map(|k| g.centre(k)).collect()
    }

    /// Index of the section containing `s`; s_end belongs to the last section.
    pub fn section_index(&self, s: f64) -> Result<usize, WearError> {
        let p = &self.params;
        if !(s >= p.s_begin && s <= p.s_end) {
            return Err(invalid(
                "route position s",
                s,
                &format!("within the wear map's {} .. {} m", p.s_begin, p.s_end),
            ));
        }
        Ok((((s - p.s_begin) / p.section_length).floor() as usize).min(self.sections - 1))
    }

    /// Route interval [start, end] of section `i` (the last one cut at s_end).
    pub fn section_bounds(&self, i: usize) -> Result<(f64, f64), WearError> {
        self.check_section(i)?;
        let p = &self.params;
        let start = p.s_begin + i as f64 * p.section_length;
        Ok((start, (start + p.section_length).min(p.s_end)))
    }

    fn section_length(&self, i: usize) -> Result<f64, WearError> {
        let (a, b) = self.section_bounds(i)?;
        Ok(b - a)
    }

    fn check_section(&self, i: usize) -> Result<usize, WearError> {
        if i < self.sections {
            Ok(i)
        } else {
            Err(invalid("section index", i as f64, &format!("0 .. {}", self.sections - 1)))
        }
    }

    fn row(&self, rail: usize, section: usize) -> &[f64] {
        &self.depth[rail][section * self.lateral..(section + 1) * self.lateral]
    }

    /// The depth across the head (m) of the section containing `s`, at [`Self::lateral_centres`].
    pub fn depth_profile(&self, rail: usize, s: f64) -> Result<&[f64], WearError> {
        let section = self.section_index(s)?;
        Ok(self.row(check_rail(rail)?, section))
    }

    /// The depth across the head (m) of section `section`.
    pub fn section_profile(&self, rail: usize, section: usize) -> Result<&[f64], WearError> {
        Ok(self.row(check_rail(rail)?, self.check_section(section)?))
    }

    /// Replaces the depth profile of one section (restoring a measured or saved state).
    pub fn set_section_profile(
        &mut self,
        rail: usize,
        section: usize,
        depth: &[f64],
    ) -> Result<(), WearError> {
        check_rail(rail)?;
        self.check_section(section)?;
        if depth.len() != self.lateral {
            return Err(invalid(
                "depth profile length",
                depth.len() as f64,
                &self.lateral.to_string(),
            ));
        }
        for (k, &d) in depth.iter().enumerate() {
            check_non_negative(format_args!("depth[{k}]"), d)?;
        }
        let n = self.lateral;
        self.depth[rail][section * n..(section + 1) * n].copy_from_slice(depth);
        self.rows.drop_row(rail, section);
        Ok(())
    }

    /// Depth in one row at y: linear between cell centres, constant in the outer half cells,
    /// zero outside the map.
    fn interpolate(&self, row: &[f64], y: f64) -> f64 {
        let g = self.grid();
        if y < g.y0 || y > g.y_end() {
            return 0.0;
        }
        let t = (y - g.y0) / g.dy - 0.5;
        if t <= 0.0 {
            return row[0];
        }
        let k = t.floor() as usize;
        if k + 1 >= row.len() {
            return row[row.len() - 1];
        }
        let f = t - k as f64;
        row[k] + f * (row[k + 1] - row[k])
    }

    /// Wear depth (m) at (s, y): the section containing s (piecewise constant in s), linear in
    /// y. For the gap's w_3j (eq. 5) and the section's worn profile. Staged wear is not seen.
    pub fn depth_at(&self, rail: usize, s: f64, y: f64) -> Result<f64, WearError> {
        check_finite("lateral position y", y)?;
        let row = self.depth_profile(rail, s)?;
        Ok(self.interpolate(row, y))
    }

    /// Wear depth (m) at (s, y), linear in s between section centres (constant before the
    /// first and after the last centre) and linear in y. For the Hertz spring's U_wk (eq. 1).
    pub fn depth_at_smooth_s(&self, rail: usize, s: f64, y: f64) -> Result<f64, WearError> {
        check_finite("lateral position y", y)?;
        let rail = check_rail(rail)?;
        self.section_index(s)?;
        let p = &self.params;
        let t = (s - p.s_begin) / p.section_length - 0.5;
        let i = (t.max(0.0).floor() as usize).min(self.sections - 1);
        let a = self.interpolate(self.row(rail, i), y);
        if t <= 0.0 || i + 1 >= self.sections {
            return Ok(a);
        }
        let b = self.interpolate(self.row(rail, i + 1), y);
        Ok(a + (t - i as f64) * (b - a))
    }

    /// Where a sample of `length` (m) of rail at `s` goes: its section and the fraction of the
    /// section it covers.
    fn sample_section(&self, rail: usize, s: f64, length: f64) -> Result<(usize, f64), WearError> {
        check_rail(rail)?;
        let section = self.section_index(s)?;
        let l = self.section_length(section)?;
        if !(length > 0.0 && length <= l * (1.0 + 1e-9)) {
            return Err(invalid(
                "sample length (m of rail a contact sample stands for)",
                length,
                &format!("> 0 and <= the section length {l} m"),
            ));
        }
        Ok((section, (length / l).min(1.0)))
    }

    /// The section-average depth increment (cell averages, m) of `strips` times `factor`.
    fn increment(&self, strips: &StripDepths, factor: f64) -> Result<Vec<f64>, WearError> {
        let mut inc = vec![0.0; self.lateral];
        add_strips(&self.grid(), strips, self.params.smoothing_width, factor, &mut inc)?;
        Ok(inc)
    }

    /// Largest value of `inc` and its cell index.
    fn max_of(inc: &[f64]) -> (f64, usize) {
        inc.iter()
            .enumerate()
            .fold((0.0, 0), |(m, km), (k, &v)| if v > m { (v, k) } else { (m, km) })
    }

    /// Number of equal sub-steps (>= 1) into which an update whose largest increment is
    /// `max_increment` must be split so that none adds more than `max_step_depth`: 1 when it
    /// is within the limit, else ceil(increment (1 + 1e-12) / limit), the margin keeping each
    /// sub-step inside the limit after rounding.
    pub fn sub_steps_for(&self, max_increment: f64) -> usize {
        if max_increment <= self.params.max_step_depth {
            return 1;
        }
        let ratio = max_increment * (1.0 + 1e-12) / self.params.max_step_depth;
        (ratio.ceil() as usize).max(1)
    }

    /// The guard: an error if `increment` at (rail, section, cell k) exceeds the limit.
    fn guard(
        &self,
        rail: usize,
        section: usize,
        k: usize,
        increment: f64,
    ) -> Result<(), WearError> {
        if increment > self.params.max_step_depth {
            return Err(WearError::StepTooLarge {
                rail,
                section,
                y: self.grid().centre(k),
                increment,
                limit: self.params.max_step_depth,
                sub_steps: self.sub_steps_for(increment),
            });
        }
        Ok(())
    }

    /// Number of sub-steps an immediate deposit of `strips` over the whole section at `scale`
    /// would need (see [`Self::sub_steps_for`]).
    pub fn sub_steps_needed(&self, strips: &StripDepths, scale: f64) -> Result<usize, WearError> {
        check_positive("wear scale (real passes per simulated pass)", scale)?;
        let (max, _) = Self::max_of(&self.increment(strips, scale)?);
        Ok(self.sub_steps_for(max))
    }

    /// Adds a wheel pass's wear depth profile `strips` (times `scale` real passes per simulated
    /// pass, the parameter `wear.scale`) over the whole section of `rail` containing `s`,
    /// conservatively remapped and smoothed: [`Self::deposit_over`] with the section's length.
    pub fn deposit(
        &mut self,
        rail: usize,
        s: f64,
        strips: &StripDepths,
        scale: f64,
    ) -> Result<DepositReport, WearError> {
        let l = self.section_length(self.section_index(s)?)?;
        self.deposit_over(rail, s, strips, scale, l)
    }

    /// Adds, at once, the wear of one contact sample standing for `length` m of rail at `s`:
    /// the section gains strips x scale x length / section length (section average). Refused
    /// (map unchanged) with [`WearError::StepTooLarge`] if that adds more than
    /// `max_step_depth` anywhere.
    pub fn deposit_over(
        &mut self,
        rail: usize,
        s: f64,
        strips: &StripDepths,
        scale: f64,
        length: f64,
    ) -> Result<DepositReport, WearError> {
        check_positive("wear scale (real passes per simulated pass)", scale)?;
        let (section, fraction) = self.sample_section(rail, s, length)?;
        let inc = self.increment(strips, scale * fraction)?;
        let (max, k) = Self::max_of(&inc);
        self.guard(rail, section, k, max)?;
        add_row(&mut self.depth[rail], section, &inc);
        self.rows.drop_row(rail, section);
        self.wheel_passes[rail][section] += scale * fraction;
        self.updates += 1;
        Ok(self.report(section, &inc))
    }

    /// Stages the wear of one contact sample of the current simulated pass, standing for
    /// `length` m of rail at `s` (per simulated pass: `scale` comes at [`Self::commit_pass`]).
    /// Lookups do not see it until the pass is committed.
    pub fn stage(
        &mut self,
        rail: usize,
        s: f64,
        strips: &StripDepths,
        length: f64,
    ) -> Result<DepositReport, WearError> {
        let (section, fraction) = self.sample_section(rail, s, length)?;
        let inc = self.increment(strips, fraction)?;
        add_row(&mut self.pending[rail], section, &inc);
        self.rows.drop_row(rail, section);
        self.pending_cover[rail][section] += fraction;
        Ok(self.report(section, &inc))
    }

    /// The report of an increment `inc` added to `section`.
    fn report(&self, section: usize, inc: &[f64]) -> DepositReport {
        let (max_increment, k) = Self::max_of(inc);
        DepositReport {
            section,
            area: inc.iter().sum::<f64>() * self.params.lateral_step,
            max_increment,
            y_of_max: self.grid().centre(k),
        }
    }

    /// Whether a pass is staged and not yet committed.
    pub fn has_pending(&self) -> bool {
        self.pending_cover.iter().any(|c| c.iter().any(|&x| x > 0.0))
    }

    /// Drops the staged pass.
    pub fn discard_pass(&mut self) {
        for layer in self.pending.iter_mut().chain(self.pending_cover.iter_mut()) {
            layer.iter_mut().for_each(|x| *x = 0.0);
        }
        self.rows.drop_all();
    }

    /// The (rail, section) pairs with a staged sample.
    fn staged_sections(&self) -> impl Iterator<Item = (usize, usize)> + '_ {
        (0..RAILS).flat_map(move |r| {
            (0..self.sections).filter(move |&i| self.pending_cover[r][i] > 0.0).map(move |i| (r, i))
        })
    }

    /// The largest staged depth times `scale` and where it is: (value, rail, section, cell).
    fn pending_max(&self, scale: f64) -> (f64, usize, usize, usize) {
        let mut best = (0.0, 0, 0, 0);
        let mut rows = self.rows.rows();
        for (rail, section) in self.staged_sections() {
            let cell = &mut rows.pending_max[rail][section];
            let (v, k) = *cell.get_or_insert_with(|| {
                let n = self.lateral;
                Self::max_of(&self.pending[rail][section * n..(section + 1) * n])
            });
            if v * scale > best.0 {
                best = (v * scale, rail, section, k);
            }
        }
        best
    }

    /// Number of sub-steps committing the staged pass at `scale` would need.
    pub fn pass_sub_steps_needed(&self, scale: f64) -> Result<usize, WearError> {
        check_positive("wear scale (real passes per simulated pass)", scale)?;
        Ok(self.sub_steps_for(self.pending_max(scale).0))
    }

    /// Applies the staged pass times `scale` (real passes per simulated pass, the parameter
    /// `wear.scale`) and clears it. Refused with [`WearError::StepTooLarge`] (map and staged
    /// pass unchanged) if it would add more than `max_step_depth` anywhere: commit again with
    /// `scale / sub_steps`.
    pub fn commit_pass(&mut self, scale: f64) -> Result<PassReport, WearError> {
        check_positive("wear scale (real passes per simulated pass)", scale)?;
        let (max, rail_of_max, section_of_max, k) = self.pending_max(scale);
        self.guard(rail_of_max, section_of_max, k, max)?;
        let staged: Vec<(usize, usize)> = self.staged_sections().collect();
        let mut volume = [0.0; RAILS];
        for (rail, section) in staged {
            let l = self.section_length(section)?;
            let n = self.lateral;
            let range = section * n..(section + 1) * n;
            let mut sum = 0.0;
            for (d, p) in
                self.depth[rail][range.clone()].iter_mut().zip(&mut self.pending[rail][range])
            {
                *d += scale * *p;
                sum += scale * *p;
                *p = 0.0;
            }
            volume[rail] += sum * self.params.lateral_step * l;
            self.wheel_passes[rail][section] += scale * self.pending_cover[rail][section];
            self.pending_cover[rail][section] = 0.0;
            self.rows.drop_row(rail, section);
        }
        self.updates += 1;
        Ok(PassReport {
            volume,
            max_increment: max,
            rail_of_max,
            section_of_max,
            y_of_max: self.grid().centre(k),
        })
    }

    /// Worn area of a section (m^2): integral of depth over y, which is also the cumulative wear
    /// volume per metre of rail there (m^3/m).
    pub fn worn_area(&self, rail: usize, section: usize) -> Result<f64, WearError> {
        Ok(self.section_profile(rail, section)?.iter().sum::<f64>() * self.params.lateral_step)
    }

    /// Largest depth of a section (m) and its lateral position (m).
    pub fn max_depth(&self, rail: usize, section: usize) -> Result<(f64, f64), WearError> {
        let (m, k) = Self::max_of(self.section_profile(rail, section)?);
        Ok((m, self.grid().centre(k)))
    }

    /// Cumulative wear volume of a rail over the whole map (m^3): sum of worn area x section
    /// length.
    pub fn total_volume(&self, rail: usize) -> Result<f64, WearError> {
        let rail = check_rail(rail)?;
        let mut v = 0.0;
        for i in 0..self.sections {
            v += self.worn_area(rail, i)? * self.section_length(i)?;
        }
        Ok(v)
    }

    /// Real wheel passes represented by a section's wear (see [`SectionFigures::wheel_passes`]).
    pub fn wheel_passes(&self, rail: usize, section: usize) -> Result<f64, WearError> {
        Ok(self.wheel_passes[check_rail(rail)?][self.check_section(section)?])
    }

    /// All figures of the section of `rail` containing `s` (e.g. the analysis section), with
    /// the depth across the head and its y values.
    pub fn section_figures(&self, rail: usize, s: f64) -> Result<SectionFigures, WearError> {
        self.section_figures_with_staged(rail, s, 0.0)
    }

    /// The committed depth of a section plus the staged pass times `scale` (m): what
    /// [`Self::commit_pass`] at `scale` would leave there (the same sums, bit for bit).
    fn row_with_staged(&self, rail: usize, section: usize, scale: f64) -> Vec<f64> {
        let n = self.lateral;
        let range = section * n..(section + 1) * n;
        if scale == 0.0 {
            return self.depth[rail][range].to_vec();
        }
        self.depth[rail][range.clone()]
            .iter()
            .zip(&self.pending[rail][range])
            .map(|(d, p)| d + scale * p)
            .collect()
    }

    /// [`Self::section_figures`] as they would be were the staged pass committed now at `scale`
    /// ("this pass so far": the figures a user stepping through a pass sees grow; `scale` 0:
    /// the committed map alone). Lookups of the gap and U_wk still see only committed wear.
    pub fn section_figures_with_staged(
        &self,
        rail: usize,
        s: f64,
        scale: f64,
    ) -> Result<SectionFigures, WearError> {
        let rail = check_rail(rail)?;
        check_non_negative(format_args!("wear scale of the staged pass"), scale)?;
        let section = self.section_index(s)?;
        let (s_start, s_end) = self.section_bounds(section)?;
        let depth = self.row_with_staged(rail, section, scale);
        let (max_depth, k) = Self::max_of(&depth);
        Ok(SectionFigures {
            rail,
            section,
            s_start,
            s_end,
            worn_area: depth.iter().sum::<f64>() * self.params.lateral_step,
            max_depth,
            y_of_max: self.grid().centre(k),
            wheel_passes: self.wheel_passes[rail][section]
                + scale * self.pending_cover[rail][section],
            y: self.lateral_centres(),
            depth,
        })
    }

    /// [`Self::total_volume`] with the staged pass added at `scale` (m^3).
    pub fn total_volume_with_staged(&self, rail: usize, scale: f64) -> Result<f64, WearError> {
        let rail = check_rail(rail)?;
        check_non_negative(format_args!("wear scale of the staged pass"), scale)?;
        let n = self.lateral;
        let mut v = 0.0;
        let mut rows = self.rows.rows();
        for i in 0..self.sections {
            let cell = &mut rows.sums[rail][i];
            let sum = match *cell {
                Some((bits, sum)) if bits == scale.to_bits() => sum,
                _ => {
                    let range = i * n..(i + 1) * n;
                    let d = &self.depth[rail][range.clone()];
                    // The same sums as after the commit (`row_with_staged`), without a row copy.
                    let sum: f64 = if scale == 0.0 || self.pending_cover[rail][i] == 0.0 {
                        d.iter().sum()
                    } else {
                        d.iter().zip(&self.pending[rail][range]).map(|(d, p)| d + scale * p).sum()
                    };
                    *cell = Some((scale.to_bits(), sum));
                    sum
                }
            };
            v += sum * self.params.lateral_step * self.section_length(i)?;
        }
        Ok(v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn map() -> RailWearMap {
        RailWearMap::new(WearMapParams::over(100.0, 110.0)).unwrap()
    }

    /// A realistic pass: 21 strips of 0.8 mm with a parabolic depth profile of peak `peak`.
    fn pass(offset: f64, peak: f64) -> StripDepths {
        let y: Vec<f64> = (0..21).map(|j| offset + (j as f64 - 10.0) * 0.8e-3).collect();
        let depth = (0..21)
            .map(|j| {
                let u = (j as f64 - 10.0) / 8.0;
                if u.abs() < 1.0 {
                    peak * (1.0 - u * u)
                } else {
                    0.0
                }
            })
            .collect();
        StripDepths { y, depth, width: 0.8e-3 }
    }

    /// Grid sizes: 20 sections of 0.5 m over 10 m, 400 cells of 0.2 mm over 80 mm; s_end in the
    /// last section; a range that is not a whole number of sections ends with a short one.
    #[test]
    fn grid_sizes_and_sections() {
        let m = map();
        assert_eq!((m.section_count(), m.lateral_count()), (20, 400));
        assert_eq!(m.section_index(110.0).unwrap(), 19);
        assert_eq!(m.section_index(100.49).unwrap(), 0);
        assert_eq!(m.section_index(100.5).unwrap(), 1);
        let m = RailWearMap::new(WearMapParams::over(0.0, 1.2)).unwrap();
        assert_eq!(m.section_count(), 3);
        let (a, b) = m.section_bounds(2).unwrap();
        assert!((a - 1.0).abs() < 1e-15 && (b - 1.2).abs() < 1e-15);
    }

    /// Scaling: N passes at scale 2s equal 2N passes at scale s. For the map alone
    /// (deposits are linear) this holds to rounding: relative 1e-12 of the largest depth.
    #[test]
    fn n_passes_at_double_scale_equal_2n_passes() {
        let (mut a, mut b) = (map(), map());
        let strips = [pass(0.0, 0.3e-6), pass(1.37e-3, 0.2e-6), pass(-2.9e-3, 0.1e-6)];
        let s = 1.5;
        for n in 0..30 {
            let st = &strips[n % 3];
            a.deposit(0, 104.1, st, 2.0 * s).unwrap();
            b.deposit(0, 104.1, st, s).unwrap();
            b.deposit(0, 104.1, st, s).unwrap();
        }
        let (pa, pb) = (a.section_profile(0, 8).unwrap(), b.section_profile(0, 8).unwrap());
        let max = pa.iter().cloned().fold(0.0, f64::max);
        assert!(max > 0.0);
        for (x, y) in pa.iter().zip(pb) {
            assert!((x - y).abs() <= 1e-12 * max, "{x:e} vs {y:e}");
        }
        let (fa, fb) = (a.section_figures(0, 104.1).unwrap(), b.section_figures(0, 104.1).unwrap());
        assert!((fa.worn_area - fb.worn_area).abs() <= 1e-12 * fa.worn_area);
        assert_eq!((fa.wheel_passes, fb.wheel_passes), (90.0, 90.0));
        assert_eq!((a.update_count(), b.update_count()), (30, 60));
        assert_eq!(fa.y.len(), fa.depth.len());
    }

    /// Stages one simulated pass: five samples of 0.1 m in each of sections 2..5 of both rails.
    fn stage_pass(m: &mut RailWearMap, n: usize) {
        for i in 0..20 {
            let s = 101.05 + 0.1 * i as f64;
            let st = pass(0.3e-3 * ((i + n) % 7) as f64, 0.2e-6 * (1 + i % 3) as f64);
            m.stage(i % 2, s, &st, 0.1).unwrap();
        }
    }

    /// Pass-level scaling: N committed passes at scale 2s equal 2N at scale s (relative 1e-12
    /// of the largest depth), staged wear is invisible until committed, and the wheel passes
    /// count the covered fraction (5 samples of 0.1 m = one wheel pass of a 0.5 m section).
    #[test]
    fn committed_passes_scale_and_stay_invisible_until_commit() {
        let (mut a, mut b) = (map(), map());
        for n in 0..6 {
            stage_pass(&mut a, n);
            a.commit_pass(4.0).unwrap();
            for _ in 0..2 {
                stage_pass(&mut b, n);
                b.commit_pass(2.0).unwrap();
            }
        }
        assert!(!a.has_pending());
        let max = (0..2).flat_map(|r| a.depth[r].iter()).cloned().fold(0.0, f64::max);
        assert!(max > 1e-7);
        for rail in 0..2 {
            for (x, y) in a.depth[rail].iter().zip(&b.depth[rail]) {
                assert!((x - y).abs() <= 1e-12 * max, "{x:e} vs {y:e}");
            }
        }
        // samples at s = 101.05 + 0.1 i: rail 0 gets the even i, 10 samples in sections 2..5,
        // i.e. 0.2 m of each 0.5 m section per pass (fraction 0.4 or 0.6 as they fall)
        let total: f64 = (0..20).map(|sec| a.wheel_passes(0, sec).unwrap()).sum();
        assert!((total - 6.0 * 4.0 * 10.0 * 0.1 / 0.5).abs() < 1e-12, "{total}");
        // staged but not committed: lookups unchanged, discard drops it
        let before = a.clone();
        stage_pass(&mut a, 0);
        assert!(a.has_pending());
        assert_eq!(a.depth_profile(1, 101.3).unwrap(), before.depth_profile(1, 101.3).unwrap());
        a.discard_pass();
        assert!(a == before, "discard_pass did not restore the state");
    }

    /// The pass-level guard: a committed pass above the limit is refused, the staged pass is
    /// kept, and committing at scale / sub_steps goes through.
    #[test]
    fn pass_guard_keeps_staged_pass() {
        let mut m = map();
        stage_pass(&mut m, 3);
        let (max, ..) = m.pending_max(1.0);
        let scale = 2.7 * m.params().max_step_depth / max;
        let n = m.pass_sub_steps_needed(scale).unwrap();
        assert_eq!(n, 3);
        let before = m.clone();
        match m.commit_pass(scale) {
            Err(WearError::StepTooLarge { sub_steps, .. }) => assert_eq!(sub_steps, 3),
            other => panic!("guard did not trigger: {other:?}"),
        }
        assert!(m == before && m.has_pending());
        let r = m.commit_pass(scale / n as f64).unwrap();
        assert!(r.max_increment <= m.params().max_step_depth);
        assert!(!m.has_pending());
    }

    /// Sample lengths must be > 0 and not longer than the section.
    #[test]
    fn bad_sample_lengths_are_errors() {
        let mut m = map();
        let st = pass(0.0, 1e-7);
        for l in [0.0, -0.1, 0.6, f64::NAN] {
            assert!(m.stage(0, 101.0, &st, l).is_err(), "{l}");
            assert!(m.deposit_over(0, 101.0, &st, 1.0, l).is_err(), "{l}");
        }
        assert!(m.stage(0, 111.0, &st, 0.1).is_err());
        assert!(m.commit_pass(0.0).is_err());
        assert!(!m.has_pending());
    }

    /// Lookups interpolate linearly in y: exact (to 1e-15 relative) on a linear depth profile
    /// between the first and last cell centres; zero outside the map; piecewise constant in s
    /// for depth_at, linear between section centres for depth_at_smooth_s.
    #[test]
    fn lookups_are_linear() {
        let mut m = map();
        let (alpha, beta) = (5e-6, 1e-4);
        let yc = m.lateral_centres();
        let lin: Vec<f64> = yc.iter().map(|y| alpha + beta * y).collect();
        m.set_section_profile(1, 3, &lin).unwrap();
        m.set_section_profile(1, 4, &vec![2e-6; yc.len()]).unwrap();
        let s3 = 101.6; // in section 3 = [101.5, 102.0)
        for k in 0..2000 {
            let y = yc[0] + (yc[399] - yc[0]) * k as f64 / 1999.0;
            let d = m.depth_at(1, s3, y).unwrap();
            assert!((d - (alpha + beta * y)).abs() <= 1e-15 * alpha * 2.0, "y {y}: {d:e}");
        }
        assert_eq!(m.depth_at(1, s3, 0.05).unwrap(), 0.0);
        assert_eq!(m.depth_at(1, s3, -0.0401).unwrap(), 0.0);
        assert_eq!(m.depth_at(0, s3, 0.0).unwrap(), 0.0);
        // piecewise constant in s: same value anywhere in the section
        assert_eq!(m.depth_at(1, 101.5, 0.001).unwrap(), m.depth_at(1, 101.99, 0.001).unwrap());
        // smooth in s: the centre of section 3 (101.75) gives section 3, of 4 (102.25) section 4,
        // half way the mean
        let at = |s: f64| m.depth_at_smooth_s(1, s, 0.001).unwrap();
        let (d3, d4) = (alpha + beta * 0.001, 2e-6);
        assert!((at(101.75) - d3).abs() < 1e-18);
        assert!((at(102.25) - d4).abs() < 1e-18);
        assert!((at(102.0) - 0.5 * (d3 + d4)).abs() < 1e-18);
        assert!((at(101.8) - (d3 + 0.1 * (d4 - d3))).abs() < 1e-17);
        assert_eq!(at(100.1), 0.0);
        assert_eq!(at(110.0), 0.0);
    }

    /// The guard triggers exactly above the limit: a limit equal to the largest increment
    /// accepts the deposit, the next smaller double refuses it (map unchanged), with a sub-step
    /// count that lets the split deposits through; the split deposits add the same wear
    /// (relative 1e-12).
    #[test]
    fn guard_triggers_exactly_above_limit() {
        let strips = pass(0.7e-3, 0.9e-6);
        let free = RailWearMap::new(WearMapParams {
            max_step_depth: f64::INFINITY,
            ..WearMapParams::over(0.0, 5.0)
        })
        .unwrap();
        let mut probe = free.clone();
        let max = probe.deposit(1, 2.0, &strips, 7.0).unwrap().max_increment;
        let at_limit = WearMapParams { max_step_depth: max, ..free.params().clone() };
        let mut m = RailWearMap::new(at_limit.clone()).unwrap();
        assert!(m.deposit(1, 2.0, &strips, 7.0).is_ok());
        assert_eq!(m.sub_steps_needed(&strips, 7.0).unwrap(), 1);
        let below = f64::from_bits(max.to_bits() - 1);
        let mut m = RailWearMap::new(WearMapParams { max_step_depth: below, ..at_limit }).unwrap();
        let before = m.clone();
        match m.deposit(1, 2.0, &strips, 7.0) {
            Err(WearError::StepTooLarge { sub_steps, increment, .. }) => {
                assert_eq!(sub_steps, 2);
                assert_eq!(increment, max);
            }
            other => panic!("guard did not trigger: {other:?}"),
        }
        assert!(m == before, "a refused deposit changed the map");
        // a 3.5x too large update needs 4 sub-steps, which all pass
        let mut m =
            RailWearMap::new(WearMapParams { max_step_depth: max / 3.5, ..free.params().clone() })
                .unwrap();
        let n = m.sub_steps_needed(&strips, 7.0).unwrap();
        assert_eq!(n, 4);
        for _ in 0..n {
            m.deposit(1, 2.0, &strips, 7.0 / n as f64).unwrap();
        }
        let (a, b) = (m.worn_area(1, 4).unwrap(), probe.worn_area(1, 4).unwrap());
        assert!((a - b).abs() < 1e-12 * b);
    }

    /// Smoothing preserves the worn area exactly (relative 1e-12) and lowers the maximum depth.
    #[test]
    fn smoothing_preserves_area_and_lowers_maximum() {
        let raw = WearMapParams { smoothing_width: 0.0, ..WearMapParams::over(0.0, 5.0) };
        let (mut a, mut b) = (RailWearMap::new(raw.clone()).unwrap(), map_with(raw, 0.8e-3));
        // a spiky pass: one strip much deeper than its neighbours
        let mut strips = pass(0.31e-3, 0.5e-6);
        strips.depth[12] = 3e-6;
        a.deposit(0, 1.0, &strips, 1.0).unwrap();
        b.deposit(0, 1.0, &strips, 1.0).unwrap();
        let (area_a, area_b) = (a.worn_area(0, 2).unwrap(), b.worn_area(0, 2).unwrap());
        assert!((area_a - strips.area()).abs() < 1e-12 * area_a);
        assert!((area_b - area_a).abs() < 1e-12 * area_a);
        let (max_a, max_b) = (a.max_depth(0, 2).unwrap().0, b.max_depth(0, 2).unwrap().0);
        assert!(max_b < max_a, "{max_b:e} !< {max_a:e}");
        assert!((max_a - 3e-6).abs() < 1e-18);
    }

    /// A snapshot through JSON restores the map exactly; a corrupted one (wrong size, negative
    /// or NaN depth, bad parameter) is refused with an error instead of a later panic.
    #[test]
    fn serialization_round_trip_and_checks() {
        let mut m = map();
        m.deposit(1, 103.3, &pass(0.002, 0.4e-6), 3.0).unwrap();
        let text = serde_json::to_string(&m).unwrap();
        let back: RailWearMap = serde_json::from_str(&text).unwrap();
        assert!(back == m, "JSON round trip changed the map");
        let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
        v["depth"][1][5] = serde_json::json!(-1.0);
        assert!(serde_json::from_value::<RailWearMap>(v.clone()).is_err());
        v["depth"][1][5] = serde_json::json!(0.0);
        assert!(serde_json::from_value::<RailWearMap>(v.clone()).is_ok());
        v["depth"][0].as_array_mut().unwrap().pop();
        let e = serde_json::from_value::<RailWearMap>(v.clone()).unwrap_err().to_string();
        assert!(e.contains("depth[0] length"), "{e}");
        let mut v: serde_json::Value = serde_json::from_str(&text).unwrap();
        v["params"]["lateral_step"] = serde_json::json!(0.0);
        assert!(serde_json::from_value::<RailWearMap>(v).is_err());
    }

    fn map_with(p: WearMapParams, w: f64) -> RailWearMap {
        RailWearMap::new(WearMapParams { smoothing_width: w, ..p }).unwrap()
    }

    /// Bad parameters and inputs give errors, not panics.
    #[test]
    fn bad_parameters_are_errors() {
        let p = WearMapParams::over(0.0, 10.0);
        let bad = [
            WearMapParams { section_length: 0.0, ..p.clone() },
            WearMapParams { section_length: -0.5, ..p.clone() },
            WearMapParams { lateral_step: 0.0, ..p.clone() },
            WearMapParams { lateral_step: f64::NAN, ..p.clone() },
            WearMapParams { s_end: 0.0, ..p.clone() },
            WearMapParams { s_begin: f64::NAN, ..p.clone() },
            WearMapParams { y_max: -0.05, ..p.clone() },
            WearMapParams { smoothing_width: -1e-3, ..p.clone() },
            WearMapParams { max_step_depth: 0.0, ..p.clone() },
            WearMapParams { max_step_depth: f64::NAN, ..p.clone() },
            WearMapParams { lateral_step: 1e-12, ..p.clone() },
        ];
        for b in bad {
            assert!(RailWearMap::new(b.clone()).is_err(), "{b:?}");
        }
        let mut m = RailWearMap::new(p).unwrap();
        let st = pass(0.0, 1e-7);
        let e = m.deposit(0, 10.5, &st, 1.0).unwrap_err().to_string();
        assert!(e.contains("route position s") && e.contains("10.5"), "{e}");
        assert!(m.deposit(0, f64::NAN, &st, 1.0).is_err());
        assert!(m.deposit(2, 1.0, &st, 1.0).is_err());
        assert!(m.deposit(0, 1.0, &st, 0.0).is_err());
        assert!(m.deposit(0, 1.0, &st, f64::NAN).is_err());
        assert!(m.deposit(0, 1.0, &pass(0.035, 1e-7), 1.0).is_err());
        assert!(m.depth_at(0, -1.0, 0.0).is_err());
        assert!(m.depth_at(0, 1.0, f64::NAN).is_err());
        assert!(m.depth_at_smooth_s(0, 11.0, 0.0).is_err());
        assert!(m.section_profile(0, 20).is_err());
        assert!(m.set_section_profile(0, 0, &[0.0; 3]).is_err());
        assert!(m.set_section_profile(0, 0, &vec![-1.0; 400]).is_err());
        assert_eq!(m.total_volume(0).unwrap(), 0.0);
    }

    /// "This pass so far": the figures with the staged pass at scale s are, bit for bit, those
    /// the map shows after `commit_pass(s)` (same sums in the same order), on both rails and
    /// over the whole map; at scale 0 they are the committed figures; while staging they grow
    /// with every sample (the worn area strictly, as each sample adds positive depth).
    #[test]
    fn staged_figures_are_what_the_commit_gives() {
        let mut m = map();
        stage_pass(&mut m, 10);
        m.commit_pass(2.0).unwrap();
        // Ten samples of 0.05 m in the section [104, 104.5) on alternating rails.
        let mut last = [0.0; 2];
        let st = pass(0.0, 1e-7);
        for i in 0..10 {
            m.stage(i % 2, 104.025 + 0.05 * i as f64, &st, 0.05).unwrap();
            let a = m.section_figures_with_staged(i % 2, 104.2, 3.0).unwrap().worn_area;
            assert!(
                a > last[i % 2],
                "sample {i}: staged worn area {a} did not grow from {}",
                last[i % 2]
            );
            last[i % 2] = a;
        }
        let staged: Vec<_> =
            (0..2).map(|r| m.section_figures_with_staged(r, 104.2, 3.0).unwrap()).collect();
        let volumes: Vec<f64> =
            (0..2).map(|r| m.total_volume_with_staged(r, 3.0).unwrap()).collect();
        let before: Vec<_> = (0..2).map(|r| m.section_figures(r, 104.2).unwrap()).collect();
        assert_eq!(before[0], m.section_figures_with_staged(0, 104.2, 0.0).unwrap());
        assert!(before[0].worn_area < staged[0].worn_area);
        m.commit_pass(3.0).unwrap();
        for r in 0..2 {
            assert_eq!(m.section_figures(r, 104.2).unwrap(), staged[r], "rail {r}");
            assert_eq!(m.total_volume(r).unwrap(), volumes[r], "rail {r}");
        }
        assert!(m.section_figures_with_staged(0, 104.2, -1.0).is_err());
    }

    /// The row cache changes no figure: after each staging, commit, discard and profile
    /// replacement, the staged volume at two scales and the step guard's sub-step count of a
    /// map asked before (its cache filled) equal, bit for bit, those of a fresh copy (the
    /// serialized form read back, which starts with an empty cache).
    #[test]
    fn row_cache_gives_the_figures_of_a_fresh_scan() {
        let mut m = map();
        let fresh =
            |m: &RailWearMap| RailWearMap::try_from(RailWearMapData::from(m.clone())).unwrap();
        let check = |m: &RailWearMap, what: &str| {
            for _ in 0..2 {
                let f = fresh(m);
                for scale in [0.0, 3.0, 7.5] {
                    for r in 0..2 {
                        let (a, b) = (
                            m.total_volume_with_staged(r, scale).unwrap(),
                            f.total_volume_with_staged(r, scale).unwrap(),
                        );
                        assert_eq!(
                            a.to_bits(),
                            b.to_bits(),
                            "{what}: rail {r}, scale {scale}: {a} vs {b}"
                        );
                    }
                    if scale > 0.0 {
                        assert_eq!(
                            m.pass_sub_steps_needed(scale).unwrap(),
                            f.pass_sub_steps_needed(scale).unwrap(),
                            "{what}"
                        );
                        assert_eq!(m.pending_max(scale), f.pending_max(scale), "{what}");
                    }
                }
            }
        };
        check(&m, "empty");
        stage_pass(&mut m, 3);
        check(&m, "staged");
        m.stage(1, 101.07, &pass(0.2e-3, 0.9e-6), 0.1).unwrap();
        check(&m, "staged again in a cached row");
        m.commit_pass(2.0).unwrap();
        check(&m, "committed");
        stage_pass(&mut m, 5);
        check(&m, "second pass staged");
        m.discard_pass();
        check(&m, "discarded");
        m.deposit(0, 101.3, &pass(0.0, 0.5e-6), 4.0).unwrap();
        check(&m, "deposited");
        let row = vec![1e-6; m.section_profile(1, 2).unwrap().len()];
        m.set_section_profile(1, 2, &row).unwrap();
        check(&m, "profile replaced");
        assert!(m.total_volume_with_staged(1, 0.0).unwrap() > 0.0);
    }
}
