//! crate::explore (issue 14 items 2–4): the comparison agrees with compute_workspace, the
//! volume with the mesh, sweeps tighten monotonically, invalid steps are gaps, the optimiser
//! never ends below a start point, and every core gives the single-threaded answer.

use vertebra::explore::{
    compare, design_metrics, optimize, sweep, workspace_metrics, ExploreOptions, Metric,
    NamedDesign, OptimizeSpec, Param, ParamBound, SweepSpec,
};
use vertebra::workspace::{compute_workspace, workspace_surface};
use vertebra::{Design, Limits, Preset, VertebraError};

/// 36 rays, 3° slices: enough shape for the checks, quick on a shared machine.
fn options() -> ExploreOptions {
    let mut o = ExploreOptions::default();
    o.workspace.rays = 36;
    o.workspace.torsion_step = 3f64.to_radians();
    o.radial_samples = 2;
    o
}

#[test]
fn the_comparison_has_the_workspace_ranges_of_each_design() {
    let o = options();
    for limits in [Limits::default(), Limits::paper_prototype()] {
        let c = compare(&NamedDesign::presets(), &limits, &o).unwrap();
        assert_eq!(c.rows.len(), 3);
        for (row, preset) in c.rows.iter().zip(Preset::ALL) {
            assert_eq!(row.name, preset.name());
            let w = compute_workspace(&Design::preset(preset), &limits, &o.workspace).unwrap();
            let m = &row.metrics;
            assert_eq!(m.torsion_range, w.torsion_range, "{preset}");
            assert_eq!(m.joint_ranges, w.joint_ranges, "{preset}");
            assert_eq!(
                m.joint_ranges_from_home, w.joint_ranges_from_home,
                "{preset}"
            );
            assert_eq!(m.slices, w.slices.len());
            let [lo, hi] = m.torsion_range.unwrap();
            assert_eq!(m.torsion_span, hi - lo);
            // Shares of the boundary: every boundary point counted once.
            let total: f64 = m.bound_by.iter().map(|b| b.share).sum();
            assert!((total - 1.0).abs() < 1e-12);
            let points: usize = w.slices.iter().map(|s| s.boundary.len()).sum();
            for b in &m.bound_by {
                let n = w
                    .slices
                    .iter()
                    .flat_map(|s| &s.boundary)
                    .filter(|p| p.bound_by == b.constraint)
                    .count();
                assert_eq!(b.share, n as f64 / points as f64);
            }
            assert!(m.bound_by.windows(2).all(|p| p[0].share >= p[1].share));
        }
    }
}

#[test]
fn the_volume_is_the_mesh_volume_and_bounds_the_haar_fraction() {
    // The parallel-actuators workspace at 90 rays / 2°: the trapezoid stack of the slices'
    // fan areas against the closed mesh of the same slices (resampled in arc length, joined
    // ring to ring, capped): within 1 %.
    let o = ExploreOptions::default();
    let (d, l) = (Design::default(), Limits::default());
    let w = compute_workspace(&d, &l, &o.workspace).unwrap();
    let m = workspace_metrics(&d, &l, &w, o.radial_samples).unwrap();
    let mesh = workspace_surface(&w).signed_volume();
    eprintln!(
        "volume {} rad³, mesh {mesh} rad³, relative difference {:.2e}",
        m.volume,
        (m.volume - mesh) / mesh
    );
    assert!(
        (m.volume - mesh).abs() < 0.01 * mesh,
        "{} vs mesh {mesh}",
        m.volume
    );
    let deg = 180f64 / std::f64::consts::PI;
    assert!((m.volume_deg3 - m.volume * deg.powi(3)).abs() < 1e-9 * m.volume_deg3);
    // sin t / t ≤ 1, and ≥ sin T / T for the largest tilt T of the workspace.
    let so3 = 8.0 * std::f64::consts::PI.powi(2);
    let t_max = w
        .slices
        .iter()
        .flat_map(|s| &s.boundary)
        .map(|p| p.tilt)
        .fold(0.0, f64::max);
    assert!(m.so3_fraction < m.volume / so3);
    assert!(m.so3_fraction > m.volume * t_max.sin() / t_max / so3);
    // Dexterity is a ratio of singular values.
    let (mean, min) = (m.mean_dexterity.unwrap(), m.min_dexterity.unwrap());
    assert!(0.0 < min && min <= mean && mean <= 1.0);
    assert!(m.min_abs_det_a.unwrap() > 0.0);
    assert_eq!(m.samples, 90 * w.slices.len() * o.radial_samples);
}

#[test]
fn design_metrics_is_workspace_metrics_of_its_workspace() {
    let o = options();
    let d = Design::preset(Preset::OrthogonalAxes);
    let l = Limits::paper_prototype();
    let a = design_metrics(&d, &l, &o).unwrap();
    let w = compute_workspace(&d, &l, &o.workspace).unwrap();
    assert_eq!(a, workspace_metrics(&d, &l, &w, o.radial_samples).unwrap());
}

/// Sweeping `param` so that each step is tighter than the one before.
fn tightening(param: Param, from: f64, to: f64) {
    let s = sweep(
        &Design::default(),
        &Limits::default(),
        &SweepSpec {
            param,
            from,
            to,
            steps: 5,
        },
        &options(),
    )
    .unwrap();
    let m: Vec<_> = s
        .points
        .iter()
        .map(|p| p.metrics.clone().unwrap())
        .collect();
    for p in m.windows(2) {
        // The valid set only shrinks; the measured volume (rays from moving centres, to the
        // tolerance) may wobble by far less than 0.5 %.
        assert!(
            p[1].volume <= p[0].volume * 1.005,
            "{param}: {} then {}",
            p[0].volume,
            p[1].volume
        );
        assert!(p[1].torsion_span <= p[0].torsion_span, "{param}");
        assert!(p[1].so3_fraction <= p[0].so3_fraction * 1.005, "{param}");
    }
    assert!(m[4].volume < m[0].volume, "{param} changes nothing");
}

#[test]
fn tightening_a_limit_never_grows_the_workspace() {
    tightening(Param::ConeLimit, 60f64.to_radians(), 30f64.to_radians());
    tightening(Param::BaseClearance, 0.4, 0.0);
    tightening(Param::RodClearance, 0.0, 1.2);
    tightening(Param::SingularityMargin, 0.0, 0.9);
}

#[test]
fn invalid_steps_are_gaps_with_their_reason() {
    let o = options();
    let d = Design::default();
    // A crank of length 0 cannot be built; a pivot 5 below cannot reach home.
    let s = sweep(
        &d,
        &Limits::default(),
        &SweepSpec {
            param: Param::CrankLength { leg: Some(0) },
            from: 0.0,
            to: d.legs()[0].crank_length,
            steps: 2,
        },
        &o,
    )
    .unwrap();
    let gap = s.points[0].gap.as_ref().unwrap();
    assert_eq!(gap.field, "legs[0].crankLength");
    assert!(gap.reason.contains("positive"), "{}", gap.reason);
    assert!(s.points[0].metrics.is_none() && s.points[0].design.is_none());
    assert!(s.points[1].metrics.is_some() && s.points[1].gap.is_none());
    assert_eq!(s.points[1].design, Some(d.spec()));
    let far = sweep(
        &d,
        &Limits::default(),
        &SweepSpec {
            param: Param::Pivot { leg: None, axis: 2 },
            from: -5.0,
            to: -1.0,
            steps: 3,
        },
        &o,
    )
    .unwrap();
    let gap = far.points[0].gap.as_ref().unwrap();
    assert_eq!(gap.field, "legs[0]");
    assert!(gap.reason.contains("home"), "{}", gap.reason);
    assert!(far.points[2].metrics.is_some());
    // A cone of 0 is not a limit.
    let cone = sweep(
        &d,
        &Limits::default(),
        &SweepSpec {
            param: Param::ConeLimit,
            from: 0.0,
            to: 0.5,
            steps: 2,
        },
        &o,
    )
    .unwrap();
    assert_eq!(
        cone.points[0].gap.as_ref().unwrap().field,
        "limits.coneLimit"
    );
    // Errors of the sweep itself are errors.
    let bad = SweepSpec {
        param: Param::ConeLimit,
        from: f64::NAN,
        to: 0.5,
        steps: 2,
    };
    let e = sweep(&d, &Limits::default(), &bad, &o).unwrap_err();
    assert_eq!(e.field(), "from");
}

#[test]
fn jobs_over_budget_are_refused_naming_the_field() {
    let d = Design::default();
    let l = Limits::default();
    let big = SweepSpec {
        param: Param::ConeLimit,
        from: 0.5,
        to: 1.0,
        steps: 5000,
    };
    let e = sweep(&d, &l, &big, &ExploreOptions::default()).unwrap_err();
    assert!(matches!(e, VertebraError::OverBudget { .. }), "{e}");
    assert_eq!(e.field(), "steps");
    let mut fine = ExploreOptions::default();
    fine.workspace.rays = 20_000;
    let e = compare(&NamedDesign::presets(), &l, &fine).unwrap_err();
    assert_eq!(e.field(), "workspace.rays");
    let spec = OptimizeSpec {
        max_evaluations: 10_000,
        ..OptimizeSpec::new(
            vec![ParamBound {
                param: Param::ConeLimit,
                min: 0.5,
                max: 1.0,
            }],
            Metric::Volume,
        )
    };
    let e = optimize(&d, &l, &spec, &ExploreOptions::default()).unwrap_err();
    assert_eq!(e.field(), "maxEvaluations");
    // A small budget refuses even one design.
    let tiny = ExploreOptions {
        max_work: 10.0,
        ..ExploreOptions::default()
    };
    assert_eq!(
        design_metrics(&d, &l, &tiny).unwrap_err().field(),
        "maxWork"
    );
}

#[test]
fn the_optimum_is_at_least_every_start_point() {
    let d = Design::default();
    let l = Limits::default();
    let bounds = vec![
        ParamBound {
            param: Param::CrankLength { leg: None },
            min: 0.5,
            max: 1.0,
        },
        ParamBound {
            param: Param::Pivot { leg: None, axis: 2 },
            min: -1.4,
            max: -0.6,
        },
    ];
    let spec = OptimizeSpec {
        starts: 3,
        max_evaluations: 30,
        ..OptimizeSpec::new(bounds, Metric::MeanDexterity)
    };
    let o = optimize(&d, &l, &spec, &options()).unwrap();
    let best = o.metric.unwrap();
    assert_eq!(o.start_points.len(), 1 + 2 * 3);
    for s in &o.start_points {
        assert!(s.metric.unwrap_or(f64::NEG_INFINITY) <= best, "{s:?}");
    }
    assert!(o.evaluations <= 30);
    // The history never goes down and ends at the result.
    assert!(o
        .history
        .windows(2)
        .all(|p| p[1].metric.unwrap() >= p[0].metric.unwrap()));
    assert_eq!(o.history.last().unwrap().metric, o.metric);
    // The reported design is the one at the reported values, and it measures as reported.
    let (bd, bl) = vertebra::explore::candidate(
        &d,
        &l,
        &[
            (o.bounds[0].param, o.values[0]),
            (o.bounds[1].param, o.values[1]),
        ],
    )
    .unwrap();
    assert_eq!(Some(bd.spec()), o.design);
    let again = design_metrics(&bd, &bl, &options()).unwrap();
    assert_eq!(Metric::MeanDexterity.value(&again), o.metric);
    assert_eq!(o.metrics.as_ref(), Some(&again));
}

#[test]
fn every_core_gives_the_single_threaded_answer() {
    let par = options();
    let ser = ExploreOptions {
        parallel: false,
        ..par
    };
    let l = Limits::paper_prototype();
    let presets = NamedDesign::presets();
    assert_eq!(
        compare(&presets, &l, &par).unwrap().rows,
        compare(&presets, &l, &ser).unwrap().rows
    );
    let spec = SweepSpec {
        param: Param::Pivot { leg: None, axis: 0 },
        from: 0.5,
        to: 0.9,
        steps: 7,
    };
    let d = Design::default();
    assert_eq!(
        sweep(&d, &l, &spec, &par).unwrap().points,
        sweep(&d, &l, &spec, &ser).unwrap().points
    );
    let bounds = vec![ParamBound {
        param: Param::KneeConeRotation,
        min: -0.3,
        max: 0.5,
    }];
    let o = OptimizeSpec {
        max_evaluations: 16,
        ..OptimizeSpec::new(bounds, Metric::EnvelopeMargin)
    };
    let a = optimize(&d, &l, &o, &par).unwrap();
    let b = optimize(&d, &l, &o, &ser).unwrap();
    assert_eq!(a, b);
}

#[test]
fn results_serialise_with_camel_case_names() {
    let o = ExploreOptions::coarse();
    let s = sweep(
        &Design::default(),
        &Limits::default(),
        &SweepSpec {
            param: Param::Pivot {
                leg: Some(1),
                axis: 1,
            },
            from: -0.1,
            to: 0.1,
            steps: 2,
        },
        &o,
    )
    .unwrap();
    let v = serde_json::to_value(&s).unwrap();
    assert_eq!(v["spec"]["param"], "leg2.b");
    let m = &v["points"][0]["metrics"];
    for key in [
        "torsionRange",
        "volumeDeg3",
        "so3Fraction",
        "jointRangesFromHome",
        "meanDexterity",
        "minAbsDetA",
        "boundBy",
        "envelope",
    ] {
        assert!(!m[key].is_null(), "{key}");
    }
    // The options and a spec read back from JSON.
    let back: ExploreOptions = serde_json::from_value(serde_json::to_value(o).unwrap()).unwrap();
    assert_eq!(back, o);
    let spec: SweepSpec =
        serde_json::from_str(r#"{"param":"coneLimit","from":0.5,"to":0.7,"steps":3}"#).unwrap();
    assert_eq!(spec.param, Param::ConeLimit);
    assert!(
        serde_json::from_str::<SweepSpec>(r#"{"param":"x","from":0,"to":1,"steps":2}"#).is_err()
    );
}
