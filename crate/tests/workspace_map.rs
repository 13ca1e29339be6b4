//! Torsion-plane maps (docs/design.md "Velocities and singularities": 1/κ as a dexterity map over
//! each torsion plane) against the workspace slice of the same plane.

use std::f64::consts::PI;
use vertebra::workspace::{compute_slice, torsion_map, MapOptions, WorkspaceOptions};
use vertebra::{Constraint, Design, Limits};

#[test]
fn map_cells_agree_with_the_slice() {
    let d = Design::default();
    let l = Limits::default();
    let torsion = 0.1;
    let grid = MapOptions {
        resolution: 41,
        extent: 0.8,
        center: [0.0, 0.0],
        ..Default::default()
    };
    let m = torsion_map(&d, &l, torsion, &grid).unwrap();
    let n = grid.resolution * grid.resolution;
    assert!(m.valid.len() == n && m.first_broken.len() == n && m.det_a.len() == n);
    let o = WorkspaceOptions {
        rays: 360,
        ..Default::default()
    };
    let s = compute_slice(&d, &l, torsion, [0.0, 0.0], &o)
        .unwrap()
        .unwrap();
    let cell = 2.0 * grid.extent / grid.resolution as f64;
    let (mut inside, mut outside) = (0, 0);
    for row in 0..grid.resolution {
        for col in 0..grid.resolution {
            let i = row * grid.resolution + col;
            let [x, y] = grid.cell_center(col, row);
            // The slice's boundary distance in this cell's direction (rays from (0, 0)).
            let a = y.atan2(x).rem_euclid(2.0 * PI) / (2.0 * PI) * o.rays as f64;
            let (k, f) = (a.floor() as usize % o.rays, a.fract());
            let t = (1.0 - f) * s.boundary[k].tilt + f * s.boundary[(k + 1) % o.rays].tilt;
            let r = x.hypot(y);
            assert_eq!(m.valid[i], m.first_broken[i] == 255);
            if r < t - cell {
                assert!(
                    m.valid[i],
                    "cell ({x:.3}, {y:.3}) inside the slice is invalid"
                );
                inside += 1;
            } else if r > t + cell && r < t + 0.1 {
                // Just outside (the slice is star-shaped: no re-entry so close).
                assert!(
                    !m.valid[i],
                    "cell ({x:.3}, {y:.3}) outside the slice is valid"
                );
                assert!(m.first_broken_at(i).is_some());
                outside += 1;
            }
            if m.valid[i] {
                assert!(m.det_a[i] > l.singularity_margin && m.inverse_condition[i] > 0.0);
                assert!(m.inverse_condition[i] <= 1.0);
            }
        }
    }
    assert!(inside > 200 && outside > 50, "{inside} {outside}");
    // Home is the cell at the centre: det A = 1 (A orthogonal) and 1/κ(J⁻¹) = √2/2 (B =
    // diag(√2/2, √2/2, 1), the paper's "only A can be isotropic").
    let home = torsion_map(
        &d,
        &l,
        0.0,
        &MapOptions {
            resolution: 1,
            ..grid
        },
    )
    .unwrap();
    assert!((home.det_a[0] - 1.0).abs() < 1e-12);
    assert!((home.inverse_condition[0] - 0.5f64.sqrt()).abs() < 1e-12);
    // Far away a leg cannot reach: no det A (NaN) and zero dexterity.
    let far = torsion_map(
        &d,
        &l,
        0.0,
        &MapOptions {
            resolution: 1,
            extent: 0.1,
            center: [2.5, 0.0],
            ..Default::default()
        },
    )
    .unwrap();
    assert!(!far.valid[0] && far.det_a[0].is_nan() && far.inverse_condition[0] == 0.0);
    assert!(matches!(
        far.first_broken_at(0),
        Some(Constraint::UnreachableLeg1 | Constraint::UnreachableLeg2)
    ));
}

#[test]
fn bad_map_options_name_the_field() {
    let d = Design::default();
    let l = Limits::default();
    let bad = |o: MapOptions| {
        torsion_map(&d, &l, 0.0, &o)
            .unwrap_err()
            .field()
            .to_string()
    };
    let o = MapOptions::default();
    assert_eq!(bad(MapOptions { resolution: 0, ..o }), "resolution");
    assert_eq!(bad(MapOptions { extent: -1.0, ..o }), "extent");
    assert_eq!(
        bad(MapOptions {
            center: [f64::NAN, 0.0],
            ..o
        }),
        "center[0]"
    );
    assert_eq!(
        torsion_map(&d, &l, f64::NAN, &o).unwrap_err().field(),
        "torsion"
    );
}
