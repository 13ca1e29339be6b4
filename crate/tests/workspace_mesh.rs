//! The workspace's meshes (Figs. 18 and 21), its incremental builder and the empty
//! workspace.

use vertebra::workspace::{
    compute_slice, compute_workspace, joint_surface, workspace_surface, Workspace,
    WorkspaceBuilder, WorkspaceOptions,
};
use vertebra::{Design, Limits};

fn options(rays: usize) -> WorkspaceOptions {
    WorkspaceOptions {
        rays,
        ..Default::default()
    }
}

fn default_workspace(rays: usize) -> (Design, Workspace) {
    let d = Design::default();
    let w = compute_workspace(&d, &Limits::default(), &options(rays)).unwrap();
    (d, w)
}

#[test]
fn meshes_are_closed_and_outward() {
    let (_, w) = default_workspace(60);
    let m = workspace_surface(&w);
    assert_eq!(m.vertex_count(), 60 * w.slices.len() + 2);
    assert_eq!(m.triangle_count(), 2 * 60 * w.slices.len());
    assert!(m.is_closed() && m.is_consistently_oriented());
    // Its volume is the stack of slice areas (prismatoid rule, to the step's accuracy).
    let step = w.options.torsion_step;
    let stack: f64 = w
        .slices
        .windows(2)
        .map(|p| 0.5 * (p[0].area + p[1].area) * step)
        .sum();
    let v = m.signed_volume();
    assert!(
        v > 0.0 && (v - stack).abs() < 0.02 * stack,
        "{v} vs {stack}"
    );
    let grown = m.offset(0.01);
    let shrunk = m.offset(-0.01);
    assert!(grown.is_closed() && grown.is_consistently_oriented());
    assert!(grown.signed_volume() > v && shrunk.signed_volume() < v);

    let j = joint_surface(&w);
    assert!(j.is_closed() && j.is_consistently_oriented() && j.signed_volume() > 0.0);
    // Its vertices lie between the joints of consecutive boundary points, from home.
    let s = &w.slices[0];
    let rel: Vec<[f64; 3]> = s
        .joints
        .iter()
        .map(|t| [0, 1, 2].map(|i| t[i] - w.home_joints[i]))
        .collect();
    for k in 0..s.joints.len() {
        let v = j.vertex(k);
        let on_an_edge = (0..rel.len()).any(|e| {
            let (p, q) = (rel[e], rel[(e + 1) % rel.len()]);
            let d: [f64; 3] = [0, 1, 2].map(|i| q[i] - p[i]);
            let l2: f64 = d.iter().map(|x| x * x).sum();
            let t = if l2 > 0.0 {
                ((0..3).map(|i| (v[i] - p[i]) * d[i]).sum::<f64>() / l2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            (0..3).all(|i| (v[i] - p[i] - t * d[i]).abs() < 1e-12)
        });
        assert!(on_an_edge, "joint vertex {k} is off the boundary's joints");
    }
    // Writers.
    let stl = m.to_stl("ws");
    assert_eq!(stl.lines().count(), 7 * m.triangle_count() + 2);
    assert_eq!(m.to_stl_binary().len(), 84 + 50 * m.triangle_count());
    let obj = m.to_obj();
    assert_eq!(
        obj.lines().filter(|l| l.starts_with("v ")).count(),
        m.vertex_count()
    );
    assert_eq!(
        obj.lines().filter(|l| l.starts_with("f ")).count(),
        m.triangle_count()
    );
}

#[test]
fn the_builder_is_incremental_and_ordered() {
    let d = Design::default();
    let o = WorkspaceOptions {
        rays: 24,
        torsion_step: 4f64.to_radians(),
        ..Default::default()
    };
    let mut b = WorkspaceBuilder::new(&d, &Limits::default(), &o).unwrap();
    let mut torsions = Vec::new();
    while let Some(s) = b.next_slice() {
        torsions.push(s.torsion);
        let p = b.progress();
        assert_eq!(p.slices, torsions.len());
        assert!(!p.done && p.slices <= p.max_slices);
    }
    assert!(b.progress().done);
    // 0, +step, +2 step, … then −step, −2 step, …
    let up = torsions.iter().take_while(|t| **t >= 0.0).count();
    for (i, t) in torsions.iter().enumerate() {
        let expected = if i < up {
            i as f64
        } else {
            -((i - up + 1) as f64)
        };
        assert!((t - expected * o.torsion_step).abs() < 1e-12);
    }
    let w = b.finish();
    assert_eq!(w, compute_workspace(&d, &Limits::default(), &o).unwrap());
    assert!(w.slices.windows(2).all(|p| p[0].torsion < p[1].torsion));
}

#[test]
fn an_empty_workspace_is_data_not_an_error() {
    // Rods kept farther apart than they ever are: even home is invalid. No slices, no ranges,
    // empty meshes.
    let l = Limits {
        rod_clearance: 5.0,
        ..Default::default()
    };
    let d = Design::default();
    let w = compute_workspace(&d, &l, &options(8)).unwrap();
    assert!(w.slices.is_empty() && w.torsion_range.is_none() && w.joint_ranges.is_none());
    assert_eq!(workspace_surface(&w).vertex_count(), 0);
    assert!(compute_slice(&d, &l, 0.0, [0.0, 0.0], &options(8))
        .unwrap()
        .is_none());
}

/// Distance from `p` to the closed polygon `ring` (in-plane).
fn to_polygon(p: [f64; 2], ring: &[[f64; 2]]) -> f64 {
    let n = ring.len();
    (0..n)
        .map(|k| {
            let (a, b) = (ring[k], ring[(k + 1) % n]);
            let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
            let l2 = ex * ex + ey * ey;
            let s = if l2 > 0.0 {
                (((p[0] - a[0]) * ex + (p[1] - a[1]) * ey) / l2).clamp(0.0, 1.0)
            } else {
                0.0
            };
            (p[0] - a[0] - s * ex).hypot(p[1] - a[1] - s * ey)
        })
        .fold(f64::INFINITY, f64::min)
}

/// The worst "twist" of a tube mesh of `slices` rings of `n` vertices: over neighbouring rings,
/// the in-plane length of an edge joining vertex k of one ring to vertex k of the next,
/// divided by how far the boundary actually moved (the rings' Hausdorff distance) plus the
/// rings' longest edge. A tube that joins corresponding points stays near 1 or below; joining
/// points that lie far apart along the boundary makes the thin flaps and zigzags of issue 10.
fn worst_twist(m: &vertebra::workspace::Mesh, slices: usize, n: usize) -> (f64, usize) {
    let ring = |j: usize| -> Vec<[f64; 2]> {
        (0..n)
            .map(|k| {
                let v = m.vertex(j * n + k);
                [v[0], v[1]]
            })
            .collect()
    };
    let mut worst = (0.0, 0);
    for j in 0..slices - 1 {
        let (a, b) = (ring(j), ring(j + 1));
        let h = a
            .iter()
            .map(|&p| to_polygon(p, &b))
            .chain(b.iter().map(|&p| to_polygon(p, &a)))
            .fold(0.0, f64::max);
        let e = a
            .iter()
            .zip(a.iter().cycle().skip(1))
            .chain(b.iter().zip(b.iter().cycle().skip(1)))
            .map(|(p, q)| (q[0] - p[0]).hypot(q[1] - p[1]))
            .fold(0.0, f64::max);
        let mut row: f64 = 0.0;
        for k in 0..n {
            let d = (a[k][0] - b[k][0]).hypot(a[k][1] - b[k][1]);
            let r = d / (h + e);
            row = row.max(r);
            if r > worst.0 {
                worst = (r, j);
            }
        }
        if std::env::var("TWIST").is_ok() {
            println!("  j {j} twist {row:.2} h {h:.4} e {e:.4}");
        }
    }
    worst
}

#[test]
fn the_surfaces_join_corresponding_points_no_flaps_or_zigzags() {
    for limits in [Limits::default(), Limits::paper_prototype()] {
        let w = compute_workspace(&Design::default(), &limits, &options(120)).unwrap();
        let (slices, n) = (w.slices.len(), 120);
        let m = workspace_surface(&w);
        let (twist, at) = worst_twist(&m, slices, n);
        println!(
            "worst twist {twist:.2} between ψ = {:.1}° and the next slice",
            w.slices[at].torsion.to_degrees()
        );
        assert!(
            twist < 1.5,
            "the tube twists ({twist:.2}) between ψ = {:.1}° and the next slice",
            w.slices[at].torsion.to_degrees()
        );
        // Every vertex lies on its slice's boundary polygon.
        for (j, s) in w.slices.iter().enumerate() {
            let ring: Vec<[f64; 2]> = s.boundary.iter().map(|p| [p.x, p.y]).collect();
            for k in 0..n {
                let v = m.vertex(j * n + k);
                assert!(to_polygon([v[0], v[1]], &ring) < 1e-12);
                assert_eq!(v[2], s.torsion);
            }
        }
        // The joint surface follows the same samples: no twist in (θ1, θ2) either, and it
        // stays closed and outward.
        let jm = joint_surface(&w);
        assert!(jm.is_closed() && jm.is_consistently_oriented() && jm.signed_volume() > 0.0);
        let (jt, _) = worst_twist(&jm, slices, n);
        println!("joint-space worst twist {jt:.2}");
        assert!(jt < 1.5, "the joint surface twists ({jt:.2})");
    }
}
