//! Two poses at once: f64 lanes whose every operation is the scalar IEEE 754 one, lane by
//! lane, so that a lane computes bit for bit what the scalar code computes (no fused
//! multiply-add: Rust never contracts `a * b + c`, and these are the SSE2 packed forms of the
//! scalar instructions). On x86_64 a pair of lanes is one SSE2 register (part of every x86_64
//! CPU); elsewhere each lane is the scalar code. The workspace's star-shape scan checks its
//! samples this way (docs/design.md, "Workspace").

use std::ops::{Add, Mul, Neg, Sub};

mod atan2;
#[cfg(not(target_arch = "x86_64"))]
mod portable;
#[cfg(target_arch = "x86_64")]
mod x86;

pub(crate) use atan2::atan2_all;
#[cfg(not(target_arch = "x86_64"))]
pub(crate) use portable::F;
#[cfg(target_arch = "x86_64")]
pub(crate) use x86::{F, F4};

/// The number of lanes of [`F`].
pub(crate) const LANES: usize = 2;

/// The most lanes of any [`Lanes`].
pub(crate) const MAX_LANES: usize = 4;

/// f64 lanes: [`F`] (two), or natively on a CPU with AVX [`F4`] (four).
pub(crate) trait Lanes:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Neg<Output = Self>
{
    /// One verdict per lane.
    type Mask: LaneMask;
    /// The number of lanes.
    const N: usize;
    fn splat(x: f64) -> Self;
    /// The first N values of `l` (at least N long).
    fn load(l: &[f64]) -> Self;
    /// Lane `i`.
    fn get(self, i: usize) -> f64;
    /// The lanes into `out[..N]`.
    fn store(self, out: &mut [f64]);
    /// Each lane divided by `d`.
    fn div(self, d: Self) -> Self;
    fn sqrt(self) -> Self;
    /// The sign bit cleared, as `f64::abs` does.
    fn abs(self) -> Self;
    /// `f64::copysign` lane by lane: the magnitude of `self`, the sign bit of `sign`.
    fn copysign(self, sign: Self) -> Self;
    /// `a > b`, false where either is NaN.
    fn gt(self, o: Self) -> Self::Mask;
    /// `a >= b`, false where either is NaN.
    fn ge(self, o: Self) -> Self::Mask;
    /// `then` where `m` holds, else `otherwise`.
    fn select(m: Self::Mask, then: Self, otherwise: Self) -> Self;
    /// 1 / each lane.
    #[inline(always)]
    fn recip(self) -> Self {
        Self::splat(1.0).div(self)
    }
}

/// One verdict per lane.
pub(crate) trait LaneMask: Copy {
    /// Both masks, lane by lane.
    fn and(self, o: Self) -> Self;
    /// Either mask, lane by lane.
    fn or(self, o: Self) -> Self;
    /// Bit i set where lane i holds.
    fn bits(self) -> u32;
    /// The same mask with lane `i` set to `v`.
    fn with(self, i: usize, v: bool) -> Self;
}

/// One lane: the scalar code itself (the workspace's scalar rotation is its lanes' rotation
/// with N = 1).
impl Lanes for f64 {
    type Mask = bool;
    const N: usize = 1;
    #[inline(always)]
    fn splat(x: f64) -> Self {
        x
    }
    #[inline(always)]
    fn load(l: &[f64]) -> Self {
        l[0]
    }
    #[inline(always)]
    fn get(self, _: usize) -> f64 {
        self
    }
    #[inline(always)]
    fn store(self, out: &mut [f64]) {
        out[0] = self;
    }
    #[inline(always)]
    fn div(self, d: Self) -> Self {
        self / d
    }
    #[inline(always)]
    fn sqrt(self) -> Self {
        f64::sqrt(self)
    }
    #[inline(always)]
    fn abs(self) -> Self {
        f64::abs(self)
    }
    #[inline(always)]
    fn copysign(self, sign: Self) -> Self {
        f64::copysign(self, sign)
    }
    #[inline(always)]
    fn gt(self, o: Self) -> bool {
        self > o
    }
    #[inline(always)]
    fn ge(self, o: Self) -> bool {
        self >= o
    }
    #[inline(always)]
    fn select(m: bool, then: Self, otherwise: Self) -> Self {
        if m {
            then
        } else {
            otherwise
        }
    }
}

impl LaneMask for bool {
    #[inline(always)]
    fn and(self, o: Self) -> Self {
        self & o
    }
    #[inline(always)]
    fn or(self, o: Self) -> Self {
        self | o
    }
    #[inline(always)]
    fn bits(self) -> u32 {
        u32::from(self)
    }
    #[inline(always)]
    fn with(self, _: usize, v: bool) -> Self {
        v
    }
}

/// A 3-vector of lanes, with nalgebra's `Vector3<f64>` operations in its order of operations
/// (`dot` = (x x' + y y') + z z', `cross` component by component).
#[derive(Clone, Copy, Debug)]
pub(crate) struct V3<L> {
    pub x: L,
    pub y: L,
    pub z: L,
}

impl<L: Lanes> V3<L> {
    /// Every lane `v`.
    #[inline(always)]
    pub fn splat(v: &crate::orientation::Vec3) -> Self {
        V3 {
            x: L::splat(v.x),
            y: L::splat(v.y),
            z: L::splat(v.z),
        }
    }

    #[inline(always)]
    pub fn dot(&self, o: &Self) -> L {
        self.x * o.x + self.y * o.y + self.z * o.z
    }

    /// `dot` with one vector in every lane.
    #[inline(always)]
    pub fn dot_splat(&self, o: &crate::orientation::Vec3) -> L {
        self.x * L::splat(o.x) + self.y * L::splat(o.y) + self.z * L::splat(o.z)
    }

    #[inline(always)]
    pub fn cross(&self, b: &Self) -> Self {
        V3 {
            x: self.y * b.z - self.z * b.y,
            y: self.z * b.x - self.x * b.z,
            z: self.x * b.y - self.y * b.x,
        }
    }

    /// Each component times `k` (`k * v`).
    #[inline(always)]
    pub fn scale(&self, k: L) -> Self {
        V3 {
            x: k * self.x,
            y: k * self.y,
            z: k * self.z,
        }
    }

    /// Lane `i` as a scalar vector.
    #[inline(always)]
    pub fn lane(&self, i: usize) -> crate::orientation::Vec3 {
        crate::orientation::Vec3::new(self.x.get(i), self.y.get(i), self.z.get(i))
    }
}

impl<L: Lanes> Add for V3<L> {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        V3 {
            x: self.x + o.x,
            y: self.y + o.y,
            z: self.z + o.z,
        }
    }
}

impl<L: Lanes> Sub for V3<L> {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        V3 {
            x: self.x - o.x,
            y: self.y - o.y,
            z: self.z - o.z,
        }
    }
}
