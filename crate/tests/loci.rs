//! Singularity loci (`singular_loci`): every locus point really is singular.
#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use vertebra::workspace::{singular_loci, MapOptions};
use vertebra::{Design, Limits, PoseChecker, Preset, TiltTorsion, YawPitchRoll};

/// |B_ii| / (L_i ρ_i) of leg `i` at the polar point `p`, at the merged root (the closed form
/// with k/n clamped to ±1), and how far the rod is from closing.
fn serial_measure(d: &Design, i: usize, torsion: f64, p: [f64; 2]) -> (f64, f64) {
    let r = TiltTorsion::from_polar(p[0], p[1], torsion).to_rotation(&d.home_rotation());
    let leg = d.legs()[i];
    let c = d.platform_point(i, &r);
    let dv = c - leg.pivot;
    let normal = leg.axis.cross(&leg.crank);
    let (a, b) = (dv.dot(&leg.crank), dv.dot(&normal));
    let l = leg.crank_length;
    let k = (dv.norm_squared() + l * l - leg.rod_length * leg.rod_length) / (2.0 * l);
    let q = (k / a.hypot(b)).clamp(-1.0, 1.0);
    let theta = b.atan2(a) - q.acos();
    let knee = d.knee(i, theta);
    let rod = c - knee;
    let b_ii = leg.axis.cross(&(knee - leg.pivot)).dot(&rod) / (l * leg.rod_length);
    (b_ii, (rod.norm() - leg.rod_length).abs())
}

#[test]
fn locus_points_are_singular() {
    let limits = Limits::default();
    let margin = limits.singularity_margin;
    let grid = MapOptions {
        resolution: 61,
        extent: 100f64.to_radians(),
        center: [0.0, 0.0],
        ..Default::default()
    };
    let mut counts = [0usize; 3];
    for preset in Preset::ALL {
        let d = Design::preset(preset);
        let checker = PoseChecker::new(&d, &limits);
        for torsion_deg in [-60.0, -20.0, 0.0, 35.0] {
            let torsion = f64::to_radians(torsion_deg);
            let loci = singular_loci(&d, &limits, torsion, &grid).unwrap();
            for (i, lines) in loci.det_b.iter().enumerate() {
                for p in lines.iter().flatten() {
                    let (b_ii, gap) = serial_measure(&d, i, torsion, *p);
                    assert!(
                        b_ii.abs() < margin && gap < 1e-6,
                        "{preset} leg {i} at {p:?}: B_ii {b_ii}, gap {gap}"
                    );
                    counts[1] += 1;
                }
            }
            for p in loci.det_a.iter().flatten() {
                let r =
                    TiltTorsion::from_polar(p[0], p[1], torsion).to_rotation(&d.home_rotation());
                let theta = checker
                    .inverse_home(&r)
                    .0
                    .expect("det A loci lie where both legs reach");
                let det = vertebra::jacobians(&d, &r, theta, margin).det_a;
                assert!(det.abs() < margin, "{preset} det A {det} at {p:?}");
                counts[0] += 1;
            }
            for p in &loci.cos_pitch {
                let r =
                    TiltTorsion::from_polar(p[0], p[1], torsion).to_rotation(&d.home_rotation());
                let pitch = YawPitchRoll::from_rotation(&r).pitch;
                assert!(pitch.cos().abs() < 1e-9, "{preset} cos pitch at {p:?}");
                counts[2] += 1;
            }
        }
    }
    eprintln!(
        "locus points checked: det A {}, det B {}, cos pitch {}",
        counts[0], counts[1], counts[2]
    );
    assert!(counts.iter().all(|&c| c > 0), "{counts:?}");
}

#[test]
fn polylines_are_chained_and_a_small_grid_around_home_has_none() {
    let d = Design::default();
    let l = Limits::default();
    let far = MapOptions {
        resolution: 81,
        extent: 100f64.to_radians(),
        center: [0.0, 0.0],
        ..Default::default()
    };
    let loci = singular_loci(&d, &l, 0.0, &far).unwrap();
    // Chained: some polyline has more than two points, and consecutive points are about one
    // cell apart at most.
    let h = 2.0 * far.extent / far.resolution as f64;
    let all: Vec<&Vec<[f64; 2]>> = loci
        .det_a
        .iter()
        .chain(loci.det_b.iter().flatten())
        .collect();
    assert!(all.iter().any(|p| p.len() > 2));
    for line in &all {
        for w in line.windows(2) {
            let step = (w[1][0] - w[0][0]).hypot(w[1][1] - w[0][1]);
            assert!(step <= 1.5 * h, "step {step} > cell {h}");
        }
    }
    let near = MapOptions {
        resolution: 21,
        extent: 10f64.to_radians(),
        center: [0.0, 0.0],
        ..Default::default()
    };
    let none = singular_loci(&d, &l, 0.0, &near).unwrap();
    assert!(none.det_a.is_empty() && none.det_b_is_empty());
}

#[test]
fn bad_input_names_the_field() {
    let d = Design::default();
    let l = Limits::default();
    assert_eq!(
        singular_loci(&d, &l, f64::NAN, &MapOptions::default())
            .unwrap_err()
            .field(),
        "torsion"
    );
    let bad = Limits {
        knee_cone_rotation: 4.0,
        ..l
    };
    assert_eq!(
        singular_loci(&d, &bad, 0.0, &MapOptions::default())
            .unwrap_err()
            .field(),
        "limits.kneeConeRotation"
    );
}
