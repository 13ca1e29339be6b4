//! The pose check's fast paths (constraints written in each leg's crank frame, the rod–rod
//! early-out of the verdict-only check) against a reference written straight from the
//! definitions of docs/design.md, "Mechanical constraints": the knee cone axis of Fig. 16, the
//! cross products of the working mode and of det A, the exact segment distance. Verdicts must
//! be identical and slacks equal to rounding, on random poses of every preset, in and out of
//! the home working mode, under default and tight limits.

// `!(x >= limit)` on purpose, as in the core: a NaN counts as broken.
#![allow(clippy::neg_cmp_op_on_partial_ord)]

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use vertebra::{
    check_pose, inverse_kinematics, segment_distance_sq, Constraint, Design, Limits, PoseChecker,
    Preset, Rotation, TiltTorsion, Violations, WORKING_MODE_EPS,
};

/// Every constraint's slack from the definitions (NaN for the legs' reach, which needs the
/// inverse), for joints that close the legs at `r`.
fn reference(d: &Design, l: &Limits, r: &Rotation, theta: [f64; 3]) -> [f64; 13] {
    let checker = PoseChecker::new(d, l);
    let states = d.leg_states(r, theta);
    let m = r.matrix();
    let z_m = m.column(2).into_owned();
    let mut slack = [f64::NAN; 13];
    for (i, s) in states.iter().enumerate() {
        let leg = d.legs()[i];
        let rho = leg.rod_length;
        let base = 2 + 4 * i;
        slack[base] = leg.axis.cross(&s.l).dot(&s.r) / (leg.crank_length * rho);
        slack[base + 1] = checker.knee_cone_axis(i, s.l).dot(&s.r) / rho - l.cone_limit.cos();
        slack[base + 2] = s.r.dot(&z_m) / rho - l.cone_limit.cos();
        slack[base + 3] = theta[i].sin() + l.base_clearance / leg.crank_length;
    }
    let (sy, cy) = theta[2].sin_cos();
    let sp = -m[(2, 0)];
    let cp = cy * m[(0, 0)] + sy * m[(1, 0)];
    let w = nalgebra::Vector3::new(cy * sp, sy * sp, cp);
    slack[10] = cp - l.singularity_margin;
    let [l1, l2] = d.legs();
    let a1 = states[0].tip.cross(&states[0].r);
    let a2 = states[1].tip.cross(&states[1].r);
    let det = a1.dot(&a2.cross(&w))
        / (l1.platform_radius * l1.rod_length * l2.platform_radius * l2.rod_length);
    slack[11] = det * d.home_det_a_sign() - l.singularity_margin;
    let gap = segment_distance_sq(states[0].knee, states[0].tip, states[1].knee, states[1].tip);
    slack[12] = gap.sqrt() - l.rod_clearance;
    slack
}

/// The verdicts of reference slacks.
fn verdicts(slack: &[f64; 13]) -> Violations {
    let mut v = Violations::EMPTY;
    for c in Constraint::ALL {
        let s = slack[c.code() as usize];
        let broken = match c {
            Constraint::UnreachableLeg1 | Constraint::UnreachableLeg2 => false,
            Constraint::WorkingModeLeg1 | Constraint::WorkingModeLeg2 => !(s > WORKING_MODE_EPS),
            _ => !(s >= 0.0),
        };
        if broken {
            v = v.with(c);
        }
    }
    v
}

/// True when some slack is so close to its threshold that rounding may decide the verdict.
fn borderline(slack: &[f64; 13]) -> bool {
    (2..13).any(|k| {
        let t = if k == 2 || k == 6 {
            WORKING_MODE_EPS
        } else {
            0.0
        };
        (slack[k] - t).abs() < 1e-9
    })
}

fn xorshift(mut seed: u64) -> impl FnMut() -> f64 {
    move || {
        seed ^= seed << 13;
        seed ^= seed >> 7;
        seed ^= seed << 17;
        (seed >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[test]
fn the_fast_checks_agree_with_the_definitions() {
    let mut rnd = xorshift(0x9e37_79b9_7f4a_7c15);
    let tight = Limits {
        rod_clearance: 0.9,
        cone_limit: 0.5,
        base_clearance: 0.05,
        ..Limits::default()
    };
    let (mut compared, mut valid, mut rods_near, mut other_modes) = (0, 0, 0, 0);
    for preset in Preset::ALL {
        let d = Design::preset(preset);
        for limits in [Limits::default(), tight, Limits::paper_prototype()] {
            let checker = PoseChecker::new(&d, &limits);
            for _ in 0..1500 {
                let tt = TiltTorsion::new((rnd() - 0.5) * 6.0, rnd() * 0.7, (rnd() - 0.5) * 1.6);
                let r = tt.to_rotation(&d.home_rotation());
                let solutions = inverse_kinematics(&d, &limits, &r).unwrap();
                for (k, s) in solutions.iter().enumerate() {
                    let slack = reference(&d, &limits, &r, s.theta);
                    if borderline(&slack) {
                        continue;
                    }
                    compared += 1;
                    other_modes += usize::from(k > 0);
                    let expected = verdicts(&slack);
                    assert_eq!(s.violations, expected, "{preset} {tt:?} solution {k}");
                    assert_eq!(check_pose(&d, &limits, &r, s.theta), expected);
                    valid += usize::from(expected.is_empty());
                    rods_near += usize::from(slack[12] < 0.2);
                    if k == 0 {
                        // The home working mode: the fast inverse and its exact slacks.
                        let (theta, v) = checker.inverse_home(&r);
                        assert_eq!(v, expected, "{preset} {tt:?}");
                        let t = theta.unwrap();
                        assert!((0..3).all(|j| (t[j] - s.theta[j]).abs() < 1e-12));
                        let e = checker.evaluate_home::<true>(r.matrix()).evaluation;
                        assert_eq!(e.violations, expected);
                        for c in &Constraint::ALL[2..] {
                            let k = c.code() as usize;
                            assert!(
                                (e.slacks[k] - slack[k]).abs() < 1e-12,
                                "{preset} {tt:?} {c}: {} vs {}",
                                e.slacks[k],
                                slack[k]
                            );
                        }
                    }
                }
            }
        }
    }
    assert!(compared > 20_000, "{compared} compared");
    assert!(valid > 2_000, "{valid} valid");
    assert!(rods_near > 500, "{rods_near} with rods near each other");
    assert!(other_modes > 5_000, "{other_modes} in other working modes");
}
