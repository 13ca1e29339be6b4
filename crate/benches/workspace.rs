//! The workspace at the paper's resolution (1° torsion step, 360 rays, 0.01° tolerance; issue
//! 3's targets: the whole sweep ≤ 25 ms single-threaded native, one slice ≤ 1 ms; issue 14's:
//! ≤ 10 ms), with and without the star-shape scan, plus one cold slice (what the page
//! recomputes while a torsion slider moves), the two meshes and a torsion map. Instruction
//! counts, steadier on a busy machine: `valgrind --tool=callgrind` on the `workspace_loop`
//! example.

#[cfg(not(target_arch = "wasm32"))]
mod native {
    use criterion::{criterion_group, Criterion};
    use std::hint::black_box;
    use vertebra::workspace::{
        compute_slice, compute_workspace, joint_surface, torsion_map, workspace_surface,
        MapOptions, WorkspaceOptions,
    };
    use vertebra::{Design, Limits};

    fn bench(c: &mut Criterion) {
        let design = Design::default();
        let paper = WorkspaceOptions::default();
        let no_scan = WorkspaceOptions {
            star_scan_step: 0.0,
            ..paper
        };
        let mut g = c.benchmark_group("workspace");
        g.sample_size(20);
        for (name, limits) in [
            ("default", Limits::default()),
            ("paper_prototype", Limits::paper_prototype()),
        ] {
            g.bench_function(format!("{name}_limits/paper_resolution"), |b| {
                b.iter(|| compute_workspace(&design, &limits, black_box(&paper)).unwrap())
            });
            g.bench_function(format!("{name}_limits/paper_resolution_no_scan"), |b| {
                b.iter(|| compute_workspace(&design, &limits, black_box(&no_scan)).unwrap())
            });
        }
        g.finish();

        let limits = Limits::default();
        let mut g = c.benchmark_group("slice");
        for (name, o) in [("cold", paper), ("cold_no_scan", no_scan)] {
            g.bench_function(name, |b| {
                b.iter(|| compute_slice(&design, &limits, black_box(0.1), [0.0, 0.0], &o).unwrap())
            });
        }
        g.finish();

        let w = compute_workspace(&design, &limits, &paper).unwrap();
        c.bench_function("mesh/workspace_surface", |b| {
            b.iter(|| workspace_surface(black_box(&w)))
        });
        c.bench_function("mesh/joint_surface", |b| {
            b.iter(|| joint_surface(black_box(&w)))
        });
        let grid = MapOptions::default();
        c.bench_function("map/101x101", |b| {
            b.iter(|| torsion_map(&design, &limits, black_box(0.1), &grid).unwrap())
        });
    }

    criterion_group!(benches, bench);
}

#[cfg(not(target_arch = "wasm32"))]
criterion::criterion_main!(native::benches);

#[cfg(target_arch = "wasm32")]
fn main() {}
