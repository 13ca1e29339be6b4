//! The transcendental functions of the core, the same code on every target.
//!
//! `f64::sin` and its kin call the platform's C library natively and a Rust port of musl's on
//! wasm32; the two differ in the last bit for some arguments. The workspace's ray searches
//! (the paper's workspace algorithm, Figs. 18–20) can turn one last-bit difference in a warm
//! start into a boundary point placed elsewhere within the tolerance, and then the page and the
//! CLI would disagree. Every sine, cosine, arc function and hypot of the core goes through here,
//! to the `libm` crate on every target, so native and wasm builds compute bit-identical
//! results (docs/design.md, "Same numbers native and in wasm"). `sqrt` and the arithmetic are
//! IEEE 754 exact everywhere and stay as they are.

/// sin x.
#[inline]
pub(crate) fn sin(x: f64) -> f64 {
    libm::sin(x)
}

/// cos x.
#[inline]
pub(crate) fn cos(x: f64) -> f64 {
    libm::cos(x)
}

/// (sin x, cos x).
#[inline]
pub(crate) fn sincos(x: f64) -> (f64, f64) {
    libm::sincos(x)
}

/// asin x.
#[inline]
pub(crate) fn asin(x: f64) -> f64 {
    libm::asin(x)
}

/// acos x.
#[inline]
pub(crate) fn acos(x: f64) -> f64 {
    libm::acos(x)
}

/// The angle of (x, y), in (−π, π].
#[inline]
pub(crate) fn atan2(y: f64, x: f64) -> f64 {
    libm::atan2(y, x)
}

/// √(x² + y²) without overflow.
#[inline]
pub(crate) fn hypot(x: f64, y: f64) -> f64 {
    libm::hypot(x, y)
}

/// eˣ.
#[inline]
pub(crate) fn exp(x: f64) -> f64 {
    libm::exp(x)
}

/// log₂ x.
#[inline]
pub(crate) fn log2(x: f64) -> f64 {
    libm::log2(x)
}

/// log₁₀ x.
#[inline]
pub(crate) fn log10(x: f64) -> f64 {
    libm::log10(x)
}

/// The rotation by `angle` about the unit vector `axis` (Rodrigues), its sine and cosine from
/// [`sincos`]: nalgebra's `Rotation3::from_axis_angle` takes them from std.
pub(crate) fn rotation_about(
    axis: &nalgebra::Unit<nalgebra::Vector3<f64>>,
    angle: f64,
) -> nalgebra::Rotation3<f64> {
    let (s, c) = sincos(angle);
    let k = axis.cross_matrix();
    nalgebra::Rotation3::from_matrix_unchecked(
        nalgebra::Matrix3::identity() + k * s + k * k * (1.0 - c),
    )
}

#[cfg(test)]
mod tests {
    #[test]
    fn agrees_with_std_to_an_ulp() {
        for k in -200..=200 {
            let x = f64::from(k) * 0.0173;
            let (s, c) = super::sincos(x);
            assert!((s - x.sin()).abs() <= 2.0 * f64::EPSILON, "sin {x}");
            assert!((c - x.cos()).abs() <= 2.0 * f64::EPSILON, "cos {x}");
            assert_eq!((s, c), (super::sin(x), super::cos(x)));
            let y = x / 3.6;
            if y.abs() <= 1.0 {
                assert!((super::acos(y) - y.acos()).abs() <= 4.0 * f64::EPSILON);
                assert!((super::asin(y) - y.asin()).abs() <= 4.0 * f64::EPSILON);
            }
            assert!((super::atan2(x, 0.7) - x.atan2(0.7)).abs() <= 4.0 * f64::EPSILON);
            assert!((super::hypot(x, 0.7) - x.hypot(0.7)).abs() <= 4.0 * f64::EPSILON);
            assert!((super::exp(y) - y.exp()).abs() <= 4.0 * f64::EPSILON * y.exp());
            let z = x.abs() + 1e-3;
            assert!((super::log2(z) - z.log2()).abs() <= 8.0 * f64::EPSILON);
            assert!((super::log10(z) - z.log10()).abs() <= 8.0 * f64::EPSILON);
        }
    }

    #[test]
    fn rotation_about_is_nalgebras_axis_angle() {
        let axis = nalgebra::Unit::new_normalize(nalgebra::Vector3::new(0.3, -1.2, 0.7));
        for k in -12..=12 {
            let angle = f64::from(k) * 0.27;
            let ours = super::rotation_about(&axis, angle);
            let theirs = nalgebra::Rotation3::from_axis_angle(&axis, angle);
            assert!(
                (ours.matrix() - theirs.matrix()).abs().max() < 1e-15,
                "{angle}"
            );
        }
    }
}
