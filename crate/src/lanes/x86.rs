//! The lanes on x86_64: two in an SSE2 register (every x86_64 CPU has SSE2), four in an AVX
//! one. Each operation is the packed form of the scalar instruction.

/// Implements [`Lanes`] and [`LaneMask`] for an x86 vector type from its intrinsics
/// (SSE2's `_mm_…` or AVX's `_mm256_…`).
macro_rules! x86_lanes {
    ($f:ident, $m:ident, $n:literal, $set1:ident, $loadu:ident, $storeu:ident, $add:ident,
     $sub:ident, $mul:ident, $div:ident, $sqrt:ident, $xor:ident, $and:ident, $andnot:ident,
     $or:ident, $gt:expr, $ge:expr, $movemask:ident) => {
        impl Lanes for $f {
            type Mask = $m;
            const N: usize = $n;
            #[inline(always)]
            fn splat(x: f64) -> Self {
                $f(unsafe { $set1(x) })
            }
            #[inline(always)]
            fn load(l: &[f64]) -> Self {
                let l = &l[..$n];
                $f(unsafe { $loadu(l.as_ptr()) })
            }
            #[inline(always)]
            fn get(self, i: usize) -> f64 {
                let mut out = [0.0; $n];
                unsafe { $storeu(out.as_mut_ptr(), self.0) };
                out[i]
            }
            #[inline(always)]
            fn store(self, out: &mut [f64]) {
                let out = &mut out[..$n];
                unsafe { $storeu(out.as_mut_ptr(), self.0) };
            }
            #[inline(always)]
            fn div(self, d: Self) -> Self {
                $f(unsafe { $div(self.0, d.0) })
            }
            #[inline(always)]
            fn sqrt(self) -> Self {
                $f(unsafe { $sqrt(self.0) })
            }
            #[inline(always)]
            fn abs(self) -> Self {
                $f(unsafe { $andnot($set1(-0.0), self.0) })
            }
            #[inline(always)]
            fn copysign(self, sign: Self) -> Self {
                unsafe {
                    let bit = $set1(-0.0);
                    $f($or($andnot(bit, self.0), $and(bit, sign.0)))
                }
            }
            #[inline(always)]
            fn gt(self, o: Self) -> $m {
                $m(unsafe { $gt(self.0, o.0) })
            }
            #[inline(always)]
            fn ge(self, o: Self) -> $m {
                $m(unsafe { $ge(self.0, o.0) })
            }
            #[inline(always)]
            fn select(m: $m, then: Self, otherwise: Self) -> Self {
                $f(unsafe { $or($and(m.0, then.0), $andnot(m.0, otherwise.0)) })
            }
        }

        impl LaneMask for $m {
            #[inline(always)]
            fn and(self, o: Self) -> Self {
                $m(unsafe { $and(self.0, o.0) })
            }
            #[inline(always)]
            fn or(self, o: Self) -> Self {
                $m(unsafe { $or(self.0, o.0) })
            }
            #[inline(always)]
            fn bits(self) -> u32 {
                unsafe { $movemask(self.0) as u32 }
            }
            #[inline(always)]
            fn with(self, i: usize, v: bool) -> Self {
                let mut l = [0.0; $n];
                for (j, x) in l.iter_mut().enumerate() {
                    let on = if j == i {
                        v
                    } else {
                        self.bits() & (1 << j) != 0
                    };
                    *x = f64::from_bits(if on { u64::MAX } else { 0 });
                }
                $m(unsafe { $loadu(l.as_ptr()) })
            }
        }

        impl Add for $f {
            type Output = Self;
            #[inline(always)]
            fn add(self, o: Self) -> Self {
                $f(unsafe { $add(self.0, o.0) })
            }
        }

        impl Sub for $f {
            type Output = Self;
            #[inline(always)]
            fn sub(self, o: Self) -> Self {
                $f(unsafe { $sub(self.0, o.0) })
            }
        }

        impl Mul for $f {
            type Output = Self;
            #[inline(always)]
            fn mul(self, o: Self) -> Self {
                $f(unsafe { $mul(self.0, o.0) })
            }
        }

        impl Neg for $f {
            type Output = Self;
            /// The sign bit flipped, as `-x` does.
            #[inline(always)]
            fn neg(self) -> Self {
                $f(unsafe { $xor(self.0, $set1(-0.0)) })
            }
        }
    };
}

#[allow(unused_unsafe)] // the SSE2 intrinsics are safe to call from Rust 1.87 on
mod imp {
    // SAFETY (every `unsafe` here): the SSE2 intrinsics need only SSE2, which every x86_64
    // target has; the loads and stores touch only arrays of the lanes' length.
    use crate::lanes::{LaneMask, Lanes};
    use std::arch::x86_64::*;
    use std::ops::{Add, Mul, Neg, Sub};

    /// Two f64 lanes.
    #[derive(Clone, Copy, Debug)]
    pub(crate) struct F(__m128d);

    /// Two lane verdicts (all bits set where true).
    #[derive(Clone, Copy, Debug)]
    pub(crate) struct Mask(__m128d);

    x86_lanes!(
        F,
        Mask,
        2,
        _mm_set1_pd,
        _mm_loadu_pd,
        _mm_storeu_pd,
        _mm_add_pd,
        _mm_sub_pd,
        _mm_mul_pd,
        _mm_div_pd,
        _mm_sqrt_pd,
        _mm_xor_pd,
        _mm_and_pd,
        _mm_andnot_pd,
        _mm_or_pd,
        _mm_cmpgt_pd,
        _mm_cmpge_pd,
        _mm_movemask_pd
    );
}

/// Four lanes for CPUs with AVX: only ever made inside a function compiled with
/// `#[target_feature(enable = "avx")]`, entered after `is_x86_feature_detected!("avx")`
/// (the workspace's slices, [`crate::workspace`]).
mod avx {
    // SAFETY (every `unsafe` here): F4 and its mask exist only in code that runs where AVX was
    // detected (see the type's doc); the loads and stores touch only arrays of four.
    use crate::lanes::{LaneMask, Lanes};
    use std::arch::x86_64::*;
    use std::ops::{Add, Mul, Neg, Sub};

    /// Four f64 lanes.
    #[derive(Clone, Copy, Debug)]
    pub(crate) struct F4(__m256d);

    /// Four lane verdicts (all bits set where true).
    #[derive(Clone, Copy, Debug)]
    pub(crate) struct Mask4(__m256d);

    /// `a > b` and `a >= b`, ordered (false on NaN) and quiet, as Rust's comparisons.
    #[inline(always)]
    unsafe fn gt(a: __m256d, b: __m256d) -> __m256d {
        _mm256_cmp_pd::<_CMP_GT_OQ>(a, b)
    }
    #[inline(always)]
    unsafe fn ge(a: __m256d, b: __m256d) -> __m256d {
        _mm256_cmp_pd::<_CMP_GE_OQ>(a, b)
    }

    x86_lanes!(
        F4,
        Mask4,
        4,
        _mm256_set1_pd,
        _mm256_loadu_pd,
        _mm256_storeu_pd,
        _mm256_add_pd,
        _mm256_sub_pd,
        _mm256_mul_pd,
        _mm256_div_pd,
        _mm256_sqrt_pd,
        _mm256_xor_pd,
        _mm256_and_pd,
        _mm256_andnot_pd,
        _mm256_or_pd,
        gt,
        ge,
        _mm256_movemask_pd
    );
}

pub(crate) use avx::F4;
pub(crate) use imp::F;
