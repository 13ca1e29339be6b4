//! Polygon geometry of a slice: where a ray crosses a polygon (the warm starts' extrapolated
//! boundaries) and a polygon's area centroid (the paper's "geometric center", the next
//! slice's centre).

use super::BoundaryPoint;

/// Whether num/denom (denom ≠ 0) lies in [0, 1], without the division: 0 ≤ num ≤ denom (or
/// denom ≤ num ≤ 0). The exact quotient's verdict, and the rounded quotient's too (an exact
/// quotient past 1 is past it by more than half an ulp of 1, so it does not round to 1) but
/// where that underflows to −0 (|num| below 1e-300 or so: a polygon vertex at the centre);
/// NaN is in neither.
#[inline(always)]
fn unit_quotient(num: f64, denom: f64) -> bool {
    if denom > 0.0 {
        0.0 <= num && num <= denom
    } else {
        denom <= num && num <= 0.0
    }
}

/// Where the ray from `c` along `d` crosses the closed polygon `poly`, searching the edges
/// outward from edge `k` (the ray's own index, where it crosses when the centre has moved
/// little); None if it crosses none.
pub(crate) fn ray_polygon(c: [f64; 2], d: [f64; 2], poly: &[[f64; 2]], k: usize) -> Option<f64> {
    let n = poly.len();
    let cross = |a: [f64; 2], b: [f64; 2]| a[0] * b[1] - a[1] * b[0];
    // j < 2n: one subtraction instead of a division.
    let wrap = |j: usize| if j >= n { j - n } else { j };
    let edge = |j: usize| {
        let j = wrap(j);
        let p = poly[j];
        let q = poly[wrap(j + 1)];
        let e = [q[0] - p[0], q[1] - p[1]];
        let denom = cross(d, e);
        if denom == 0.0 {
            return None;
        }
        let w = [p[0] - c[0], p[1] - c[1]];
        // The edge parameter first: most edges tried miss, and need no ray distance.
        if !unit_quotient(cross(w, d), denom) {
            return None;
        }
        let t = cross(w, e) / denom;
        (t >= 0.0).then_some(t)
    };
    (0..n.div_ceil(2)).find_map(|i| edge(k + i).or_else(|| edge(k + n - 1 - i)))
}

/// Area and area centroid of the polygon (x_k, y_k) (shoelace); the vertex mean when the area
/// is zero.
pub(crate) fn area_centroid(points: &[BoundaryPoint]) -> (f64, [f64; 2]) {
    let n = points.len();
    let (mut a2, mut cx, mut cy) = (0.0, 0.0, 0.0);
    for k in 0..n {
        let p = &points[k];
        let q = &points[(k + 1) % n];
        let cross = p.x * q.y - q.x * p.y;
        a2 += cross;
        cx += (p.x + q.x) * cross;
        cy += (p.y + q.y) * cross;
    }
    if a2.abs() > 1e-300 && n >= 3 {
        (0.5 * a2, [cx / (3.0 * a2), cy / (3.0 * a2)])
    } else {
        let m = n.max(1) as f64;
        let sx: f64 = points.iter().map(|p| p.x).sum();
        let sy: f64 = points.iter().map(|p| p.y).sum();
        (0.0, [sx / m, sy / m])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The division-free test gives the rounded quotient's verdict, on random pairs and on
    /// neighbours of 0 and of denom (where the quotient rounds to 1 or just past it); where
    /// the quotient underflows to zero, the exact quotient's (in [0, 1] when num and denom
    /// have the same sign).
    #[test]
    fn unit_quotient_is_the_rounded_quotients_verdict() {
        let mut rnd = crate::test_rng::uniform(0x2545_f491_4f6c_dd1d_u64);
        let up = |x: f64| f64::from_bits(x.to_bits() + 1);
        let down = |x: f64| f64::from_bits(x.to_bits() - 1);
        let mut cases = vec![(f64::NAN, 1.0), (1.0, f64::NAN), (-0.0, 1.0), (0.0, -1.0)];
        for _ in 0..200_000 {
            let denom = (rnd() - 0.5) * 10f64.powi((rnd() * 12.0) as i32 - 6);
            let num = (rnd() - 0.25) * 1.5 * denom;
            cases.push((num, denom));
            // Neighbours of denom (in both directions from zero) and of zero.
            let d = denom.abs();
            for n in [up(d), d, down(d), f64::MIN_POSITIVE, 5e-324] {
                cases.push((n.copysign(denom), denom));
                cases.push((-n.copysign(denom), denom));
            }
        }
        for (num, denom) in cases {
            if denom == 0.0 {
                continue;
            }
            let s = num / denom;
            let want = if s == 0.0 && num != 0.0 {
                (num > 0.0) == (denom > 0.0)
            } else {
                (0.0..=1.0).contains(&s)
            };
            assert_eq!(
                unit_quotient(num, denom),
                want,
                "{num:e} / {denom:e} = {s:e}"
            );
        }
    }

    /// A ray from inside a square crosses it where the geometry says, from any starting edge.
    #[test]
    fn ray_crosses_a_square() {
        let square = [[1.0, -1.0], [1.0, 1.0], [-1.0, 1.0], [-1.0, -1.0]];
        let c = [0.25, 0.5];
        for (d, want) in [([1.0, 0.0], 0.75), ([0.0, 1.0], 0.5), ([-1.0, 0.0], 1.25)] {
            for k in 0..4 {
                let t = ray_polygon(c, d, &square, k).unwrap();
                assert!((t - want).abs() < 1e-15, "{d:?} from edge {k}: {t}");
            }
        }
        // Parallel to no edge it still crosses exactly one.
        let s = std::f64::consts::FRAC_1_SQRT_2;
        let t = ray_polygon([0.0, 0.0], [s, s], &square, 2).unwrap();
        assert!((t - std::f64::consts::SQRT_2).abs() < 1e-15);
        // From outside, pointing away: none.
        assert_eq!(ray_polygon([3.0, 0.0], [1.0, 0.0], &square, 0), None);
    }
}
