//! Orientation of the platform: `fixed_from_mobile` (the paper's ^fixed R_mobile) and its three
//! parametrisations — yaw/pitch/roll of leg 3, tilt-and-torsion relative to the design's home, and
//! unit quaternions.

use crate::closed_form::wrap;
use crate::error::{finite, VertebraError};
use crate::math;
use nalgebra::{Rotation3, UnitQuaternion, Vector3};

/// A rotation matrix of the platform: maps mobile-frame coordinates to fixed-frame ones.
pub type Rotation = Rotation3<f64>;
/// A 3-vector in the fixed frame (z up, x from A2 to A1).
pub type Vec3 = Vector3<f64>;

/// Below this |cos pitch| (or sin tilt) an angle set is at its representation singularity and
/// the free angle is set to zero.
pub const GIMBAL_EPS: f64 = 1e-12;

/// Leg 3's angles: `R = Rz(yaw) Ry(pitch) Rx(roll)` (the paper's "RPY", ^fixed R_mobile =
/// R(z, θ3) R(y', φ) R(x'', ψ)). `yaw` is the actuated joint θ3. Radians.
///
/// ```
/// use vertebra::YawPitchRoll;
/// let o = YawPitchRoll::new(0.3, -0.2, 0.1);
/// let back = YawPitchRoll::from_rotation(&o.to_rotation());
/// assert!((back.yaw - 0.3).abs() < 1e-12 && (back.pitch + 0.2).abs() < 1e-12);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub struct YawPitchRoll {
    /// Rotation about the fixed z axis (θ3), radians.
    pub yaw: f64,
    /// Rotation about y', the second axis of leg 3, radians.
    pub pitch: f64,
    /// Rotation about x'', the third axis of leg 3, radians.
    pub roll: f64,
}

impl YawPitchRoll {
    /// Builds the angle set (no validation; see [`YawPitchRoll::validate`]).
    ///
    /// ```
    /// let o = vertebra::YawPitchRoll::new(1.0, 0.0, 0.0);
    /// assert_eq!(o.yaw, 1.0);
    /// ```
    pub const fn new(yaw: f64, pitch: f64, roll: f64) -> Self {
        Self { yaw, pitch, roll }
    }

    /// Rejects non-finite angles, naming `yaw`, `pitch` or `roll`.
    ///
    /// ```
    /// let e = vertebra::YawPitchRoll::new(0.0, f64::NAN, 0.0).validate().unwrap_err();
    /// assert_eq!(e.field(), "pitch");
    /// ```
    pub fn validate(self) -> Result<Self, VertebraError> {
        finite("yaw", self.yaw)?;
        finite("pitch", self.pitch)?;
        finite("roll", self.roll)?;
        Ok(self)
    }

    /// `Rz(yaw) Ry(pitch) Rx(roll)`, the paper's ^fixed R_mobile.
    ///
    /// ```
    /// let r = vertebra::YawPitchRoll::new(std::f64::consts::FRAC_PI_2, 0.0, 0.0).to_rotation();
    /// let x_m = r * nalgebra::Vector3::x();
    /// assert!((x_m - nalgebra::Vector3::y()).norm() < 1e-15);
    /// ```
    pub fn to_rotation(self) -> Rotation {
        let (sy, cy) = math::sincos(self.yaw);
        let (sp, cp) = math::sincos(self.pitch);
        let (sr, cr) = math::sincos(self.roll);
        Rotation::from_matrix_unchecked(nalgebra::Matrix3::new(
            cy * cp,
            cy * sp * sr - sy * cr,
            cy * sp * cr + sy * sr,
            sy * cp,
            sy * sp * sr + cy * cr,
            sy * sp * cr - cy * sr,
            -sp,
            cp * sr,
            cp * cr,
        ))
    }

    /// The angles of a rotation, yaw and roll in (−π, π], pitch in [−π/2, π/2]. At pitch = ±π/2
    /// (leg 3's serial singularity) yaw and roll are not separable: roll is set to 0.
    ///
    /// ```
    /// use vertebra::YawPitchRoll;
    /// let lock = YawPitchRoll::new(0.4, std::f64::consts::FRAC_PI_2, 0.1).to_rotation();
    /// let o = YawPitchRoll::from_rotation(&lock);
    /// assert_eq!(o.roll, 0.0);
    /// assert!((o.yaw - 0.3).abs() < 1e-9); // only yaw − roll is defined there
    /// ```
    pub fn from_rotation(r: &Rotation) -> Self {
        let m = r.matrix();
        let cp = math::hypot(m[(0, 0)], m[(1, 0)]);
        let pitch = math::atan2(-m[(2, 0)], cp);
        if cp > GIMBAL_EPS {
            Self {
                yaw: math::atan2(m[(1, 0)], m[(0, 0)]),
                pitch,
                roll: math::atan2(m[(2, 1)], m[(2, 2)]),
            }
        } else {
            Self {
                yaw: math::atan2(-m[(0, 1)], m[(1, 1)]),
                pitch,
                roll: 0.0,
            }
        }
    }
}

/// Tilt-and-torsion angles (Bonev's T&T, the paper's Fig. 3), relative to the design's home:
/// `R = Rz(azimuth) Ry(tilt) Rz(torsion − azimuth) · R_home`. The workspace is drawn in the polar
/// plane (x, y) = (tilt cos azimuth, tilt sin azimuth), one plane per torsion (Fig. 4).
///
/// ```
/// use vertebra::{TiltTorsion, YawPitchRoll};
/// let home = YawPitchRoll::new(std::f64::consts::FRAC_PI_4, 0.0, 0.0).to_rotation();
/// let t = TiltTorsion::new(0.5, 0.2, -0.1);
/// let back = TiltTorsion::from_rotation(&t.to_rotation(&home), &home);
/// assert!((back.azimuth - 0.5).abs() < 1e-12 && (back.torsion + 0.1).abs() < 1e-12);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(deny_unknown_fields))]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub struct TiltTorsion {
    /// Direction of the tilt axis: the angle of the platform normal's projection from x, radians.
    pub azimuth: f64,
    /// Angle between the platform normal and the fixed z axis, radians, ≥ 0.
    pub tilt: f64,
    /// Rotation about the platform normal, relative to home, radians.
    pub torsion: f64,
}

impl TiltTorsion {
    /// Builds the angle set (no validation; see [`TiltTorsion::validate`]).
    ///
    /// ```
    /// assert_eq!(vertebra::TiltTorsion::new(0.0, 0.1, 0.0).tilt, 0.1);
    /// ```
    pub const fn new(azimuth: f64, tilt: f64, torsion: f64) -> Self {
        Self {
            azimuth,
            tilt,
            torsion,
        }
    }

    /// A point of the polar plane of one torsion: (x, y) = (tilt cos azimuth, tilt sin azimuth)
    /// (the paper's workspace plot, Figs. 4 and 18).
    ///
    /// ```
    /// let t = vertebra::TiltTorsion::from_polar(0.2, 0.0, 0.1);
    /// assert!((t.tilt - 0.2).abs() < 1e-15 && t.azimuth.abs() < 1e-15);
    /// ```
    pub fn from_polar(x: f64, y: f64, torsion: f64) -> Self {
        Self {
            azimuth: math::atan2(y, x),
            tilt: math::hypot(x, y),
            torsion,
        }
    }

    /// The point (tilt cos azimuth, tilt sin azimuth) of the polar plane.
    ///
    /// ```
    /// let (x, y) = vertebra::TiltTorsion::new(std::f64::consts::FRAC_PI_2, 0.3, 0.0).polar();
    /// assert!(x.abs() < 1e-15 && (y - 0.3).abs() < 1e-15);
    /// ```
    pub fn polar(self) -> (f64, f64) {
        let (s, c) = math::sincos(self.azimuth);
        (self.tilt * c, self.tilt * s)
    }

    /// Rejects non-finite angles, naming `azimuth`, `tilt` or `torsion`.
    ///
    /// ```
    /// let e = vertebra::TiltTorsion::new(0.0, f64::INFINITY, 0.0).validate().unwrap_err();
    /// assert_eq!(e.field(), "tilt");
    /// ```
    pub fn validate(self) -> Result<Self, VertebraError> {
        finite("azimuth", self.azimuth)?;
        finite("tilt", self.tilt)?;
        finite("torsion", self.torsion)?;
        Ok(self)
    }

    /// `Rz(azimuth) Ry(tilt) Rz(torsion − azimuth) · home` (the paper's T&T formula, then the
    /// design's home, docs/design.md "Frames").
    ///
    /// ```
    /// use vertebra::TiltTorsion;
    /// let home = nalgebra::Rotation3::identity();
    /// let r = TiltTorsion::new(0.0, 0.0, 0.3).to_rotation(&home);
    /// assert!((r.angle() - 0.3).abs() < 1e-12);
    /// ```
    pub fn to_rotation(self, home: &Rotation) -> Rotation {
        let (sa, ca) = math::sincos(self.azimuth);
        let (st, ct) = math::sincos(self.tilt);
        let (sg, cg) = math::sincos(self.torsion - self.azimuth);
        let m = tilt_torsion_matrix((ca, sa), (ct, st), (cg, sg));
        Rotation::from_matrix_unchecked(m * home.matrix())
    }

    /// The T&T angles of a rotation relative to `home`: azimuth and torsion in (−π, π], tilt in
    /// [0, π]. At tilt = 0 the azimuth is undefined and set to 0 (torsion is then the rotation
    /// about z); at tilt = π likewise.
    ///
    /// ```
    /// use vertebra::TiltTorsion;
    /// let home = nalgebra::Rotation3::identity();
    /// let t = TiltTorsion::from_rotation(&nalgebra::Rotation3::from_euler_angles(0.0, 0.0, 0.7), &home);
    /// assert_eq!(t.tilt, 0.0);
    /// assert!((t.torsion - 0.7).abs() < 1e-12);
    /// ```
    pub fn from_rotation(r: &Rotation, home: &Rotation) -> Self {
        let m = r.matrix() * home.matrix().transpose();
        let st = math::hypot(m[(0, 2)], m[(1, 2)]);
        let tilt = math::atan2(st, m[(2, 2)]);
        if st > GIMBAL_EPS {
            let azimuth = math::atan2(m[(1, 2)], m[(0, 2)]);
            let gamma = math::atan2(m[(2, 1)], -m[(2, 0)]);
            Self {
                azimuth,
                tilt,
                torsion: wrap(azimuth + gamma),
            }
        } else if m[(2, 2)] > 0.0 {
            Self {
                azimuth: 0.0,
                tilt: 0.0,
                torsion: math::atan2(m[(1, 0)], m[(0, 0)]),
            }
        } else {
            Self {
                azimuth: 0.0,
                tilt,
                torsion: math::atan2(m[(1, 0)], m[(1, 1)]),
            }
        }
    }
}

/// Rz(azimuth) Ry(tilt) Rz(torsion − azimuth) expanded, from the (cos, sin) of the azimuth, the
/// tilt and torsion − azimuth: the T&T formula of the paper's Fig. 3, shared by
/// [`TiltTorsion::to_rotation`] and the explorations' samples (the workspace's inner loop turns
/// by the tilt about the tilt axis instead, `workspace::eval`).
#[inline]
pub(crate) fn tilt_torsion_matrix(
    (ca, sa): (f64, f64),
    (ct, st): (f64, f64),
    (cg, sg): (f64, f64),
) -> nalgebra::Matrix3<f64> {
    nalgebra::Matrix3::new(
        ca * ct * cg - sa * sg,
        -ca * ct * sg - sa * cg,
        ca * st,
        sa * ct * cg + ca * sg,
        -sa * ct * sg + ca * cg,
        sa * st,
        -st * cg,
        st * sg,
        ct,
    )
}

/// The unit quaternion of a rotation (w, x, y, z), for renderers and interpolation.
///
/// ```
/// let q = vertebra::to_quaternion(&nalgebra::Rotation3::identity());
/// assert_eq!(q.w, 1.0);
/// ```
pub fn to_quaternion(r: &Rotation) -> UnitQuaternion<f64> {
    UnitQuaternion::from_rotation_matrix(r)
}

/// The rotation of a quaternion, normalising it first; rejects a zero or non-finite one, naming
/// `quaternion`.
///
/// ```
/// use vertebra::from_quaternion;
/// let r = from_quaternion([2.0, 0.0, 0.0, 0.0]).unwrap();
/// assert!(r.angle().abs() < 1e-15);
/// assert_eq!(from_quaternion([0.0; 4]).unwrap_err().field(), "quaternion");
/// ```
pub fn from_quaternion(wxyz: [f64; 4]) -> Result<Rotation, VertebraError> {
    for (i, v) in wxyz.iter().enumerate() {
        finite(&format!("quaternion[{i}]"), *v)?;
    }
    let q = nalgebra::Quaternion::new(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
    if q.norm() < 1e-12 {
        return Err(VertebraError::OutOfRange {
            field: "quaternion".into(),
            expected: "a non-zero quaternion",
            got: q.norm(),
        });
    }
    Ok(UnitQuaternion::from_quaternion(q).to_rotation_matrix())
}
