//! atan2 of N pairs at once, bit for bit [`crate::math::atan2`] (the `libm` crate's, a port of
//! musl's, itself FreeBSD's): the same reduction of |y/x| to one of five intervals, its
//! division and polynomial in [`super::Lanes`], and the quadrant's correction lane by lane.
//! Pairs outside the common path (a zero, an infinity or a NaN, x = 1, |y/x| under 2^-27 or
//! past 2^60) take the scalar function. The workspace turns every boundary point's joints
//! and azimuth into angles this way (docs/design.md, "Workspace").

use super::{LaneMask, Lanes};
use crate::math;

// libm's constants, digit for digit (the test checks every result against libm's, bit for
// bit).
use std::f64::consts::{FRAC_PI_2, FRAC_PI_4, PI};
#[allow(clippy::excessive_precision)]
const PI_LO: f64 = 1.224_646_799_147_353_177_2e-16;

/// atan of 0.5, 1, 1.5 and ∞, high and low parts.
#[allow(clippy::excessive_precision)]
const ATANHI: [f64; 4] = [
    4.636_476_090_008_060_935_15e-1,
    FRAC_PI_4,
    9.827_937_232_473_290_540_82e-1,
    FRAC_PI_2,
];
#[allow(clippy::excessive_precision)]
const ATANLO: [f64; 4] = [
    2.269_877_745_296_168_709_24e-17,
    3.061_616_997_868_383_017_93e-17,
    1.390_331_103_123_099_845_16e-17,
    6.123_233_995_736_766_035_87e-17,
];
#[allow(clippy::excessive_precision)]
const AT: [f64; 11] = [
    3.333_333_333_333_293_180_27e-1,
    -1.999_999_999_987_648_324_76e-1,
    1.428_571_427_250_346_637_11e-1,
    -1.111_111_040_546_235_578_80e-1,
    9.090_887_133_436_506_561_96e-2,
    -7.691_876_205_044_829_994_95e-2,
    6.661_073_137_387_531_206_69e-2,
    -5.833_570_133_790_573_486_45e-2,
    4.976_877_994_615_932_360_17e-2,
    -3.653_157_274_421_691_552_70e-2,
    1.628_582_011_536_578_236_23e-2,
];

/// `out[i] = atan2(y[i], x[i])` for every i, `L::N` at a time.
#[cfg_attr(not(target_arch = "wasm32"), inline(always))]
pub(crate) fn atan2_all<L: Lanes>(y: &[f64], x: &[f64], out: &mut [f64]) {
    let n = y.len().min(x.len()).min(out.len());
    let mut i = 0;
    // In wasm the lanes are the scalar code: libm's own function is as fast there.
    if cfg!(target_arch = "wasm32") {
        i = n - n % L::N;
        for j in 0..i {
            out[j] = math::atan2(y[j], x[j]);
        }
    }
    while i + L::N <= n {
        atan2_lanes::<L>(&y[i..i + L::N], &x[i..i + L::N], &mut out[i..i + L::N]);
        i += L::N;
    }
    for j in i..n {
        out[j] = math::atan2(y[j], x[j]);
    }
}

/// c₀ + w (c₁ + w (c₂ + …)), libm's order of operations.
#[inline(always)]
fn horner<L: Lanes>(c: &[f64], w: L) -> L {
    let mut acc = L::splat(c[c.len() - 1]);
    for k in (0..c.len() - 1).rev() {
        acc = L::splat(c[k]) + w * acc;
    }
    acc
}

/// `t[0]` where the first mask holds, else `t[1]` where the second does, else `t[2]` where
/// the third does, else `t[3]`.
#[inline(always)]
fn pick<L: Lanes>(r: [L::Mask; 3], t: [f64; 4]) -> L {
    L::select(
        r[0],
        L::splat(t[0]),
        L::select(
            r[1],
            L::splat(t[1]),
            L::select(r[2], L::splat(t[2]), L::splat(t[3])),
        ),
    )
}

/// `out[i] = atan2(y[i], x[i])`, i < N.
#[cfg_attr(not(target_arch = "wasm32"), inline(always))]
fn atan2_lanes<L: Lanes>(y: &[f64], x: &[f64], out: &mut [f64]) {
    let a = L::load(y).div(L::load(x)).abs();
    // libm's atan of a = |y/x| ≥ 0 (its sign bit clear): the interval of a, then the
    // reduced argument (num / den; a / 1 = a below 7/16).
    // (Functions, not closures: see `crate::workspace::eval`'s `estrin`.)
    let one = L::splat(1.0);
    let (r0, r1, r2, r3) = (
        L::splat(0.4375).gt(a),
        L::splat(0.6875).gt(a),
        L::splat(1.1875).gt(a),
        L::splat(2.4375).gt(a),
    );
    let num = L::select(
        r1,
        L::splat(2.0) * a - one,
        L::select(r2, a - one, L::select(r3, a - L::splat(1.5), -one)),
    );
    let den = L::select(
        r1,
        L::splat(2.0) + a,
        L::select(r2, a + one, L::select(r3, one + L::splat(1.5) * a, a)),
    );
    let num = L::select(r0, a, num);
    let den = L::select(r0, one, den);
    let xr = num.div(den);
    let z = xr * xr;
    let w = z * z;
    let s1 = z * horner(&[AT[0], AT[2], AT[4], AT[6], AT[8], AT[10]], w);
    let s2 = w * horner(&[AT[1], AT[3], AT[5], AT[7], AT[9]], w);
    let hi = pick::<L>([r1, r2, r3], ATANHI);
    let lo = pick::<L>([r1, r2, r3], ATANLO);
    let reduced = hi - (xr * (s1 + s2) - lo - xr);
    let z = L::select(r0, xr - xr * (s1 + s2), reduced);
    // The quadrant: atan2 = ±z for x > 0, ±(π − (z − π_lo)) for x < 0 (libm's
    // (z − π_lo) − π is that negated, exactly), the sign of y's.
    let x = L::load(x);
    let turned = L::select(L::splat(0.0).gt(x), L::splat(PI) - (z - L::splat(PI_LO)), z);
    turned.copysign(L::load(y)).store(out);
    // The common path is 2^-27 ≤ |y/x| ≤ 2^60 and x ≠ 1 (which excludes every zero,
    // infinity and NaN, and libm's tests of |y/x| past 2^±64 on the high words); the other
    // pairs take the scalar function.
    let common = a
        .ge(L::splat(f64::from_bits(0x3e40_0000_0000_0000)))
        .and(L::splat(f64::from_bits(0x43b0_0000_0000_0000)).ge(a))
        .and(x.gt(one).or(one.gt(x)))
        .bits();
    for i in 0..L::N {
        if common >> i & 1 == 0 {
            out[i] = math::atan2(y[i], x.get(i));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lanes::F;

    /// Every lane equals libm's atan2, bit for bit, on random pairs of every magnitude and
    /// sign and on the special values.
    #[test]
    fn equals_libm_bit_for_bit() {
        let mut rnd = crate::test_rng::bits(0x9e37_79b9_7f4a_7c15_u64);
        let special = [
            0.0,
            -0.0,
            1.0,
            -1.0,
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::NAN,
            f64::MIN_POSITIVE,
            1e-300,
            1e300,
            0.4375,
            0.6875,
            1.1875,
            2.4375,
        ];
        let mut y = Vec::new();
        let mut x = Vec::new();
        for a in special {
            for b in special {
                y.push(a);
                x.push(b);
            }
        }
        for _ in 0..200_000 {
            let r = rnd();
            // Uniform in angle and in log-magnitude, and raw bit patterns.
            let t = (r >> 11) as f64 / (1u64 << 53) as f64 * 2.0 * PI - PI;
            let s = f64::from_bits(0x3ff0_0000_0000_0000 | (rnd() >> 12))
                * 2f64.powi((r % 40) as i32 - 20);
            y.push(s * math::sin(t));
            x.push(s * math::cos(t));
            y.push(f64::from_bits(rnd()));
            x.push(f64::from_bits(rnd()));
        }
        // Most pairs take the lanes' path.
        let common = y
            .iter()
            .zip(&x)
            .filter(|(y, x)| (1e-8..1e18).contains(&(**y / **x).abs()) && **x != 1.0)
            .count();
        assert!(common > 200_000, "{common}");
        let mut out = vec![0.0; y.len()];
        atan2_all::<F>(&y, &x, &mut out);
        check(&y, &x, &out);
        #[cfg(target_arch = "x86_64")]
        if std::is_x86_feature_detected!("avx") {
            /// Four lanes, compiled for AVX.
            #[target_feature(enable = "avx")]
            unsafe fn four(y: &[f64], x: &[f64], out: &mut [f64]) {
                atan2_all::<crate::lanes::F4>(y, x, out);
            }
            // SAFETY: AVX is there.
            unsafe { four(&y, &x, &mut out) };
            check(&y, &x, &out);
        }
    }

    fn check(y: &[f64], x: &[f64], out: &[f64]) {
        for i in 0..y.len() {
            let want = math::atan2(y[i], x[i]);
            assert!(
                out[i].to_bits() == want.to_bits() || (out[i].is_nan() && want.is_nan()),
                "atan2({:e}, {:e}) = {:e}, libm {:e}",
                y[i],
                x[i],
                out[i],
                want
            );
        }
    }
}
