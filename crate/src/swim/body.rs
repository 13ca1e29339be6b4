//! The eel's body: ten vertebrae stacked along the platform normal, with a head and a tail
//! (the paper's Figs. 1 and 6; docs/design.md, "The eel").

use super::gait::Bend;
use crate::budget::{in_table, Range};
use crate::error::VertebraError;
use crate::math;
use crate::orientation::{Rotation, Vec3};
use nalgebra::Matrix3;

/// The prototype's body: `vertebrae` wrists `spacing` apart (100 mm thick each, Fig. 6), with a
/// head and a tail, 1500 mm overall ("we have built an eel robot with 10 vertebrae and an
/// overall length of 1500 mm"). Lengths in metres.
///
/// ```
/// let b = vertebra::swim::Body::default();
/// assert!((b.length() - 1.5).abs() < 1e-12);
/// assert!((b.joint_position(0) - 0.25 / 1.5).abs() < 1e-12);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(rename_all = "camelCase", deny_unknown_fields, default)
)]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub struct Body {
    /// Number of vertebrae (wrists), a whole number from 1 to 1000.
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub vertebrae: usize,
    /// Distance between successive wrist centres, metres, in [1e-6, 1000].
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub spacing: f64,
    /// Head length, from the snout to the first wrist centre, metres, in [1e-6, 1000].
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub head_length: f64,
    /// Tail length, from the last wrist centre to the tail tip, metres, in [1e-6, 1000].
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub tail_length: f64,
}

impl Default for Body {
    fn default() -> Self {
        Body {
            vertebrae: 10,
            spacing: 0.1,
            head_length: 0.25,
            tail_length: 0.35,
        }
    }
}

const fn length_range(field: &'static str) -> Range {
    Range {
        field,
        lo: 1e-6,
        hi: 1e3,
        lo_open: false,
        angle: false,
        zero_ok: false,
        text: "in [1e-6, 1000]",
    }
}

impl Body {
    /// The ranges [`Body::validate`] enforces (lengths in metres).
    pub const RANGES: &'static [Range] = &[
        length_range("spacing"),
        length_range("headLength"),
        length_range("tailLength"),
    ];

    /// Rejects unusable sizes, naming the field.
    ///
    /// ```
    /// let b = vertebra::swim::Body { vertebrae: 0, ..Default::default() };
    /// assert_eq!(b.validate().unwrap_err().field(), "vertebrae");
    /// ```
    pub fn validate(self) -> Result<Self, VertebraError> {
        if self.vertebrae == 0 || self.vertebrae > 1000 {
            return Err(VertebraError::OutOfRange {
                field: "vertebrae".into(),
                expected: "between 1 and 1000",
                got: self.vertebrae as f64,
            });
        }
        for (field, value) in [
            ("spacing", self.spacing),
            ("headLength", self.head_length),
            ("tailLength", self.tail_length),
        ] {
            in_table(Body::RANGES, field, value)?;
        }
        Ok(self)
    }

    /// Overall length, metres.
    pub fn length(&self) -> f64 {
        self.head_length + (self.vertebrae - 1) as f64 * self.spacing + self.tail_length
    }

    /// Arc length of wrist `k` from the snout, in body lengths (the s of the gait).
    pub fn joint_position(&self, k: usize) -> f64 {
        (self.head_length + k as f64 * self.spacing) / self.length()
    }
}

/// The vertebra's `fixed_from_mobile` for a bend: `Rx(yaw) Ry(pitch) Rz(roll) · R_home` (eel
/// yaw about the actuators' axis x, pitch about y, roll as torsion about z, relative to home;
/// docs/design.md, "The eel").
///
/// ```
/// use vertebra::{swim::{orientation_of, Bend}, Design, TiltTorsion};
/// let d = Design::default();
/// let b = Bend { yaw: 0.0, pitch: 0.0, roll: 0.3, yaw_rate: 0.0, pitch_rate: 0.0, roll_rate: 0.0 };
/// let t = TiltTorsion::from_rotation(&orientation_of(&b, &d.home_rotation()), &d.home_rotation());
/// assert!((t.torsion - 0.3).abs() < 1e-12 && t.tilt.abs() < 1e-12);
/// ```
pub fn orientation_of(bend: &Bend, home: &Rotation) -> Rotation {
    relative_rotation(bend) * home
}

fn relative_rotation(bend: &Bend) -> Rotation {
    about(0, bend.yaw) * about(1, bend.pitch) * about(2, bend.roll)
}

/// The rotation by `angle` about coordinate axis `axis` (0 = x, 1 = y, 2 = z), its sine and
/// cosine from `crate::math` (the same bits native and in wasm).
fn about(axis: usize, angle: f64) -> Rotation {
    let (s, c) = math::sincos(angle);
    let (i, j) = ((axis + 1) % 3, (axis + 2) % 3);
    let mut m = nalgebra::Matrix3::identity();
    m[(i, i)] = c;
    m[(j, j)] = c;
    m[(j, i)] = s;
    m[(i, j)] = -s;
    Rotation::from_matrix_unchecked(m)
}

/// The platform's angular velocity (fixed frame) for a bend and its rates:
/// ω = ẏaw x + ṗitch Rx(yaw) y + ṙoll Rx(yaw) Ry(pitch) z.
///
/// ```
/// use vertebra::swim::{angular_velocity_of, Bend};
/// let b = Bend { yaw: 0.2, pitch: 0.0, roll: 0.0, yaw_rate: 1.5, pitch_rate: 0.0, roll_rate: 0.0 };
/// assert!((angular_velocity_of(&b) - nalgebra::Vector3::new(1.5, 0.0, 0.0)).norm() < 1e-15);
/// ```
pub fn angular_velocity_of(bend: &Bend) -> Vec3 {
    let rx = about(0, bend.yaw);
    let ry = about(1, bend.pitch);
    bend.yaw_rate * Vec3::x()
        + bend.pitch_rate * (rx * Vec3::y())
        + bend.roll_rate * (rx * ry * Vec3::z())
}

/// One rigid segment of the rendered eel: its centre and orientation in the world (metres,
/// z along the body at rest).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
pub struct SegmentPose {
    /// Wrist centre O_k in the world.
    pub position: Vec3,
    /// Orientation of the segment after wrist k, row-major.
    pub rotation: [[f64; 3]; 3],
}

/// The poses of the body for the bends of its wrists (head first): the frame after wrist k is
/// the frame before it times the wrist's relative rotation, and the next wrist sits `spacing`
/// further along the new z. The head's frame is the world frame.
///
/// ```
/// use vertebra::swim::{body_poses, Bend, Body};
/// let body = Body::default();
/// let straight = vec![Bend { yaw: 0.0, pitch: 0.0, roll: 0.0, yaw_rate: 0.0, pitch_rate: 0.0, roll_rate: 0.0 }; body.vertebrae];
/// let poses = body_poses(&body, &straight);
/// assert!((poses[9].position.z - 0.9).abs() < 1e-12);
/// ```
pub fn body_poses(body: &Body, bends: &[Bend]) -> Vec<SegmentPose> {
    let mut frame = Matrix3::identity();
    let mut position = Vec3::zeros();
    let mut out = Vec::with_capacity(bends.len());
    for bend in bends {
        frame *= relative_rotation(bend).matrix();
        out.push(SegmentPose {
            position,
            rotation: [0, 1, 2].map(|i| [frame[(i, 0)], frame[(i, 1)], frame[(i, 2)]]),
        });
        position += body.spacing * frame.column(2);
    }
    out
}
