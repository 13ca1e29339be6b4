//! The workspace algorithm (the paper's last section, docs/design.md "Workspace"): symmetry,
//! boundary exactness, agreement with a brute-force scan, monotonicity in the limits, the
//! joint space and option validation (meshes and the builder: workspace_mesh.rs). Debug builds are slow, so most tests use fewer
//! rays than the paper's 360; the algorithm does not depend on the count.

use std::f64::consts::PI;
use vertebra::workspace::{
    compute_slice, compute_workspace, joint_ranges, BoundaryPoint, Slice, StopReason, Workspace,
    WorkspaceOptions,
};
use vertebra::{Constraint, Design, Limits, PoseChecker, Preset, TiltTorsion};

fn options(rays: usize) -> WorkspaceOptions {
    WorkspaceOptions {
        rays,
        ..Default::default()
    }
}

/// The official check of a polar point: validity and the first broken constraint.
fn check(design: &Design, limits: &Limits, torsion: f64, x: f64, y: f64) -> Option<Constraint> {
    let r = TiltTorsion::from_polar(x, y, torsion).to_rotation(&design.home_rotation());
    PoseChecker::new(design, limits).inverse_home(&r).1.first()
}

fn ray_point(s: &Slice, rays: usize, k: usize, t: f64) -> (f64, f64) {
    let a = 2.0 * PI * k as f64 / rays as f64;
    (s.center[0] + t * a.cos(), s.center[1] + t * a.sin())
}

fn ray_t(s: &Slice, p: &BoundaryPoint) -> f64 {
    (p.x - s.center[0]).hypot(p.y - s.center[1])
}

/// Distance from `p` to the closed polygon through `poly`'s points.
fn distance_to_polygon(p: [f64; 2], poly: &[BoundaryPoint]) -> f64 {
    let n = poly.len();
    (0..n)
        .map(|k| {
            let (a, b) = (&poly[k], &poly[(k + 1) % n]);
            let (ex, ey) = (b.x - a.x, b.y - a.y);
            let len2 = ex * ex + ey * ey;
            let s = if len2 > 0.0 {
                (((p[0] - a.x) * ex + (p[1] - a.y) * ey) / len2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            (p[0] - a.x - s * ex).hypot(p[1] - a.y - s * ey)
        })
        .fold(f64::INFINITY, f64::min)
}

#[test]
fn mirror_symmetry_of_parallel_actuators() {
    // x → −x swaps legs 1 and 2 (docs/design.md, Fig. 19): the slice at −ψ is the slice at +ψ with
    // azimuth → π − azimuth, i.e. (x, y) → (−x, y).
    // Also with the knee cones turned (both towards x = 0, or both away): the sign convention
    // of `Limits::knee_cone_rotation` keeps the two legs mirror images.
    for limits in [
        Limits::default(),
        Limits::paper_prototype(),
        Limits {
            knee_cone_rotation: -20f64.to_radians(),
            ..Limits::default()
        },
    ] {
        mirror_symmetry_with(&limits);
    }
}

fn mirror_symmetry_with(limits: &Limits) {
    let d = Design::preset(Preset::ParallelActuators);
    let o = options(120);
    let w = compute_workspace(&d, limits, &o).unwrap();
    let [lo, hi] = w.torsion_range.unwrap();
    assert!(
        (lo + hi).abs() < 1e-12,
        "torsion range [{lo}, {hi}] not symmetric"
    );
    let mut worst: f64 = 0.0;
    let mut pairs = 0;
    for up in w.slices.iter().filter(|s| s.torsion > 0.0) {
        let down = w
            .slices
            .iter()
            .find(|s| (s.torsion + up.torsion).abs() < 1e-12)
            .expect("every slice has its mirror");
        for p in &up.boundary {
            let e = distance_to_polygon([-p.x, p.y], &down.boundary);
            assert!(
                e <= 2.0 * o.tolerance,
                "torsion {:.1}°: mirrored point ({:.5}, {:.5}) bound by {:?} is {e:.2e} from the \
                 mirror slice",
                up.torsion.to_degrees(),
                p.x,
                p.y,
                p.bound_by
            );
            worst = worst.max(e);
        }
        // The constraint that stops a ray maps to its mirror: leg 1 ↔ leg 2.
        assert!((up.area - down.area).abs() <= 1e-3 * up.area.max(1e-9));
        pairs += 1;
    }
    assert!(pairs >= 20, "{pairs} slice pairs");
    assert!(worst < 2.0 * o.tolerance);
}

#[test]
fn boundary_points_are_valid_and_one_tolerance_beyond_is_not() {
    for preset in Preset::ALL {
        let d = Design::preset(preset);
        let l = Limits::default();
        let o = WorkspaceOptions {
            rays: 24,
            torsion_step: 5f64.to_radians(),
            ..Default::default()
        };
        let w = compute_workspace(&d, &l, &o).unwrap();
        assert!(w.slices.len() > 5, "{preset}");
        for s in &w.slices {
            for (k, p) in s.boundary.iter().enumerate() {
                assert_eq!(check(&d, &l, s.torsion, p.x, p.y), None, "{preset} ray {k}");
                let Some(bound) = p.bound_by else { continue };
                let (x, y) = ray_point(s, o.rays, k, ray_t(s, p) + o.tolerance);
                let beyond = check(&d, &l, s.torsion, x, y);
                assert!(
                    beyond.is_some(),
                    "{preset} torsion {} ray {k}: valid beyond",
                    s.torsion
                );
                // bound_by is the first constraint broken just beyond (within the tolerance).
                assert!(
                    beyond == Some(bound) || s.non_star_rays.contains(&k) || {
                        let (x, y) = ray_point(s, o.rays, k, ray_t(s, p) + 0.5 * o.tolerance);
                        check(&d, &l, s.torsion, x, y).is_none()
                    }
                );
            }
        }
    }
}

#[test]
fn slice_at_torsion_zero_equals_a_brute_force_scan() {
    // The paper's march from (0, 0) with a step finer than the tolerance: the first invalid
    // sample lies within one tolerance (plus the step) past each boundary point.
    let d = Design::default();
    let l = Limits::default();
    let o = options(48);
    let s = compute_slice(&d, &l, 0.0, [0.0, 0.0], &o).unwrap().unwrap();
    let h = o.tolerance / 2.0;
    for (k, p) in s.boundary.iter().enumerate() {
        let mut t = 0.0;
        loop {
            t += h;
            let (x, y) = ray_point(&s, o.rays, k, t);
            if check(&d, &l, 0.0, x, y).is_some() {
                break;
            }
        }
        let found = ray_t(&s, p);
        assert!(
            found < t && t <= found + o.tolerance + h,
            "ray {k}: {found} vs march {t}"
        );
    }
    // And the workspace's slice 0 is that slice.
    let w = compute_workspace(&d, &l, &o).unwrap();
    let w0 = w.slices.iter().find(|s| s.torsion == 0.0).unwrap();
    for (a, b) in w0.boundary.iter().zip(&s.boundary) {
        assert!((a.tilt - b.tilt).abs() <= o.tolerance);
    }
}

#[test]
fn tightening_any_limit_never_grows_a_slice() {
    let d = Design::default();
    let base = Limits::default();
    let tighter = [
        Limits {
            cone_limit: 40f64.to_radians(),
            ..base
        },
        Limits {
            base_clearance: 0.1,
            ..base
        },
        Limits {
            rod_clearance: 1.2,
            ..base
        },
        Limits {
            singularity_margin: 0.95,
            ..base
        },
    ];
    let o = options(36);
    let mut changed = [0; 4];
    for torsion in [0.0, 0.2, -0.35] {
        let loose = compute_slice(&d, &base, torsion, [0.0, 0.0], &o)
            .unwrap()
            .unwrap();
        for (j, l) in tighter.iter().enumerate() {
            let Some(tight) = compute_slice(&d, l, torsion, [0.0, 0.0], &o).unwrap() else {
                continue;
            };
            let shrank = tight
                .boundary
                .iter()
                .zip(&loose.boundary)
                .filter(|(a, b)| a.tilt < b.tilt - o.tolerance)
                .count();
            for (a, b) in tight.boundary.iter().zip(&loose.boundary) {
                assert!(
                    a.tilt <= b.tilt + o.tolerance,
                    "limit {j} grew torsion {torsion}"
                );
            }
            assert!(tight.area <= loose.area + 1e-9);
            changed[j] += shrank;
        }
    }
    // Each tightened limit does bind somewhere (the test is not vacuous).
    assert!(changed.iter().all(|&n| n > 0), "{changed:?}");
    let w = compute_workspace(&d, &base, &o).unwrap();
    for l in &tighter {
        let t = compute_workspace(&d, l, &o).unwrap();
        let ([a, b], [c, e]) = (t.torsion_range.unwrap(), w.torsion_range.unwrap());
        assert!(a >= c && b <= e);
    }
}

fn default_workspace(rays: usize) -> (Design, Workspace) {
    let d = Design::default();
    let w = compute_workspace(&d, &Limits::default(), &options(rays)).unwrap();
    (d, w)
}

#[test]
fn joint_ranges_contain_home_and_follow_the_base_limit() {
    let (d, w) = default_workspace(90);
    let home = d.home_theta();
    let abs = w.joint_ranges.unwrap();
    let rel = w.joint_ranges_from_home.unwrap();
    for i in 0..3 {
        assert!(abs[i][0] < home[i] && home[i] < abs[i][1], "θ{}", i + 1);
        assert!(rel[i][0] < 0.0 && 0.0 < rel[i][1]);
        assert!((abs[i][0] - home[i] - rel[i][0]).abs() < 1e-12);
    }
    // θ_i ≥ −asin(base_clearance / L_i) is the base constraint of Fig. 17 (−16.43° here), and
    // the boundary reaches it.
    let theta_min = -(Limits::default().base_clearance / d.legs()[0].crank_length).asin();
    for range in &rel[..2] {
        assert!(range[0] >= theta_min - 1e-9);
        assert!(
            range[0] - theta_min < 0.05f64.to_radians(),
            "{}",
            range[0].to_degrees()
        );
    }
    // Legs 1 and 2 are mirror images: the same range.
    assert!((rel[0][0] - rel[1][0]).abs() < 1e-3 && (rel[0][1] - rel[1][1]).abs() < 1e-3);
    assert_eq!(joint_ranges(&w.slices, home), w.joint_ranges_from_home);
    assert_eq!(w.stop_up, StopReason::CenterInvalid);
    assert_eq!(w.stop_down, StopReason::CenterInvalid);
}

#[test]
fn slices_that_are_not_star_shaped_are_reported() {
    // From a centre near the edge of the torsion-0 slice, the boundary curves away: some rays
    // leave the valid set and re-enter. Each reported ray is checked by a brute-force march.
    let d = Design::default();
    let l = Limits::default();
    let o = WorkspaceOptions {
        rays: 90,
        star_scan_extent: PI,
        ..Default::default()
    };
    let s0 = compute_slice(&d, &l, 0.0, [0.0, 0.0], &o).unwrap().unwrap();
    assert!(s0.star_shaped);
    let edge = &s0.boundary[54];
    let c = [0.95 * edge.x, 0.95 * edge.y];
    let s = compute_slice(&d, &l, 0.0, c, &o).unwrap().unwrap();
    assert!(!s.star_shaped && !s.non_star_rays.is_empty());
    for &k in &s.non_star_rays {
        let t0 = ray_t(&s, &s.boundary[k]) + o.tolerance;
        let reenters = (1..2000).any(|j| {
            let (x, y) = ray_point(&s, o.rays, k, t0 + j as f64 * 1e-3);
            x.hypot(y) <= PI && check(&d, &l, 0.0, x, y).is_none()
        });
        assert!(reenters, "ray {k} reported but does not re-enter");
    }
}

#[test]
fn bad_options_are_rejected_naming_the_field() {
    let d = Design::default();
    let l = Limits::default();
    let cases = [
        (
            WorkspaceOptions {
                rays: 0,
                ..Default::default()
            },
            "rays",
        ),
        (
            WorkspaceOptions {
                rays: 2,
                ..Default::default()
            },
            "rays",
        ),
        (
            WorkspaceOptions {
                tolerance: -1e-4,
                ..Default::default()
            },
            "tolerance",
        ),
        (
            WorkspaceOptions {
                tolerance: f64::NAN,
                ..Default::default()
            },
            "tolerance",
        ),
        (
            WorkspaceOptions {
                tolerance: 1e-300,
                ..Default::default()
            },
            "tolerance",
        ),
        (
            WorkspaceOptions {
                torsion_step: 0.0,
                ..Default::default()
            },
            "torsionStep",
        ),
        (
            WorkspaceOptions {
                torsion_step: f64::INFINITY,
                ..Default::default()
            },
            "torsionStep",
        ),
        (
            WorkspaceOptions {
                star_scan_step: -1.0,
                ..Default::default()
            },
            "starScanStep",
        ),
        (
            WorkspaceOptions {
                star_scan_extent: f64::NAN,
                ..Default::default()
            },
            "starScanExtent",
        ),
        (
            WorkspaceOptions {
                max_torsion: 4.0,
                ..Default::default()
            },
            "maxTorsion",
        ),
    ];
    for (o, field) in cases {
        assert_eq!(compute_workspace(&d, &l, &o).unwrap_err().field(), field);
        assert_eq!(
            compute_slice(&d, &l, 0.0, [0.0, 0.0], &o)
                .unwrap_err()
                .field(),
            field
        );
    }
    let bad = Limits {
        cone_limit: f64::NAN,
        ..l
    };
    assert_eq!(
        compute_workspace(&d, &bad, &options(8))
            .unwrap_err()
            .field(),
        "limits.coneLimit"
    );
    let e = compute_slice(&d, &l, f64::NAN, [0.0, 0.0], &options(8)).unwrap_err();
    assert_eq!(e.field(), "torsion");
    let e = compute_slice(&d, &l, 0.0, [0.0, f64::NAN], &options(8)).unwrap_err();
    assert_eq!(e.field(), "center[1]");
    // Options deserialise from camelCase JSON with defaults, and reject unknown fields.
    let o: WorkspaceOptions = serde_json::from_str(r#"{"rays": 12}"#).unwrap();
    assert_eq!(o, options(12));
    assert!(serde_json::from_str::<WorkspaceOptions>(r#"{"ray": 12}"#).is_err());
}
