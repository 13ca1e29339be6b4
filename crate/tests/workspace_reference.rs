//! The fast workspace (warm starts extrapolated in torsion, corrected ray by ray, searches
//! that stop at the first broken constraint, the coarse star-shape scan) against a brute-force
//! reference: along every ray of sampled slices, a linear march from the slice's centre with
//! the official pose check (`PoseChecker::inverse_home` of `TiltTorsion::to_rotation`), 0.1°
//! steps then quarter-tolerance steps in the last one. Each boundary point must be the march's
//! first exit within the tolerance, its `bound_by` the constraint broken there, and each
//! reported non-star ray must really re-enter. Three designs, three limit sets.

use std::f64::consts::PI;
use vertebra::workspace::{compute_workspace, Slice, WorkspaceOptions};
use vertebra::{Constraint, Design, Limits, PoseChecker, Preset, TiltTorsion};

struct Check<'a> {
    design: &'a Design,
    checker: PoseChecker,
}

impl Check<'_> {
    /// The first broken constraint at polar point (x, y) of the plane `torsion`.
    fn first(&self, torsion: f64, x: f64, y: f64) -> Option<Constraint> {
        let r = TiltTorsion::from_polar(x, y, torsion).to_rotation(&self.design.home_rotation());
        self.checker.inverse_home(&r).1.first()
    }
}

fn point(s: &Slice, rays: usize, k: usize, t: f64) -> (f64, f64) {
    let a = 2.0 * PI * k as f64 / rays as f64;
    (s.center[0] + t * a.cos(), s.center[1] + t * a.sin())
}

/// The march's first invalid distance along ray `k` (None if the ray reaches the cap valid)
/// and the constraint broken there.
fn first_exit(c: &Check<'_>, s: &Slice, rays: usize, k: usize, fine: f64) -> Option<f64> {
    let coarse = 0.1f64.to_radians();
    let valid = |t: f64| {
        let (x, y) = point(s, rays, k, t);
        x.hypot(y) > PI || c.first(s.torsion, x, y).is_none()
    };
    let mut t = 0.0;
    loop {
        let next = t + coarse;
        let (x, y) = point(s, rays, k, next);
        if x.hypot(y) > PI {
            return None;
        }
        if !valid(next) {
            break;
        }
        t = next;
    }
    loop {
        t += fine;
        if !valid(t) {
            return Some(t);
        }
    }
}

fn compare(
    design: &Design,
    limits: &Limits,
    o: &WorkspaceOptions,
    every: usize,
    label: &str,
) -> usize {
    let o = *o;
    let w = compute_workspace(design, limits, &o).unwrap();
    assert!(w.slices.len() > 5, "{label}: {} slices", w.slices.len());
    let c = Check {
        design,
        checker: PoseChecker::new(design, limits),
    };
    let tol = o.tolerance;
    let fine = 0.25 * tol;
    let mut checked = 0;
    for s in w.slices.iter().step_by(every) {
        for (k, p) in s.boundary.iter().enumerate() {
            let at = |t: f64| {
                let (x, y) = point(s, o.rays, k, t);
                c.first(s.torsion, x, y)
            };
            let found = (p.x - s.center[0]).hypot(p.y - s.center[1]);
            assert_eq!(
                c.first(s.torsion, p.x, p.y),
                None,
                "{label} ψ {} ray {k}: boundary invalid",
                s.torsion
            );
            if s.non_star_rays.contains(&k) {
                // It leaves and comes back: a valid sample past an invalid one.
                let exit = first_exit(&c, s, o.rays, k, 1e-3).expect("a non-star ray exits");
                let back = (1..4000).any(|j| {
                    let t = exit + j as f64 * 1e-3;
                    let (x, y) = point(s, o.rays, k, t);
                    x.hypot(y) <= PI && at(t).is_none()
                });
                assert!(
                    back,
                    "{label} ψ {} ray {k}: reported, no re-entry",
                    s.torsion
                );
                continue;
            }
            let Some(bound) = p.bound_by else {
                assert_eq!(first_exit(&c, s, o.rays, k, fine), None, "{label}: cap");
                continue;
            };
            let exit = first_exit(&c, s, o.rays, k, fine)
                .unwrap_or_else(|| panic!("{label} ψ {} ray {k}: no exit", s.torsion));
            assert!(
                found < exit && exit <= found + tol + fine,
                "{label} ψ {} ray {k}: boundary {found}, first exit {exit}",
                s.torsion
            );
            // bound_by is broken somewhere in the last tolerance before the exit.
            let near = (0..=8).any(|j| at(found + (j as f64 / 8.0) * (tol + fine)) == Some(bound));
            assert!(
                near,
                "{label} ψ {} ray {k}: bound_by {bound} not broken near the exit ({:?})",
                s.torsion,
                at(exit)
            );
            checked += 1;
        }
    }
    checked
}

#[test]
fn fast_workspace_equals_a_brute_force_march() {
    let o = WorkspaceOptions {
        rays: 36,
        torsion_step: 3f64.to_radians(),
        ..Default::default()
    };
    let mut total = 0;
    for preset in Preset::ALL {
        for (name, limits) in [
            ("default", Limits::default()),
            ("prototype", Limits::paper_prototype()),
            (
                "knee_cones_turned",
                Limits {
                    knee_cone_rotation: -20f64.to_radians(),
                    ..Limits::default()
                },
            ),
        ] {
            let label = format!("{preset} {name}");
            total += compare(&Design::preset(preset), &limits, &o, 2, &label);
        }
    }
    assert!(total > 2000, "only {total} rays checked");
}

#[test]
fn paper_resolution_workspace_equals_a_brute_force_march() {
    // The benchmarked case: 1° torsion steps, 360 rays, every fifth slice checked.
    let o = WorkspaceOptions::default();
    let n = compare(
        &Design::default(),
        &Limits::default(),
        &o,
        5,
        "paper resolution",
    );
    assert!(n > 4000, "only {n} rays checked");
}
