//! The lanes elsewhere (wasm32 among others): each lane the scalar code.

use crate::lanes::{LaneMask, Lanes};
use std::ops::{Add, Mul, Neg, Sub};

/// Two f64 lanes.
#[derive(Clone, Copy, Debug)]
pub(crate) struct F([f64; 2]);

/// Two lane verdicts.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Mask([bool; 2]);

impl F {
    #[inline(always)]
    fn zip(self, o: Self, f: impl Fn(f64, f64) -> f64) -> Self {
        F([f(self.0[0], o.0[0]), f(self.0[1], o.0[1])])
    }

    #[inline(always)]
    fn test(self, o: Self, f: impl Fn(f64, f64) -> bool) -> Mask {
        Mask([f(self.0[0], o.0[0]), f(self.0[1], o.0[1])])
    }
}

impl Lanes for F {
    type Mask = Mask;
    const N: usize = 2;
    #[inline(always)]
    fn splat(x: f64) -> Self {
        F([x; 2])
    }
    #[inline(always)]
    fn load(l: &[f64]) -> Self {
        F([l[0], l[1]])
    }
    #[inline(always)]
    fn get(self, i: usize) -> f64 {
        self.0[i]
    }
    #[inline(always)]
    fn store(self, out: &mut [f64]) {
        out[..2].copy_from_slice(&self.0);
    }
    #[inline(always)]
    fn div(self, d: Self) -> Self {
        self.zip(d, |a, b| a / b)
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        F(self.0.map(f64::sqrt))
    }
    #[inline(always)]
    fn abs(self) -> Self {
        F(self.0.map(f64::abs))
    }
    #[inline(always)]
    fn copysign(self, sign: Self) -> Self {
        self.zip(sign, f64::copysign)
    }
    #[inline(always)]
    fn gt(self, o: Self) -> Mask {
        self.test(o, |a, b| a > b)
    }
    #[inline(always)]
    fn ge(self, o: Self) -> Mask {
        self.test(o, |a, b| a >= b)
    }
    #[inline(always)]
    fn select(m: Mask, then: Self, otherwise: Self) -> Self {
        let pick = |i: usize| if m.0[i] { then.0[i] } else { otherwise.0[i] };
        F([pick(0), pick(1)])
    }
}

impl LaneMask for Mask {
    #[inline(always)]
    fn and(self, o: Self) -> Self {
        Mask([self.0[0] & o.0[0], self.0[1] & o.0[1]])
    }
    #[inline(always)]
    fn or(self, o: Self) -> Self {
        Mask([self.0[0] | o.0[0], self.0[1] | o.0[1]])
    }
    #[inline(always)]
    fn bits(self) -> u32 {
        u32::from(self.0[0]) | u32::from(self.0[1]) << 1
    }
    #[inline(always)]
    fn with(mut self, i: usize, v: bool) -> Self {
        self.0[i] = v;
        self
    }
}

impl Add for F {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        self.zip(o, |a, b| a + b)
    }
}

impl Sub for F {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        self.zip(o, |a, b| a - b)
    }
}

impl Mul for F {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        self.zip(o, |a, b| a * b)
    }
}

impl Neg for F {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        F(self.0.map(|a| -a))
    }
}
