//! What a workspace, a surface and a torsion map cost, estimated from their options
//! ([`crate::budget`]).

use super::scan::Queue;
use super::slice::RayMemo;
use super::{BoundaryPoint, MapOptions, WorkspaceOptions};
use crate::budget::{culprit, WorkEstimate};
use crate::error::VertebraError;
use crate::math;
use std::f64::consts::PI;
use std::mem::size_of;

/// Pose checks of the cold march of a slice's first ray (1° steps up to tilt = π).
const COLD_MARCH: f64 = 180.0;
/// Pose checks of a bracket search before its bisection (the warm start's doubling steps).
const BRACKET: f64 = 8.0;

impl WorkspaceOptions {
    /// The most slices the sweep computes: 2·⌊max_torsion/step⌋ + 1.
    pub fn max_slices(&self) -> f64 {
        2.0 * (self.max_torsion / self.torsion_step + 1e-9).floor() + 1.0
    }

    /// Pose checks of one ray, an upper bound: the bracket and bisection to the tolerance over
    /// the ray's length (≤ π + scan extent, ≤ 2π), and the star scan, which looks at a sample
    /// at distance t on a fraction min(1, 2 t·spacing/step) of the rays.
    fn ray_checks(&self) -> f64 {
        let length = (PI + self.star_scan_extent).min(2.0 * PI);
        let refine = math::log2(length / self.tolerance).max(1.0) + BRACKET;
        let scan = if self.star_scan_step > 0.0 {
            let step = self.star_scan_step;
            let spacing = 2.0 * PI / self.rays as f64;
            // Below distance c a sample is looked at on a fraction t/c of the rays.
            let c = step / (2.0 * spacing);
            let samples = if length <= c {
                length * length / (2.0 * c * step)
            } else {
                (length - c / 2.0) / step
            };
            samples + 2.0
        } else {
            0.0
        };
        refine + scan
    }

    /// What one slice costs ([`super::compute_slice`]): every ray, the cold march of the
    /// first, the centre; 9 output numbers per ray; the boundary, joints and memos held, and
    /// the star-shape scan's queue while it is traced.
    ///
    /// ```
    /// use vertebra::workspace::WorkspaceOptions;
    /// let e = WorkspaceOptions::default().slice_estimate();
    /// assert!(e.pose_checks > 360.0 * 14.0 && e.pose_checks < 360.0 * 200.0);
    /// // A scan 1e-7 rad apart holds up to 6.3e7 samples of a ray at once: over 1 GiB.
    /// let fine = WorkspaceOptions { rays: 3, tolerance: 1e-7, star_scan_step: 1e-7, max_torsion: 0.01, ..Default::default() };
    /// assert!(fine.slice_estimate().memory_bytes > 2e9);
    /// assert_eq!(fine.check_budget().unwrap_err().field(), "starScanStep");
    /// ```
    pub fn slice_estimate(&self) -> WorkEstimate {
        let rays = self.rays as f64;
        WorkEstimate {
            pose_checks: rays * self.ray_checks() + COLD_MARCH + 1.0,
            output_values: rays * 9.0 + 8.0,
            memory_bytes: self.slice_bytes() + self.scan_queue_bytes(),
        }
    }

    /// The bytes a traced slice keeps: its boundary, joints and memos.
    fn slice_bytes(&self) -> f64 {
        let per_ray = size_of::<BoundaryPoint>() + size_of::<[f64; 3]>() + size_of::<RayMemo>();
        self.rays as f64 * per_ray as f64 + 256.0
    }

    /// The bytes the star-shape scan's queue holds while a slice is traced (about one ray's
    /// samples: [`Queue::max_bytes`]).
    fn scan_queue_bytes(&self) -> f64 {
        if self.star_scan_step > 0.0 {
            Queue::max_bytes(self.star_scan_step)
        } else {
            0.0
        }
    }

    /// A guaranteed upper bound on the pose checks of one slice (the paper's section "The
    /// algorithm used to determine the workspace", one torsion plane), for a caller that must
    /// cap each step rather than budget a job (the wasm `Workspace.step()`): every ray at its
    /// worst, a cold march (≤ 361), a bracket search (≤ log2(8π/tol) + 2) and two refinements
    /// (≤ 3·log2(2π/tol) + 3 each), plus [`WorkspaceOptions::star_scan_check_bound`]. Looser
    /// than [`WorkspaceOptions::slice_estimate`] (2 to 7 times on the defaults and the star
    /// scan's extremes), which is calibrated on the real cost.
    ///
    /// ```
    /// use vertebra::workspace::WorkspaceOptions;
    /// let o = WorkspaceOptions::default();
    /// assert!(o.slice_check_bound() > o.slice_estimate().pose_checks);
    /// assert!(o.slice_check_bound() < 5e5);
    /// ```
    pub fn slice_check_bound(&self) -> f64 {
        let n = self.rays as f64;
        let tol = self.tolerance;
        let per_ray = 361.0
            + math::log2(8.0 * PI / tol)
            + 2.0
            + 2.0 * (3.0 * math::log2(2.0 * PI / tol) + 3.0);
        1.0 + n * per_ray + self.star_scan_check_bound()
    }

    /// The star-shape scans' share of [`WorkspaceOptions::slice_check_bound`]: a sample every
    /// `star_scan_step` along each ray inside (thinned with the ray spacing: ≤ 4π³/step² +
    /// 2π/step over all rays) and up to `star_scan_extent` outside; 0 with the scan off.
    ///
    /// ```
    /// use vertebra::workspace::WorkspaceOptions;
    /// let off = WorkspaceOptions { star_scan_step: 0.0, ..Default::default() };
    /// assert_eq!(off.star_scan_check_bound(), 0.0);
    /// assert!(WorkspaceOptions::default().star_scan_check_bound() > 0.0);
    /// ```
    pub fn star_scan_check_bound(&self) -> f64 {
        let step = self.star_scan_step;
        if step <= 0.0 {
            return 0.0;
        }
        let n = self.rays as f64;
        let reach = 2.0 * PI; // the longest ray (centre to the tilt-π circle)
        let inside = (n * reach / step).min(4.0 * PI.powi(3) / (step * step) + reach / step);
        let extent = self.star_scan_extent.min(reach);
        let outside = n.min(4.0 * PI * PI / step + 1.0) * (extent / step + 1.0);
        inside + outside
    }

    /// What the whole workspace costs ([`super::compute_workspace`], [`super::WorkspaceBuilder`]):
    /// [`WorkspaceOptions::slice_estimate`] times [`WorkspaceOptions::max_slices`].
    ///
    /// ```
    /// use vertebra::{budget::DEFAULT_MAX_WORK, workspace::WorkspaceOptions};
    /// let e = WorkspaceOptions::default().estimate();
    /// assert!(e.work() < DEFAULT_MAX_WORK / 4.0);
    /// ```
    pub fn estimate(&self) -> WorkEstimate {
        let e = self.slice_estimate().times(self.max_slices());
        // The slices kept, and the scan's queues of the two traced at once.
        WorkEstimate {
            memory_bytes: self.slice_bytes() * self.max_slices() + 2.0 * self.scan_queue_bytes(),
            ..e
        }
    }

    /// What a surface of the workspace costs (`workspace_surface`, `joint_surface`): the
    /// workspace, then two triangles per ray and slice, 12 numbers each (STL: a normal and
    /// three vertices), and the mesh with its offset's normals held.
    pub fn surface_estimate(&self) -> WorkEstimate {
        let points = self.rays as f64 * self.max_slices();
        let mesh = WorkEstimate {
            pose_checks: 0.0,
            output_values: 24.0 * points,
            // Positions, indices, normals and the offset copy: ≈ 200 bytes per vertex.
            memory_bytes: 200.0 * points,
        };
        self.estimate().plus(mesh)
    }

    /// Refuses a workspace over its budget (`max_work`, the memory ceiling), naming the field
    /// whose reset to its default lowers the estimate most (`maxWork` when none does).
    ///
    /// ```
    /// use vertebra::workspace::WorkspaceOptions;
    /// let o = WorkspaceOptions { rays: 3, tolerance: 1e-7, star_scan_step: 1e-7, star_scan_extent: 6.28, ..Default::default() };
    /// assert_eq!(o.check_budget().unwrap_err().field(), "starScanStep");
    /// assert!(WorkspaceOptions::default().check_budget().is_ok());
    /// ```
    pub fn check_budget(&self) -> Result<(), VertebraError> {
        self.check(WorkspaceOptions::estimate)
    }

    /// [`WorkspaceOptions::check_budget`] for one slice.
    pub fn check_slice_budget(&self) -> Result<(), VertebraError> {
        self.check(WorkspaceOptions::slice_estimate)
    }

    /// [`WorkspaceOptions::check_budget`] for a surface ([`WorkspaceOptions::surface_estimate`]).
    pub fn check_surface_budget(&self) -> Result<(), VertebraError> {
        self.check(WorkspaceOptions::surface_estimate)
    }

    fn check(&self, estimate: fn(&WorkspaceOptions) -> WorkEstimate) -> Result<(), VertebraError> {
        let e = estimate(self);
        let d = WorkspaceOptions::default();
        let reset = |o: WorkspaceOptions| estimate(&o).work();
        let variants = [
            (
                "torsionStep",
                reset(WorkspaceOptions {
                    torsion_step: d.torsion_step,
                    ..*self
                }),
            ),
            (
                "rays",
                reset(WorkspaceOptions {
                    rays: d.rays,
                    ..*self
                }),
            ),
            (
                "tolerance",
                reset(WorkspaceOptions {
                    tolerance: d.tolerance,
                    ..*self
                }),
            ),
            (
                "starScanStep",
                reset(WorkspaceOptions {
                    star_scan_step: d.star_scan_step,
                    ..*self
                }),
            ),
            (
                "starScanExtent",
                reset(WorkspaceOptions {
                    star_scan_extent: d.star_scan_extent,
                    ..*self
                }),
            ),
            (
                "maxTorsion",
                reset(WorkspaceOptions {
                    max_torsion: d.max_torsion,
                    ..*self
                }),
            ),
        ];
        e.check(self.max_work, culprit(e.work(), &variants))
    }
}

impl MapOptions {
    /// What a [`super::torsion_map`] costs: per cell one pose check and the Jacobians, 6
    /// output numbers (x, y, validity, first broken, det A, 1/κ), 18 bytes held.
    ///
    /// ```
    /// use vertebra::workspace::MapOptions;
    /// let e = MapOptions::default().estimate();
    /// assert_eq!(e.pose_checks, 2.0 * 101.0 * 101.0);
    /// ```
    pub fn estimate(&self) -> WorkEstimate {
        let cells = (self.resolution as f64).powi(2);
        WorkEstimate {
            pose_checks: 2.0 * cells,
            output_values: 6.0 * cells,
            memory_bytes: 18.0 * cells,
        }
    }

    /// Refuses a map over its budget, naming `resolution` (or `maxWork`).
    pub fn check_budget(&self) -> Result<(), VertebraError> {
        let e = self.estimate();
        let reset = MapOptions {
            resolution: MapOptions::default().resolution,
            ..*self
        };
        e.check(
            self.max_work,
            culprit(e.work(), &[("resolution", reset.estimate().work())]),
        )
    }
}
