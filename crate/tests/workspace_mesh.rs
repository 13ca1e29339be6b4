//! The workspace's meshes (Figs. 18 and 21), its incremental builder and the empty
//! workspace.

use vertebra::{
    compute_slice, compute_workspace, joint_surface, workspace_surface, Design, Limits, Workspace,
    WorkspaceBuilder, WorkspaceOptions,
};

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
    // Its vertices are the joints of the boundary, from home.
    let s = &w.slices[0];
    let v0 = j.vertex(0);
    for (i, v) in v0.iter().enumerate() {
        assert!((v - (s.joints[0][i] - w.home_joints[i])).abs() < 1e-12);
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
