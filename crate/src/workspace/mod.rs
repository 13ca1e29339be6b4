//! The workspace (the paper's last section, "The algorithm used to determine the workspace",
//! Figs. 18–21), then better (docs/design.md, "Workspace"): per torsion slice, rays from the slice's
//! centre in the polar plane (x, y) = (tilt cos azimuth, tilt sin azimuth); each ray's boundary
//! bracketed and refined to an angular tolerance, with the constraint that stops it; the next
//! centre is the area centroid of the boundary polygon; up from torsion 0 by a step, then down,
//! until the centre is invalid or |torsion| passes the limit (π). Slices that are not
//! star-shaped from their centre are detected by a coarse scan and reported.
//!
//! Around it: the joint space ([`Workspace::joint_ranges`], Fig. 21), closed triangle meshes of
//! both surfaces ([`workspace_surface`], [`joint_surface`], [`Mesh`]; at fewer points per slice
//! [`sampled_surfaces`]) with STL and OBJ writers,
//! per-cell maps of one torsion plane ([`torsion_map`]) and its singularity loci, det A = 0 and
//! det B = 0, as polylines ([`singular_loci`]).
//!
//! Computation is incremental ([`WorkspaceBuilder::next_slice`]) so a page can show progress
//! and cancel; [`compute_workspace`] runs it to the end and [`compute_slice`] traces one slice.
//!
//! ```
//! use vertebra::{workspace::{compute_workspace, WorkspaceOptions}, Design, Limits};
//! let options = WorkspaceOptions { rays: 90, ..Default::default() };
//! let w = compute_workspace(&Design::default(), &Limits::default(), &options).unwrap();
//! let [lo, hi] = w.torsion_range.unwrap();
//! assert!(lo < 0.0 && hi > 0.0);
//! assert_eq!(w.slices[0].boundary.len(), 90);
//! ```

mod budget;
mod builder;
#[cfg(test)]
mod counts;
mod eval;
mod export;
mod joints;
mod loci;
mod map;
mod mesh;
mod polygon;
mod ray;
mod scan;
mod slice;

pub use builder::{compute_slice, compute_workspace, Progress, WorkspaceBuilder};
pub use joints::joint_ranges;
pub use loci::{singular_loci, Polyline, SingularLoci};
pub use map::{torsion_map, torsion_map_until, MapOptions, TorsionMap};
pub use mesh::{joint_surface, sampled_surfaces, workspace_surface, Mesh};

use crate::budget::{check_max_work, find, in_table, Range, TAU};
use crate::error::VertebraError;
use crate::math;
use crate::violations::Constraint;
use std::f64::consts::PI;

/// How finely the workspace is computed. Angles in radians.
///
/// Defaults are the paper's resolution made ten times finer in tilt: torsion step 1°, 360
/// rays, 0.01° tolerance, and a 2° star-shape scan.
///
/// ```
/// use vertebra::workspace::WorkspaceOptions;
/// let o = WorkspaceOptions::default();
/// assert_eq!(o.rays, 360);
/// assert!((o.tolerance.to_degrees() - 0.01).abs() < 1e-12);
/// let bad = WorkspaceOptions { rays: 0, ..o };
/// assert_eq!(bad.validate().unwrap_err().field(), "rays");
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(rename_all = "camelCase", deny_unknown_fields, default)
)]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub struct WorkspaceOptions {
    /// Distance between torsion slices (the paper's 360°/n_ψ), in [1e-4, π].
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub torsion_step: f64,
    /// Rays per slice (the paper's n_φ), a whole number from 3 to 100000; ray k at angle
    /// 2πk/rays from the centre.
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub rays: usize,
    /// Each boundary point is valid and the point `tolerance` farther along its ray is past
    /// the first exit: the width of the final bracket, in [1e-9, 0.1].
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub tolerance: f64,
    /// Step of the coarse scan of each whole ray (centre to tilt = π) that detects slices not
    /// star-shaped from their centre, 0 (off) or in [tolerance, 1]; off is faster, and then a
    /// ray's boundary is the exit nearest its warm start rather than the first from the centre.
    /// (The wasm binding: when absent, the larger of 2° and `tolerance`.)
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub star_scan_step: f64,
    /// How far beyond each ray's boundary the scan looks for valid points, in [0, 2π] (π
    /// reaches the tilt cap on every ray).
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub star_scan_extent: f64,
    /// The largest |torsion| computed, in (0, π] (the paper goes to 180°).
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub max_torsion: f64,
    /// The work budget ([`crate::budget`]): the job is refused when its estimate
    /// ([`WorkspaceOptions::estimate`]) is over it; in [1, 1e12].
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub max_work: f64,
}

impl Default for WorkspaceOptions {
    fn default() -> Self {
        WorkspaceOptions {
            torsion_step: 1f64.to_radians(),
            rays: 360,
            tolerance: 0.01f64.to_radians(),
            star_scan_step: 2f64.to_radians(),
            star_scan_extent: 10f64.to_radians(),
            max_torsion: PI,
            max_work: crate::budget::DEFAULT_MAX_WORK,
        }
    }
}

fn out_of_range(field: &str, expected: &'static str, got: f64) -> VertebraError {
    VertebraError::OutOfRange {
        field: field.into(),
        expected,
        got,
    }
}

impl WorkspaceOptions {
    /// The ranges [`WorkspaceOptions::validate`] enforces, field by field (radians); `rays` is a
    /// whole number in its range, and a star scan that is on is at least `tolerance`.
    pub const RANGES: &'static [Range] = &[
        Range {
            field: "torsionStep",
            lo: 1e-4,
            hi: PI,
            lo_open: false,
            angle: true,
            zero_ok: false,
            text: "in [1e-4, π]",
        },
        Range {
            field: "rays",
            lo: 3.0,
            hi: 100_000.0,
            lo_open: false,
            angle: false,
            zero_ok: false,
            text: "from 3 to 100000",
        },
        Range {
            field: "tolerance",
            lo: 1e-9,
            hi: 0.1,
            lo_open: false,
            angle: true,
            zero_ok: false,
            text: "in [1e-9, 0.1]",
        },
        Range {
            field: "starScanStep",
            lo: 1e-9,
            hi: 1.0,
            lo_open: false,
            angle: true,
            zero_ok: true,
            text: "0 (off) or in [1e-9, 1], and at least tolerance",
        },
        Range {
            field: "starScanExtent",
            lo: 0.0,
            hi: TAU,
            lo_open: false,
            angle: true,
            zero_ok: false,
            text: "in [0, 2π]",
        },
        Range {
            field: "maxTorsion",
            lo: 0.0,
            hi: PI,
            lo_open: true,
            angle: true,
            zero_ok: false,
            text: "in (0, π]",
        },
    ];

    /// The range of `field` in [`WorkspaceOptions::RANGES`].
    pub fn range(field: &str) -> Option<&'static Range> {
        find(Self::RANGES, field)
    }

    /// Rejects options that cannot be used, naming the field (`torsionStep`, `rays`,
    /// `tolerance`, `starScanStep`, `starScanExtent`, `maxTorsion`, `maxWork`). A star scan
    /// step below the tolerance names `tolerance` when only the tolerance differs from its
    /// default, `starScanStep` otherwise; the message names both.
    ///
    /// ```
    /// use vertebra::workspace::WorkspaceOptions;
    /// let o = WorkspaceOptions { tolerance: -1e-4, ..Default::default() };
    /// assert_eq!(o.validate().unwrap_err().field(), "tolerance");
    /// let o = WorkspaceOptions { torsion_step: f64::NAN, ..Default::default() };
    /// assert_eq!(o.validate().unwrap_err().field(), "torsionStep");
    /// let o = WorkspaceOptions { tolerance: 0.1, ..Default::default() };
    /// assert_eq!(o.validate().unwrap_err().field(), "tolerance");
    /// ```
    pub fn validate(self) -> Result<Self, VertebraError> {
        let check = |field: &str, x: f64| in_table(Self::RANGES, field, x);
        // Bounded below so a sweep ends (≤ 63 000 slices) and a bracket can shrink to the
        // tolerance in floating point.
        check("torsionStep", self.torsion_step)?;
        if !(3..=100_000).contains(&self.rays) {
            return Err(out_of_range("rays", "from 3 to 100000", self.rays as f64));
        }
        let tol = check("tolerance", self.tolerance)?;
        let scan = check("starScanStep", self.star_scan_step)?;
        check("starScanExtent", self.star_scan_extent)?;
        check("maxTorsion", self.max_torsion)?;
        check_max_work("maxWork", self.max_work)?;
        if scan != 0.0 && scan < tol {
            let d = WorkspaceOptions::default();
            let field = if self.star_scan_step == d.star_scan_step && tol != d.tolerance {
                "tolerance"
            } else {
                "starScanStep"
            };
            return Err(VertebraError::Inconsistent {
                field: field.into(),
                reason: format!(
                    "starScanStep ({scan}) must be 0 (off) or at least tolerance ({tol})"
                ),
            });
        }
        Ok(self)
    }

    /// The unit direction of ray `k`: angle 2πk/rays in the polar plane.
    ///
    /// ```
    /// let o = vertebra::workspace::WorkspaceOptions { rays: 4, ..Default::default() };
    /// let d = o.ray_direction(1);
    /// assert!(d[0].abs() < 1e-15 && (d[1] - 1.0).abs() < 1e-15);
    /// ```
    pub fn ray_direction(&self, k: usize) -> [f64; 2] {
        let (s, c) = math::sincos(2.0 * PI * k as f64 / self.rays as f64);
        [c, s]
    }
}

/// One boundary point of a slice: the paper's (Wφ, Wθ), its polar-plane point and the first
/// broken constraint just beyond it along its ray (None when the ray reaches tilt = π valid).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
pub struct BoundaryPoint {
    /// T&T azimuth, atan2(y, x), in (−π, π].
    pub azimuth: f64,
    /// T&T tilt, |(x, y)|.
    pub tilt: f64,
    /// tilt cos azimuth.
    pub x: f64,
    /// tilt sin azimuth.
    pub y: f64,
    /// The constraint that stops the ray (`Violations::first` one tolerance beyond), as its
    /// name in JSON.
    pub bound_by: Option<Constraint>,
}

/// One torsion slice of the workspace (one horizontal cross-section of Fig. 18).
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
pub struct Slice {
    /// The torsion of the plane.
    pub torsion: f64,
    /// The centre the rays start from (polar plane).
    pub center: [f64; 2],
    /// The home-working-mode joints at the centre.
    pub center_joints: [f64; 3],
    /// True when the coarse scan found no ray that leaves and re-enters the valid set (always
    /// true with the scan off).
    pub star_shaped: bool,
    /// The rays that leave and re-enter.
    pub non_star_rays: Vec<usize>,
    /// The boundary, in ray order (ray k at angle 2πk/rays from the centre).
    pub boundary: Vec<BoundaryPoint>,
    /// θ1, θ2, θ3 (θ3 = yaw) of each boundary point, home working mode (the joint space,
    /// Fig. 21).
    pub joints: Vec<[f64; 3]>,
    /// The area of the boundary polygon.
    pub area: f64,
    /// Its area centroid: the next slice's centre.
    pub centroid: [f64; 2],
}

impl Slice {
    /// The boundary as a flat [x0, y0, x1, y1, …] (for typed arrays).
    ///
    /// ```
    /// use vertebra::{workspace::{compute_slice, WorkspaceOptions}, Design, Limits};
    /// let o = WorkspaceOptions { rays: 8, ..Default::default() };
    /// let s = compute_slice(&Design::default(), &Limits::default(), 0.0, [0.0, 0.0], &o).unwrap().unwrap();
    /// assert_eq!(s.flat_xy().len(), 16);
    /// ```
    pub fn flat_xy(&self) -> Vec<f64> {
        self.boundary.iter().flat_map(|p| [p.x, p.y]).collect()
    }

    /// The code ([`Constraint::code`]) of each ray's `bound_by`, 255 for none.
    ///
    /// ```
    /// use vertebra::{workspace::{compute_slice, WorkspaceOptions}, Design, Limits};
    /// let o = WorkspaceOptions { rays: 8, ..Default::default() };
    /// let s = compute_slice(&Design::default(), &Limits::default(), 0.0, [0.0, 0.0], &o).unwrap().unwrap();
    /// assert!(s.bound_codes().iter().all(|&c| c < 13));
    /// ```
    pub fn bound_codes(&self) -> Vec<u8> {
        self.boundary
            .iter()
            .map(|p| p.bound_by.map_or(255, Constraint::code))
            .collect()
    }
}

/// Why the computation stopped going up (or down) in torsion.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub enum StopReason {
    /// The next slice's centre (this slice's centroid) is not a valid pose.
    CenterInvalid,
    /// |torsion| would pass [`WorkspaceOptions::max_torsion`].
    TorsionLimit,
}

/// The whole workspace: its slices sorted by torsion and what they sum up to.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
pub struct Workspace {
    /// Slices by increasing torsion (empty when the home pose itself is invalid).
    pub slices: Vec<Slice>,
    /// [min, max] torsion of the slices computed.
    pub torsion_range: Option<[f64; 2]>,
    /// [min, max] of θ1, θ2, θ3 over every boundary point and centre (θ3 = yaw, absolute).
    pub joint_ranges: Option<[[f64; 2]; 3]>,
    /// The same relative to the home joints (θ3 − π/4 on the presets): the form of the
    /// paper's "θ3 = [−35°, 35°]".
    pub joint_ranges_from_home: Option<[[f64; 2]; 3]>,
    /// True when every slice is star-shaped from its centre.
    pub star_shaped: bool,
    /// Why the upward sweep stopped.
    pub stop_up: StopReason,
    /// Why the downward sweep stopped.
    pub stop_down: StopReason,
    /// The home joints of the design ([`crate::Design::home_theta`]).
    pub home_joints: [f64; 3],
    /// The options it was computed with.
    pub options: WorkspaceOptions,
}
