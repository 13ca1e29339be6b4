//! The surfaces at fewer samples per ring than rays ([`sampled_surfaces`]) and the pruned
//! shift search ([`rings::best_shift`]) against the exhaustive one.

use super::rings::best_shift;
use super::*;
use crate::math;
use crate::workspace::{compute_workspace, WorkspaceOptions};
use crate::{Design, Limits};

/// The exhaustive search the pruned one replaces: every shift's whole cost, the first least.
fn exhaustive_shift(prev: &[[f64; 2]], points: &[[f64; 2]]) -> usize {
    let n = points.len();
    let cost = |shift: usize| -> f64 {
        (0..n)
            .map(|k| {
                let (p, q) = (prev[k], points[(k + shift) % n]);
                (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2)
            })
            .sum()
    };
    (0..n)
        .map(|shift| (shift, cost(shift)))
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map_or(0, |(shift, _)| shift)
}

#[test]
fn the_pruned_shift_search_is_the_exhaustive_one() {
    // Ellipses turned by every amount, noisy ones, and a regular polygon (equal least costs:
    // the smallest shift wins in both).
    for n in [3, 4, 7, 60, 121] {
        let ring = |turn: f64, a: f64, noise: f64| -> Vec<[f64; 2]> {
            (0..n)
                .map(|k| {
                    let t = std::f64::consts::TAU * k as f64 / n as f64 + turn;
                    let r = 1.0 + noise * ((7 * k % 5) as f64 - 2.0);
                    [a * r * math::cos(t), r * math::sin(t)]
                })
                .collect()
        };
        let prev = ring(0.0, 1.5, 0.0);
        for i in 0..n {
            let turn = std::f64::consts::TAU * (i as f64 + 0.3) / n as f64;
            for (a, noise) in [(1.5, 0.0), (1.4, 0.05), (1.0, 0.0)] {
                let points = ring(turn, a, noise);
                assert_eq!(best_shift(&prev, &points), exhaustive_shift(&prev, &points));
            }
        }
        let circle = ring(0.0, 1.0, 0.0);
        let centre = vec![[0.0, 0.0]; n];
        assert_eq!(best_shift(&centre, &circle), 0);
        assert_eq!(exhaustive_shift(&centre, &circle), 0);
    }
}

fn volume_ratio(a: &Mesh, b: &Mesh) -> f64 {
    a.signed_volume() / b.signed_volume()
}

#[test]
fn fewer_samples_per_ring_keep_the_surfaces_closed_outward_and_their_volume() {
    let options = WorkspaceOptions {
        rays: 180,
        torsion_step: 4f64.to_radians(),
        ..Default::default()
    };
    let w = compute_workspace(&Design::default(), &Limits::default(), &options).unwrap();
    let full = [workspace_surface(&w), joint_surface(&w)];
    // Every ray (or more asked): today's meshes, bit for bit.
    assert_eq!(sampled_surfaces(&w, 180), full);
    assert_eq!(sampled_surfaces(&w, 1000), full);
    for samples in [60, 90] {
        let shown = sampled_surfaces(&w, samples);
        for (m, f) in shown.iter().zip(&full) {
            assert_eq!(m.vertex_count(), samples * w.slices.len() + 2);
            assert_eq!(m.triangle_count(), 2 * samples * w.slices.len());
            assert!(m.is_closed() && m.is_consistently_oriented());
            let r = volume_ratio(m, f);
            assert!(r > 0.0 && (r - 1.0).abs() < 0.01, "{samples} samples: {r}");
        }
    }
    // Fewer than 3 points make no surface: 3 are taken.
    assert_eq!(
        sampled_surfaces(&w, 0)[0].vertex_count(),
        3 * w.slices.len() + 2
    );
    // No slices, no surfaces.
    let mut none = w.clone();
    none.slices.clear();
    assert_eq!(
        sampled_surfaces(&none, 120),
        [Mesh::default(), Mesh::default()]
    );
}
