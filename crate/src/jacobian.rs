//! Velocities and singularities: A ω = B θ̇ (the paper's Eqs. (7)–(9), with the exact leg-3 row
//! of docs/design.md's erratum), J⁻¹ = B⁻¹A, determinants and condition numbers.

use crate::design::Design;
use crate::leg::leg3_row;
use crate::orientation::{Rotation, Vec3};
use nalgebra::Matrix3;

/// Which singularity a pose is at or near (within the singularity margin).
///
/// ```
/// use vertebra::Singularity;
/// assert_eq!(serde_json::to_string(&Singularity::Parallel).unwrap(), "\"parallel\"");
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub enum Singularity {
    /// det A ≈ 0: the platform can move with the actuators locked (Fig. 7).
    Parallel,
    /// det B ≈ 0: some angular velocity cannot be produced (Fig. 8), including leg 3 at
    /// pitch = ±π/2.
    Serial,
    /// Both at once.
    ParallelAndSerial,
}

/// The Jacobian matrices of one pose and their measures. Matrices are row-major `[[f64; 3]; 3]`.
///
/// Rows of A: (p_1 × r_1)ᵀ, (p_2 × r_2)ᵀ and wᵀ with w = (cos yaw sin pitch, sin yaw sin pitch,
/// cos pitch); B = diag((l_1 × r_1)·i_1, (l_2 × r_2)·i_2, cos pitch). The paper's third rows
/// [0 0 1] and 1 hold only at pitch = 0 (docs/design.md erratum).
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub struct Jacobians {
    /// A (Eq. (8), corrected third row).
    #[cfg_attr(feature = "ts", tsify(type = "Mat3"))]
    pub a: [[f64; 3]; 3],
    /// B (Eq. (9), corrected B_33), full matrix.
    #[cfg_attr(feature = "ts", tsify(type = "Mat3"))]
    pub b: [[f64; 3]; 3],
    /// J⁻¹ = B⁻¹ A, mapping ω to θ̇; `None` at a serial singularity (B singular).
    #[cfg_attr(feature = "ts", tsify(type = "Mat3 | null"))]
    pub j_inv: Option<[[f64; 3]; 3]>,
    /// det A.
    pub det_a: f64,
    /// det B.
    pub det_b: f64,
    /// κ(A) = σ_max / σ_min (2-norm); infinite when singular (null in JSON).
    #[cfg_attr(feature = "serde", serde(serialize_with = "finite_or_null"))]
    #[cfg_attr(feature = "ts", tsify(type = "number | null"))]
    pub cond_a: f64,
    /// κ(B); infinite when singular (null in JSON).
    #[cfg_attr(feature = "serde", serde(serialize_with = "finite_or_null"))]
    #[cfg_attr(feature = "ts", tsify(type = "number | null"))]
    pub cond_b: f64,
    /// κ(J⁻¹); infinite at either singularity (null in JSON).
    #[cfg_attr(feature = "serde", serde(serialize_with = "finite_or_null"))]
    #[cfg_attr(feature = "ts", tsify(type = "number | null"))]
    pub cond_j_inv: f64,
    /// The singularity the pose is at or near; `None` (null in JSON) away from both.
    #[cfg_attr(feature = "ts", tsify(type = "Singularity | null"))]
    pub singular: Option<Singularity>,
}

fn rows(m: &Matrix3<f64>) -> [[f64; 3]; 3] {
    [0, 1, 2].map(|i| [m[(i, 0)], m[(i, 1)], m[(i, 2)]])
}

/// A number as JSON has it: infinite (a singular condition number) becomes `null`.
#[cfg(feature = "serde")]
fn finite_or_null<S: serde::Serializer>(x: &f64, s: S) -> Result<S::Ok, S::Error> {
    if x.is_finite() {
        s.serialize_f64(*x)
    } else {
        s.serialize_none()
    }
}

/// κ = σ_max/σ_min of a 3×3 matrix in the 2-norm (infinite when σ_min = 0).
///
/// ```
/// let k = vertebra::condition_number(&nalgebra::Matrix3::from_diagonal(&nalgebra::Vector3::new(1.0, 2.0, 4.0)));
/// assert!((k - 4.0).abs() < 1e-12);
/// ```
pub fn condition_number(m: &Matrix3<f64>) -> f64 {
    let s = m.singular_values();
    let max = s.max();
    let min = s.min();
    if min > 0.0 {
        max / min
    } else {
        f64::INFINITY
    }
}

/// A and the diagonal of B at orientation `r` with joints `theta`.
///
/// ```
/// let d = vertebra::Design::default();
/// let (a, b) = vertebra::a_and_b(&d, &d.home_rotation(), d.home_theta());
/// assert!((a.determinant() - 1.0).abs() < 1e-12);
/// assert!((b.x - 0.5f64.sqrt()).abs() < 1e-12 && (b.z - 1.0).abs() < 1e-12);
/// ```
pub fn a_and_b(design: &Design, r: &Rotation, theta: [f64; 3]) -> (Matrix3<f64>, Vec3) {
    let s = design.leg_states(r, theta);
    let (w, cos_pitch) = leg3_row(r, theta[2]);
    let a1 = s[0].tip.cross(&s[0].r);
    let a2 = s[1].tip.cross(&s[1].r);
    let a = Matrix3::from_rows(&[a1.transpose(), a2.transpose(), w.transpose()]);
    let b_ii = |i: usize| design.legs()[i].axis.cross(&s[i].l).dot(&s[i].r);
    (a, Vec3::new(b_ii(0), b_ii(1), cos_pitch))
}

/// The Jacobians of orientation `r` with joints `theta` (Eqs. (7)–(9), "Singular
/// configurations", "Condition number and isotropic configurations"). `margin` is the
/// singularity margin ([`crate::Limits::singularity_margin`]) under which a pose is called near
/// a singularity: |det A|/(p_1 ρ_1 p_2 ρ_2) for parallel, min(|B_ii|/(L_i ρ_i), |cos pitch|) for
/// serial.
///
/// ```
/// use vertebra::{jacobians, Design};
/// let d = Design::default();
/// let j = jacobians(&d, &d.home_rotation(), d.home_theta(), 0.05);
/// assert!((j.cond_a - 1.0).abs() < 1e-12); // "only A can be isotropic"
/// assert!((j.b[0][0] - 0.5f64.sqrt()).abs() < 1e-12);
/// assert_eq!(j.singular, None);
/// ```
pub fn jacobians(design: &Design, r: &Rotation, theta: [f64; 3], margin: f64) -> Jacobians {
    let (a, b) = a_and_b(design, r, theta);
    let bm = Matrix3::from_diagonal(&b);
    let det_a = a.determinant();
    let det_b = b.x * b.y * b.z;
    let j_inv = (b.x != 0.0 && b.y != 0.0 && b.z != 0.0)
        .then(|| Matrix3::from_diagonal(&Vec3::new(1.0 / b.x, 1.0 / b.y, 1.0 / b.z)) * a);
    let abs_b = b.abs();
    let cond_b = if abs_b.min() > 0.0 {
        abs_b.max() / abs_b.min()
    } else {
        f64::INFINITY
    };
    let legs = design.legs();
    let scale = legs.map(|l| l.platform_radius * l.rod_length);
    let parallel = det_a.abs() / (scale[0] * scale[1]) < margin;
    let serial = (0..2)
        .map(|i| abs_b[i] / (legs[i].crank_length * legs[i].rod_length))
        .fold(abs_b.z, f64::min)
        < margin;
    Jacobians {
        a: rows(&a),
        b: rows(&bm),
        j_inv: j_inv.as_ref().map(rows),
        det_a,
        det_b,
        cond_a: condition_number(&a),
        cond_b,
        cond_j_inv: j_inv.as_ref().map_or(f64::INFINITY, condition_number),
        singular: match (parallel, serial) {
            (true, true) => Some(Singularity::ParallelAndSerial),
            (true, false) => Some(Singularity::Parallel),
            (false, true) => Some(Singularity::Serial),
            (false, false) => None,
        },
    }
}

/// θ̇ = J⁻¹ ω = B⁻¹ A ω: the joint speeds that produce angular velocity `omega` (fixed frame);
/// `None` at a serial singularity.
///
/// ```
/// use vertebra::{joint_velocities, Design};
/// let d = Design::default();
/// let qd = joint_velocities(&d, &d.home_rotation(), d.home_theta(), nalgebra::Vector3::z()).unwrap();
/// assert!((qd - nalgebra::Vector3::new(0.0, 0.0, 1.0)).norm() < 1e-12); // pure yaw
/// ```
pub fn joint_velocities(
    design: &Design,
    r: &Rotation,
    theta: [f64; 3],
    omega: Vec3,
) -> Option<Vec3> {
    let (a, b) = a_and_b(design, r, theta);
    let aw = a * omega;
    (b.x != 0.0 && b.y != 0.0 && b.z != 0.0).then(|| aw.component_div(&b))
}

/// ω = A⁻¹ B θ̇: the platform's angular velocity for joint speeds `theta_dot`; `None` at a
/// parallel singularity (A singular).
///
/// ```
/// use vertebra::{angular_velocity, Design, Preset};
/// let d = Design::preset(Preset::ParallelAxes);
/// let w = angular_velocity(&d, &d.home_rotation(), d.home_theta(), nalgebra::Vector3::new(1.0, 1.0, 0.0)).unwrap();
/// // the paper: θ̇ = (1, 1, 0) gives ω = (√2, 0, 0) for the parallel-axes design
/// assert!((w - nalgebra::Vector3::new(2f64.sqrt(), 0.0, 0.0)).norm() < 1e-12);
/// ```
pub fn angular_velocity(
    design: &Design,
    r: &Rotation,
    theta: [f64; 3],
    theta_dot: Vec3,
) -> Option<Vec3> {
    let (a, b) = a_and_b(design, r, theta);
    a.try_inverse().map(|ai| ai * b.component_mul(&theta_dot))
}
