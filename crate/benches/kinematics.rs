//! One pose: inverse kinematics plus every constraint check (issue 2's target: ≤ 100 ns), and the
//! other per-pose operations for comparison.

// criterion is a native-only dev-dependency: on wasm32 this bench is an empty program.
#[cfg(target_arch = "wasm32")]
fn main() {}

#[cfg(not(target_arch = "wasm32"))]
criterion::criterion_main!(native::benches);

#[cfg(not(target_arch = "wasm32"))]
mod native {
    use criterion::{criterion_group, Criterion};
    use std::hint::black_box;
    use vertebra::{
        direct_kinematics, inverse_kinematics, jacobians, Design, Limits, PoseChecker, Rotation,
        TiltTorsion,
    };

    fn rotations(design: &Design) -> Vec<Rotation> {
        (0..64)
            .map(|k| {
                let k = k as f64;
                TiltTorsion::new(k * 0.7, 0.01 * k % 0.5, (k * 0.013) % 0.3 - 0.15)
                    .to_rotation(&design.home_rotation())
            })
            .collect()
    }

    fn bench(c: &mut Criterion) {
        let design = Design::default();
        let limits = Limits::default();
        let checker = PoseChecker::new(&design, &limits);
        let poses = rotations(&design);
        let mut i = 0;
        let mut next = || {
            i = (i + 1) % poses.len();
            &poses[i]
        };
        c.bench_function("inverse_home_and_all_checks", |b| {
            b.iter(|| checker.inverse_home(black_box(next())))
        });
        c.bench_function("inverse_kinematics_all_four_solutions", |b| {
            b.iter(|| inverse_kinematics(&design, &limits, black_box(next())))
        });
        let theta = design.home_theta();
        c.bench_function("direct_kinematics_all_four_solutions", |b| {
            b.iter(|| direct_kinematics(&design, &limits, black_box([0.1, 0.2, theta[2]])))
        });
        c.bench_function("jacobians_with_condition_numbers", |b| {
            b.iter(|| jacobians(&design, black_box(next()), theta, 0.05))
        });
    }

    criterion_group!(benches, bench);
}
