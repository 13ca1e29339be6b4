//! Mass properties of the exported parts, from the prototype (the paper's Fig. 6: elliptic
//! plates of 150 × 100 mm) in aluminium, and of the eel's neutrally buoyant skin.
//!
//! Masses are the prototype's, in kilograms, whatever the export scale; inertias use the
//! exported lengths, so at [`super::PROTOTYPE_SCALE`] the model is the prototype in SI units.

use crate::orientation::Vec3;
use nalgebra::Matrix3;

/// Aluminium, kg/m³: the plates, cranks, rods and leg-3 links.
pub const ALUMINIUM_DENSITY: f64 = 2700.0;

/// A rigid part's mass (kg), centre of mass and inertia about it, in a body's frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct MassProps {
    pub mass: f64,
    pub com: Vec3,
    pub inertia: Matrix3<f64>,
}

impl MassProps {
    /// A solid elliptic plate (semi-axes `a` along `major`, `b` across, thickness `h`) centred at
    /// `com` with its normal along `normal`.
    pub fn plate(mass: f64, com: Vec3, [a, b, h]: [f64; 3], major: Vec3, normal: Vec3) -> Self {
        let minor = normal.cross(&major);
        let q = Matrix3::from_columns(&[major, minor, normal]);
        let d = Matrix3::from_diagonal(&Vec3::new(
            mass * (b * b / 4.0 + h * h / 12.0),
            mass * (a * a / 4.0 + h * h / 12.0),
            mass * (a * a + b * b) / 4.0,
        ));
        MassProps {
            mass,
            com,
            inertia: q * d * q.transpose(),
        }
    }

    /// A solid ellipsoid of semi-axes `(a, b, c)` along the frame's axes, centred at `com`.
    pub fn ellipsoid(mass: f64, com: Vec3, [a, b, c]: [f64; 3]) -> Self {
        MassProps {
            mass,
            com,
            inertia: Matrix3::from_diagonal(&Vec3::new(
                mass * (b * b + c * c) / 5.0,
                mass * (a * a + c * c) / 5.0,
                mass * (a * a + b * b) / 5.0,
            )),
        }
    }

    /// A solid cylinder of radius `r` from `from` to `to`.
    pub fn bar(mass: f64, from: Vec3, to: Vec3, r: f64) -> Self {
        let axis = to - from;
        let l = axis.norm();
        let d = if l > 0.0 { axis / l } else { Vec3::z() };
        let across = mass * (3.0 * r * r + l * l) / 12.0;
        let along = mass * r * r / 2.0;
        let ddt = d * d.transpose();
        MassProps {
            mass,
            com: (from + to) / 2.0,
            inertia: across * (Matrix3::identity() - ddt) + along * ddt,
        }
    }

    /// A solid sphere of radius `r` at `com`.
    pub fn sphere(mass: f64, com: Vec3, r: f64) -> Self {
        MassProps {
            mass,
            com,
            inertia: Matrix3::identity() * (0.4 * mass * r * r),
        }
    }

    /// Two parts as one (parallel-axis theorem).
    pub fn combine(self, other: MassProps) -> Self {
        let mass = self.mass + other.mass;
        let com = (self.mass * self.com + other.mass * other.com) / mass;
        let shift = |p: &MassProps| {
            let r = p.com - com;
            p.mass * (Matrix3::identity() * r.norm_squared() - r * r.transpose())
        };
        MassProps {
            mass,
            com,
            inertia: self.inertia + shift(&self) + other.inertia + shift(&other),
        }
    }

    /// MJCF's `fullinertia`: Ixx Iyy Izz Ixy Ixz Iyz.
    pub fn full_inertia(&self) -> [f64; 6] {
        let i = &self.inertia;
        [
            i[(0, 0)],
            i[(1, 1)],
            i[(2, 2)],
            i[(0, 1)],
            i[(0, 2)],
            i[(1, 2)],
        ]
    }
}

/// The mass of aluminium filling `volume` design units³ at the prototype's scale.
pub(crate) fn aluminium(volume_units: f64) -> f64 {
    ALUMINIUM_DENSITY * volume_units * super::PROTOTYPE_SCALE.powi(3)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn combining_two_point_like_masses_adds_their_parallel_axis_terms() {
        let a = MassProps::sphere(1.0, Vec3::new(1.0, 0.0, 0.0), 0.0);
        let b = MassProps::sphere(1.0, Vec3::new(-1.0, 0.0, 0.0), 0.0);
        let c = a.combine(b);
        assert_eq!(c.com, Vec3::zeros());
        assert!((c.inertia[(1, 1)] - 2.0).abs() < 1e-15 && c.inertia[(0, 0)].abs() < 1e-15);
    }

    #[test]
    fn a_rotated_plate_keeps_its_principal_moments() {
        let p = MassProps::plate(2.0, Vec3::zeros(), [1.5, 1.0, 0.0], Vec3::y(), Vec3::z());
        assert!((p.inertia[(0, 0)] - 2.0 * 1.5 * 1.5 / 4.0).abs() < 1e-15);
        assert!((p.inertia[(2, 2)] - 2.0 * 3.25 / 4.0).abs() < 1e-15);
    }
}
