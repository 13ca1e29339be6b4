//! The incremental sweep over torsion (the paper's "upper part" then "lower part").

use super::eval::Evaluator;
use super::joints::joint_ranges;
use super::scan::ScanTable;
use super::slice::{reproject, RayMemo, Warm};
use super::{Slice, StopReason, Workspace, WorkspaceOptions};
use crate::design::Design;
use crate::error::{finite, VertebraError};
use crate::limits::Limits;
use crate::math;
use jobs::four_lanes;
#[cfg(test)]
pub(crate) use jobs::BASELINE;

mod jobs;

/// A slice to trace: its torsion, centre and warm start.
type Job<'a> = (f64, [f64; 2], Option<Warm<'a>>);

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Phase {
    Up,
    Down,
    Done,
}

/// How far a [`WorkspaceBuilder`] has got.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub struct Progress {
    /// Slices computed so far.
    pub slices: usize,
    /// The most slices there can be (2·⌊max_torsion/step⌋ + 1).
    pub max_slices: usize,
    /// The torsion of the last slice computed (null before the first).
    #[cfg_attr(feature = "ts", tsify(type = "number | null"))]
    pub torsion: Option<f64>,
    /// True when the sweep is over.
    pub done: bool,
}

/// The paper's workspace algorithm one slice at a time: torsion 0, step, 2·step, … until the
/// centre is invalid or the torsion limit, then −step, −2·step, … from slice 0's centroid.
///
/// ```
/// use vertebra::{workspace::{WorkspaceBuilder, WorkspaceOptions}, Design, Limits};
/// let o = WorkspaceOptions { rays: 36, ..Default::default() };
/// let mut b = WorkspaceBuilder::new(&Design::default(), &Limits::default(), &o).unwrap();
/// let first = b.next_slice().unwrap();
/// assert_eq!(first.torsion, 0.0);
/// assert!(first.star_shaped && first.area > 0.0);
/// assert_eq!(b.progress().slices, 1);
/// let w = b.finish(); // the rest
/// assert!(w.slices.len() > 10 && w.slices.windows(2).all(|p| p[0].torsion < p[1].torsion));
/// ```
#[derive(Clone, Debug)]
pub struct WorkspaceBuilder {
    design: Design,
    evaluator: Evaluator,
    options: WorkspaceOptions,
    dirs: Vec<[f64; 2]>,
    up: Vec<Slice>,
    down: Vec<Slice>,
    phase: Phase,
    /// The rays' memos of each slice of `up` and `down`.
    up_memos: Vec<Vec<RayMemo>>,
    down_memos: Vec<Vec<RayMemo>>,
    stop_up: StopReason,
    stop_down: StopReason,
    /// Whether the down sweep has ended (`stop_down` says why).
    down_over: bool,
    /// How many slices of `down` [`WorkspaceBuilder::next_slice`] has returned (the others
    /// were traced with the up sweep's, ahead).
    down_shown: usize,
    /// The star-shape scan's samples of every ray (built once the budget is checked).
    scan_table: ScanTable,
}

impl WorkspaceBuilder {
    /// Validates `limits` (errors name `limits.<field>`) and `options` (errors name the
    /// option's field), checks the work budget ([`WorkspaceOptions::check_budget`]) and
    /// prepares the sweep; nothing is computed yet.
    ///
    /// ```
    /// use vertebra::{workspace::{WorkspaceBuilder, WorkspaceOptions}, Design, Limits};
    /// let o = WorkspaceOptions { rays: 0, ..Default::default() };
    /// let e = WorkspaceBuilder::new(&Design::default(), &Limits::default(), &o).unwrap_err();
    /// assert_eq!(e.field(), "rays");
    /// ```
    pub fn new(
        design: &Design,
        limits: &Limits,
        options: &WorkspaceOptions,
    ) -> Result<Self, VertebraError> {
        let b = Self::prepare(design, limits, options)?;
        b.options.check_budget()?;
        Ok(b.with_scan_table())
    }

    /// [`WorkspaceBuilder::new`] without the budget check (a caller checks its own).
    fn prepare(
        design: &Design,
        limits: &Limits,
        options: &WorkspaceOptions,
    ) -> Result<Self, VertebraError> {
        let limits = limits.validate().map_err(|e| e.within("limits"))?;
        let options = options.validate()?;
        Ok(WorkspaceBuilder {
            design: *design,
            evaluator: Evaluator::new(design, &limits, 0.0),
            dirs: (0..options.rays)
                .map(|k| options.ray_direction(k))
                .collect(),
            options,
            up: Vec::new(),
            down: Vec::new(),
            phase: Phase::Up,
            up_memos: Vec::new(),
            down_memos: Vec::new(),
            stop_up: StopReason::TorsionLimit,
            stop_down: StopReason::TorsionLimit,
            down_over: false,
            down_shown: 0,
            scan_table: ScanTable::default(),
        })
    }

    /// Builds the scan's table (its size grows with the rays: after the budget check).
    fn with_scan_table(mut self) -> Self {
        let o = &self.options;
        if o.star_scan_step > 0.0 {
            // No ray is longer than the diameter of the disc tilt ≤ π.
            let spacing = 2.0 * std::f64::consts::PI / o.rays as f64;
            self.scan_table = ScanTable::new(
                o.star_scan_step,
                spacing,
                2.0 * std::f64::consts::PI,
                o.rays,
            );
        }
        self
    }

    /// How far the sweep has got.
    pub fn progress(&self) -> Progress {
        let per_side =
            (self.options.max_torsion / self.options.torsion_step + 1e-9).floor() as usize;
        let last = match self.phase {
            Phase::Up => self.up.last(),
            _ => self.down[..self.down_shown].last().or(self.up.last()),
        };
        Progress {
            slices: self.up.len() + self.down_shown,
            max_slices: 2 * per_side + 1,
            torsion: last.map(|s| s.torsion),
            done: self.phase == Phase::Done,
        }
    }

    /// Computes the next slice (up from 0, then down), or returns None when the sweep is over.
    /// Natively, on a CPU with AVX, each up slice from the fourth on is traced together with
    /// the next down slice (which reads nothing more of the up sweep), their rays' first
    /// trials checked four at once; the down slices are held and returned in order once the
    /// up sweep is over: the same slices, bit for bit, as one at a time.
    pub fn next_slice(&mut self) -> Option<&Slice> {
        loop {
            match self.phase {
                Phase::Done => return None,
                Phase::Up => {
                    let Some(up) = self.up_job() else {
                        self.stop_up = StopReason::TorsionLimit;
                        self.phase = Phase::Down;
                        continue;
                    };
                    let ahead = self.up.len() >= 3 && !self.down_over && four_lanes();
                    let down = if ahead { Some(self.down_job()) } else { None };
                    let (traced, down) = match down {
                        Some(Ok(down)) => {
                            let [u, d] = self.trace_two([up, down]);
                            (u, Some(Ok(d)))
                        }
                        Some(Err(stop)) => (self.trace(up), Some(Err(stop))),
                        None => (self.trace(up), None),
                    };
                    match down {
                        Some(Ok(Some(d))) => self.push_down(d),
                        Some(Ok(None)) => self.end_down(StopReason::CenterInvalid),
                        Some(Err(stop)) => self.end_down(stop),
                        None => {}
                    }
                    match traced {
                        Some((s, mut memos)) => {
                            if self.up.is_empty() {
                                reproject(&mut memos, &self.dirs, s.centroid);
                            }
                            self.up_memos.push(memos);
                            self.up.push(s);
                            return self.up.last();
                        }
                        None => {
                            self.stop_up = StopReason::CenterInvalid;
                            self.phase = Phase::Down;
                        }
                    }
                }
                Phase::Down => {
                    if self.down_shown < self.down.len() {
                        self.down_shown += 1;
                        return self.down.get(self.down_shown - 1);
                    }
                    if self.down_over {
                        self.phase = Phase::Done;
                        continue;
                    }
                    let traced = self.down_job().map(|job| self.trace(job));
                    match traced {
                        Ok(Some(d)) => self.push_down(d),
                        Ok(None) => self.end_down(StopReason::CenterInvalid),
                        Err(stop) => self.end_down(stop),
                    }
                }
            }
        }
    }

    /// Runs the sweep to the end and assembles the workspace.
    pub fn finish(mut self) -> Workspace {
        while self.next_slice().is_some() {}
        let mut slices = std::mem::take(&mut self.down);
        slices.reverse();
        slices.append(&mut self.up);
        let torsion_range = slices
            .first()
            .zip(slices.last())
            .map(|(a, b)| [a.torsion, b.torsion]);
        let home = self.design.home_theta();
        let from_home = joint_ranges(&slices, home);
        Workspace {
            star_shaped: slices.iter().all(|s| s.star_shaped),
            torsion_range,
            joint_ranges: from_home
                .map(|r| [0, 1, 2].map(|i| [r[i][0] + home[i], r[i][1] + home[i]])),
            joint_ranges_from_home: from_home,
            slices,
            stop_up: self.stop_up,
            stop_down: self.stop_down,
            home_joints: home,
            options: self.options,
        }
    }
}

/// The whole workspace (the paper's algorithm, docs/design.md "Workspace"): see
/// [`WorkspaceBuilder`].
///
/// ```
/// use vertebra::{workspace::{compute_workspace, WorkspaceOptions}, Design, Limits};
/// let o = WorkspaceOptions { rays: 60, ..Default::default() };
/// let w = compute_workspace(&Design::default(), &Limits::default(), &o).unwrap();
/// let r = w.joint_ranges_from_home.unwrap();
/// assert!(r.iter().all(|[lo, hi]| *lo < 0.0 && *hi > 0.0)); // home inside
/// ```
pub fn compute_workspace(
    design: &Design,
    limits: &Limits,
    options: &WorkspaceOptions,
) -> Result<Workspace, VertebraError> {
    Ok(WorkspaceBuilder::new(design, limits, options)?.finish())
}

/// One slice at `torsion` traced from `center` (polar plane), cold (no warm start): what a
/// page recomputes while a torsion slider moves. None when the centre is not a valid pose.
/// Errors name `torsion`, `center[i]`, `limits.<field>` or the option's field.
///
/// ```
/// use vertebra::{workspace::{compute_slice, WorkspaceOptions}, Design, Limits};
/// let d = Design::default();
/// let s = compute_slice(&d, &Limits::default(), 0.1, [0.0, 0.0], &WorkspaceOptions::default()).unwrap().unwrap();
/// assert_eq!(s.boundary.len(), 360);
/// assert!(s.boundary.iter().all(|p| p.tilt > 0.0));
/// let far = compute_slice(&d, &Limits::default(), 0.0, [2.0, 0.0], &WorkspaceOptions::default()).unwrap();
/// assert!(far.is_none());
/// ```
pub fn compute_slice(
    design: &Design,
    limits: &Limits,
    torsion: f64,
    center: [f64; 2],
    options: &WorkspaceOptions,
) -> Result<Option<Slice>, VertebraError> {
    finite("torsion", torsion)?;
    finite("center[0]", center[0])?;
    finite("center[1]", center[1])?;
    if math::hypot(center[0], center[1]) > std::f64::consts::PI {
        return Err(VertebraError::OutOfRange {
            field: "center".into(),
            expected: "a polar point with tilt ≤ π",
            got: math::hypot(center[0], center[1]),
        });
    }
    let b = WorkspaceBuilder::prepare(design, limits, options)?;
    b.options.check_slice_budget()?;
    Ok(b.with_scan_table()
        .trace((torsion, center, None))
        .map(|(s, _)| s))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Preset;

    /// `next_slice` returns the up slices, then the down ones, one more each call, whether the
    /// down slices are traced one at a time or ahead with the up ones (lockstep, natively
    /// with AVX): the same torsions, progress and slices.
    #[test]
    fn slices_come_up_then_down_with_or_without_lockstep() {
        let o = WorkspaceOptions {
            rays: 60,
            torsion_step: 4f64.to_radians(),
            ..Default::default()
        };
        let d = Design::preset(Preset::ParallelActuators);
        let run = |baseline: bool| {
            BASELINE.with(|b| b.set(baseline));
            let mut b = WorkspaceBuilder::new(&d, &Limits::default(), &o).unwrap();
            let mut seen = Vec::new();
            while let Some(s) = b.next_slice() {
                let s = (s.torsion, s.area.to_bits(), s.centroid.map(f64::to_bits));
                let p = b.progress();
                assert_eq!((p.slices, p.torsion), (seen.len() + 1, Some(s.0)));
                seen.push(s);
            }
            assert!(b.progress().done);
            BASELINE.with(|b| b.set(false));
            seen
        };
        let (ahead, alone) = (run(false), run(true));
        assert_eq!(ahead, alone);
        let step = o.torsion_step;
        let up = ahead.iter().take_while(|s| s.0 >= 0.0).count();
        assert!(up > 4 && ahead.len() > up + 4, "{up} of {}", ahead.len());
        for (i, s) in ahead.iter().enumerate() {
            let want = if i < up {
                i as f64
            } else {
                -((i - up + 1) as f64)
            };
            assert!((s.0 - want * step).abs() < 1e-12, "slice {i}: {}", s.0);
        }
    }
}
