//! Explorations (crate::explore): one design measured, the three presets compared, a
//! 50-design sweep at 90 rays / 2°, on every core and on one.

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use vertebra::explore::{
    compare, design_metrics, envelope_margin, sweep, workspace_metrics, ExploreOptions,
    NamedDesign, Param, SweepSpec,
};
use vertebra::workspace::compute_workspace;
use vertebra::{Design, Limits, PoseChecker};

fn bench(c: &mut Criterion) {
    let (d, l) = (Design::default(), Limits::default());
    let o = ExploreOptions::default();
    let serial = ExploreOptions {
        parallel: false,
        ..o
    };
    let mut g = c.benchmark_group("explore");
    g.sample_size(10);
    g.bench_function("design_metrics_90rays_2deg", |b| {
        b.iter(|| design_metrics(black_box(&d), &l, &serial).unwrap())
    });
    // Its parts: the workspace, then the measures of it (samples, envelope).
    g.bench_function("workspace_90rays_2deg", |b| {
        b.iter(|| compute_workspace(black_box(&d), &l, &o.workspace).unwrap())
    });
    let w = compute_workspace(&d, &l, &o.workspace).unwrap();
    g.bench_function("workspace_metrics_90rays_2deg", |b| {
        b.iter(|| workspace_metrics(black_box(&d), &l, &w, o.radial_samples).unwrap())
    });
    let checker = PoseChecker::new(&d, &l);
    g.bench_function("envelope_margin", |b| {
        b.iter(|| envelope_margin(black_box(&checker)))
    });
    let presets = NamedDesign::presets();
    g.bench_function("compare_presets_parallel", |b| {
        b.iter(|| compare(black_box(&presets), &l, &o).unwrap())
    });
    let spec = SweepSpec {
        param: Param::ConeLimit,
        from: 30f64.to_radians(),
        to: 60f64.to_radians(),
        steps: 50,
    };
    g.bench_function("sweep_50_cone_limit_parallel", |b| {
        b.iter(|| sweep(black_box(&d), &l, &spec, &o).unwrap())
    });
    g.bench_function("sweep_50_cone_limit_serial", |b| {
        b.iter(|| sweep(black_box(&d), &l, &spec, &serial).unwrap())
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
