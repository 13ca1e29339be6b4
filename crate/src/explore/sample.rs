//! The measures integrated over a workspace's slices (docs/design.md, "Exploring designs"):
//! each slice is the fan of triangles (centre, b_k, b_k+1) of its rays (the paper's polar
//! cross-section, Fig. 4), slices are joined by the trapezoid rule in torsion.

use crate::design::Design;
use crate::leg::leg3_row_trig;
use crate::math;
use crate::orientation::tilt_torsion_matrix;
use crate::workspace::{Slice, Workspace};
use crate::PoseChecker;
use nalgebra::{Matrix3, Vector3};

/// What [`measure`] sums up.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Measures {
    /// ∫ dx dy dψ, rad³.
    pub volume: f64,
    /// ∫ sin|p|/|p| dx dy dψ / (8π²): the Haar fraction of SO(3).
    pub haar: f64,
    /// Weighted mean of 1/κ(J⁻¹) over the interior samples (None without valid samples).
    pub mean_dexterity: Option<f64>,
    /// Least 1/κ(J⁻¹) over the samples, boundary points and centres.
    pub min_dexterity: Option<f64>,
    /// Least |det A| over the same points.
    pub min_abs_det_a: Option<f64>,
    /// Interior samples evaluated (valid or not).
    pub samples: usize,
    /// Interior samples that are not valid poses (a slice not star-shaped from its centre).
    pub invalid_samples: usize,
}

/// Radon's degree-5 rule on a triangle: barycentric points and weights (sum 1).
fn radon() -> [([f64; 3], f64); 7] {
    let r = 15f64.sqrt();
    let (a, b) = ((6.0 - r) / 21.0, (6.0 + r) / 21.0);
    let (wa, wb) = ((155.0 - r) / 1200.0, (155.0 + r) / 1200.0);
    [
        ([1.0 / 3.0; 3], 9.0 / 40.0),
        ([a, a, 1.0 - 2.0 * a], wa),
        ([a, 1.0 - 2.0 * a, a], wa),
        ([1.0 - 2.0 * a, a, a], wa),
        ([b, b, 1.0 - 2.0 * b], wb),
        ([b, 1.0 - 2.0 * b, b], wb),
        ([1.0 - 2.0 * b, b, b], wb),
    ]
}

/// sin r / r, 1 at r = 0: the Haar density of SO(3) in the polar plane (tilt = r).
fn sinc(r: f64) -> f64 {
    if r < 1e-4 {
        1.0 - r * r / 6.0
    } else {
        math::sin(r) / r
    }
}

/// The fan triangles' signed areas T_k = ½ (b_k − c) × (b_k+1 − c) of a slice.
fn fan_areas(s: &Slice) -> Vec<f64> {
    let n = s.boundary.len();
    let c = s.center;
    (0..n)
        .map(|k| {
            let (p, q) = (&s.boundary[k], &s.boundary[(k + 1) % n]);
            0.5 * ((p.x - c[0]) * (q.y - c[1]) - (p.y - c[1]) * (q.x - c[0]))
        })
        .collect()
}

/// ∫ sin|p|/|p| dA over the fan of a slice, Radon's rule on each triangle.
fn haar_area(s: &Slice, areas: &[f64]) -> f64 {
    let n = s.boundary.len();
    let c = s.center;
    let rule = radon();
    (0..n)
        .map(|k| {
            let (p, q) = (&s.boundary[k], &s.boundary[(k + 1) % n]);
            let mean: f64 = rule
                .iter()
                .map(|(l, w)| {
                    let x = l[0] * c[0] + l[1] * p.x + l[2] * q.x;
                    let y = l[0] * c[1] + l[1] * p.y + l[2] * q.y;
                    w * sinc(math::hypot(x, y))
                })
                .sum();
            areas[k] * mean
        })
        .sum()
}

/// The trapezoid weights in torsion of `n` slices `step` apart (1 for a lone slice, which
/// then has no volume but still its samples).
fn torsion_weights(n: usize, step: f64) -> Vec<f64> {
    (0..n)
        .map(|i| match n {
            1 => 1.0,
            _ if i == 0 || i == n - 1 => 0.5 * step,
            _ => step,
        })
        .collect()
}

/// The smallest and largest eigenvalues of the symmetric positive semi-definite JᵀJ, from its
/// invariants e1 = ‖J‖²_F, e2 = Σ λ_i λ_j, e3 = det² J: the largest by the trigonometric
/// solution of the characteristic cubic (accurate relative to itself), then the other two
/// from λ2 λ3 = e3/λ1 and λ2 + λ3 = (e2 − e3/λ1)/λ1 (sums of positive terms, no cancellation),
/// the smallest as e3/(λ1 λ2): accurate however ill-conditioned J is.
fn extreme_eigenvalues(j: &Matrix3<f64>, det: f64) -> (f64, f64) {
    let m = j.transpose() * j;
    let e1 = m.trace();
    let e3 = det * det;
    let e2 = m[(0, 0)] * m[(1, 1)] - m[(0, 1)] * m[(1, 0)] + m[(0, 0)] * m[(2, 2)]
        - m[(0, 2)] * m[(2, 0)]
        + m[(1, 1)] * m[(2, 2)]
        - m[(1, 2)] * m[(2, 1)];
    let q = e1 / 3.0;
    let off = m[(0, 1)].powi(2) + m[(0, 2)].powi(2) + m[(1, 2)].powi(2);
    let p2 =
        (m[(0, 0)] - q).powi(2) + (m[(1, 1)] - q).powi(2) + (m[(2, 2)] - q).powi(2) + 2.0 * off;
    let l1 = if p2 <= 0.0 {
        q
    } else {
        let p = (p2 / 6.0).sqrt();
        let b = (m - Matrix3::identity() * q) / p;
        let r = (b.determinant() / 2.0).clamp(-1.0, 1.0);
        q + 2.0 * p * math::cos(math::acos(r) / 3.0)
    };
    if !(l1 > 0.0) {
        return (0.0, 0.0);
    }
    let prod = e3 / l1;
    let sum = ((e2 - prod) / l1).max(0.0);
    let l2 = 0.5 * (sum + (sum * sum - 4.0 * prod).max(0.0).sqrt());
    let l3 = if l2 > 0.0 { prod / l2 } else { 0.0 };
    (l3.max(0.0), l1)
}

/// 1/κ(J⁻¹) (2-norm, √(λ_min/λ_max) of J⁻ᵀJ⁻¹) and |det A| of the polar point (x, y) of the
/// plane whose torsion has sine and cosine `torsion_sc` when it is a valid pose in the home
/// working mode: the rotation as the workspace's inner loop builds it (one `sin_cos`), A and
/// B of Eqs. (7)–(9) (docs/design.md's corrected third rows) from the joints' cosines and sines.
pub(crate) fn dexterity(
    design: &Design,
    checker: &PoseChecker,
    x: f64,
    y: f64,
    torsion_sc: (f64, f64),
) -> Option<(f64, f64)> {
    let tilt = (x * x + y * y).sqrt();
    let (ca, sa) = if tilt > 0.0 {
        (x / tilt, y / tilt)
    } else {
        (1.0, 0.0)
    };
    let (st, ct) = math::sincos(tilt);
    let (s_tor, c_tor) = torsion_sc;
    let (cg, sg) = (c_tor * ca + s_tor * sa, s_tor * ca - c_tor * sa);
    let m = tilt_torsion_matrix((ca, sa), (ct, st), (cg, sg)) * design.home_rotation().matrix();
    let e = checker.evaluate_home::<false>(&m);
    if !e.evaluation.violations.is_empty() {
        return None;
    }
    let jt = e.joints?;
    let mut rows = [Vector3::zeros(); 3];
    let mut b = Vector3::zeros();
    for (i, leg) in design.legs().iter().enumerate() {
        let l = leg.crank_length * (jt.cos[i] * leg.crank + jt.sin[i] * design.crank_normal(i));
        let knee = leg.pivot + l;
        let tip = leg.platform_radius * Vector3::new(m[(0, i)], m[(1, i)], m[(2, i)]);
        let r = tip - knee;
        rows[i] = tip.cross(&r);
        b[i] = leg.axis.cross(&l).dot(&r);
    }
    let (w, cos_pitch) = leg3_row_trig(&m, jt.cos[2], jt.sin[2]);
    rows[2] = w;
    b[2] = cos_pitch;
    let a = Matrix3::from_rows(&[
        rows[0].transpose(),
        rows[1].transpose(),
        rows[2].transpose(),
    ]);
    let det_a = a.determinant();
    let inv_kappa = if b.x != 0.0 && b.y != 0.0 && b.z != 0.0 {
        let j_inv = Matrix3::from_diagonal(&Vector3::new(1.0 / b.x, 1.0 / b.y, 1.0 / b.z)) * a;
        let (lo, hi) = extreme_eigenvalues(&j_inv, det_a / (b.x * b.y * b.z));
        (lo / hi).sqrt()
    } else {
        0.0
    };
    Some((inv_kappa, det_a.abs()))
}

/// The measures of `w` (computed for `design` with the limits of `checker`): per slice the fan
/// areas and their Haar integrals; 1/κ(J⁻¹) and |det A| at `radial` interior samples per ray,
/// c + s (b_k − c) at s = (j − ½)/radial, j = 1 … radial, weighted by s times the ray's sector
/// (½ (T_k−1 + T_k)) times the slice's torsion weight (a midpoint rule of the fan in polar
/// coordinates about the centre), and at every boundary point and centre for the minima.
pub(crate) fn measure(
    design: &Design,
    checker: &PoseChecker,
    w: &Workspace,
    radial: usize,
) -> Measures {
    let weights = torsion_weights(w.slices.len(), w.options.torsion_step);
    let mut m = Measures {
        volume: 0.0,
        haar: 0.0,
        mean_dexterity: None,
        min_dexterity: None,
        min_abs_det_a: None,
        samples: 0,
        invalid_samples: 0,
    };
    let (mut sum, mut total) = (0.0, 0.0);
    let least = |m: &mut Measures, (k, d): (f64, f64)| {
        m.min_dexterity = Some(m.min_dexterity.map_or(k, |x: f64| x.min(k)));
        m.min_abs_det_a = Some(m.min_abs_det_a.map_or(d, |x: f64| x.min(d)));
    };
    let lone = w.slices.len() == 1;
    for (s, &wt) in w.slices.iter().zip(&weights) {
        let areas = fan_areas(s);
        let area: f64 = areas.iter().sum();
        if !lone {
            m.volume += wt * area;
            m.haar += wt * haar_area(s, &areas);
        }
        let n = s.boundary.len();
        let c = s.center;
        let sc = math::sincos(s.torsion);
        if let Some(v) = dexterity(design, checker, c[0], c[1], sc) {
            least(&mut m, v);
        }
        for (k, p) in s.boundary.iter().enumerate() {
            if let Some(v) = dexterity(design, checker, p.x, p.y, sc) {
                least(&mut m, v);
            }
            let sector = 0.5 * (areas[(k + n - 1) % n] + areas[k]);
            for j in 0..radial {
                let f = (j as f64 + 0.5) / radial as f64;
                let (x, y) = (c[0] + f * (p.x - c[0]), c[1] + f * (p.y - c[1]));
                m.samples += 1;
                match dexterity(design, checker, x, y, sc) {
                    Some(v) => {
                        let weight = wt * sector.max(0.0) * f;
                        sum += weight * v.0;
                        total += weight;
                        least(&mut m, v);
                    }
                    None => m.invalid_samples += 1,
                }
            }
        }
    }
    m.haar /= 8.0 * std::f64::consts::PI * std::f64::consts::PI;
    m.mean_dexterity = (total > 0.0).then(|| sum / total);
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The fast path agrees with `jacobians` (nalgebra's SVD) on random valid poses of every
    /// preset, near-singular ones included.
    #[test]
    fn dexterity_agrees_with_jacobians() {
        use crate::{jacobians, Limits, Preset, TiltTorsion};
        let mut rnd = crate::test_rng::uniform(0x9e37_79b9_7f4a_7c15_u64);
        // No margin: poses close to det A = 0 and to cos pitch = 0 are valid.
        let limits = Limits {
            singularity_margin: 0.0,
            cone_limit: std::f64::consts::PI,
            base_clearance: 10.0,
            rod_clearance: 0.0,
            ..Limits::default()
        };
        let mut valid = 0;
        let mut least = f64::INFINITY;
        for preset in Preset::ALL {
            let d = Design::preset(preset);
            let checker = PoseChecker::new(&d, &limits);
            for _ in 0..4000 {
                let torsion = (rnd() - 0.5) * 3.0;
                let (x, y) = ((rnd() - 0.5) * 3.0, (rnd() - 0.5) * 3.0);
                let Some((k, det)) = dexterity(&d, &checker, x, y, math::sincos(torsion)) else {
                    continue;
                };
                let r = TiltTorsion::from_polar(x, y, torsion).to_rotation(&d.home_rotation());
                let (theta, v) = checker.inverse_home(&r);
                assert!(v.is_empty());
                let j = jacobians(&d, &r, theta.unwrap(), 0.0);
                let want = 1.0 / j.cond_j_inv;
                assert!(
                    (k - want).abs() <= 1e-9 * want.max(1e-3),
                    "{preset}: {k} vs {want}"
                );
                assert!((det - j.det_a.abs()).abs() < 1e-12, "{det} vs {}", j.det_a);
                valid += 1;
                least = least.min(want);
            }
        }
        assert!(
            valid > 1000 && least < 1e-2,
            "{valid} valid, least 1/κ {least}"
        );
    }

    #[test]
    fn radon_integrates_quintics_exactly() {
        // ∫ x⁵ over the triangle (0,0), (1,0), (0,1) is 5! 0! 0! · 2 / 7! · ½ · 2 = 1/42.
        let rule = radon();
        let approx: f64 = rule.iter().map(|(l, w)| w * l[1].powi(5)).sum::<f64>() * 0.5;
        assert!((approx - 1.0 / 42.0).abs() < 1e-15);
        assert!((rule.iter().map(|r| r.1).sum::<f64>() - 1.0).abs() < 1e-15);
    }

    #[test]
    fn the_haar_density_integrates_to_one_over_so3() {
        // A disc of radius π in every torsion plane over 2π of torsion: the whole SO(3).
        let n = 720;
        let rule = radon();
        let mut disc = 0.0;
        for k in 0..n {
            let (a0, a1) = (
                2.0 * std::f64::consts::PI * k as f64 / n as f64,
                2.0 * std::f64::consts::PI * (k + 1) as f64 / n as f64,
            );
            // Radial strips keep the triangles small where sin r / r curves.
            let strips = 64;
            for j in 0..strips {
                let (r0, r1) = (
                    std::f64::consts::PI * j as f64 / strips as f64,
                    std::f64::consts::PI * (j + 1) as f64 / strips as f64,
                );
                let pts = [
                    [r0 * math::cos(a0), r0 * math::sin(a0)],
                    [r1 * math::cos(a0), r1 * math::sin(a0)],
                    [r1 * math::cos(a1), r1 * math::sin(a1)],
                    [r0 * math::cos(a1), r0 * math::sin(a1)],
                ];
                for tri in [[0, 1, 2], [0, 2, 3]] {
                    let [p, q, r] = tri.map(|i| pts[i]);
                    let area =
                        0.5 * ((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0]));
                    let mean: f64 = rule
                        .iter()
                        .map(|(l, w)| {
                            let x = l[0] * p[0] + l[1] * q[0] + l[2] * r[0];
                            let y = l[0] * p[1] + l[1] * q[1] + l[2] * r[1];
                            w * sinc(math::hypot(x, y))
                        })
                        .sum();
                    disc += area * mean;
                }
            }
        }
        // ∫ over the disc = 2π ∫₀^π sin r dr = 4π; times 2π of torsion over 8π².
        let fraction = disc * 2.0 * std::f64::consts::PI / (8.0 * std::f64::consts::PI.powi(2));
        assert!((fraction - 1.0).abs() < 1e-4, "{fraction}");
    }
}
