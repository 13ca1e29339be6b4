//! Conversions between the JS-side shapes of [`super::types`] and their core twins.

use super::types::*;
use vertebra::{Rotation, Vec3 as CoreVec3};

fn core_vec3(v: Vec3) -> CoreVec3 {
    CoreVec3::new(v[0], v[1], v[2])
}

impl From<vertebra::RusLeg> for RusLeg {
    fn from(l: vertebra::RusLeg) -> Self {
        RusLeg {
            pivot: vec3(&l.pivot),
            axis: vec3(&l.axis),
            crank: vec3(&l.crank),
            crank_length: l.crank_length,
            rod_length: l.rod_length,
            platform_radius: l.platform_radius,
        }
    }
}

impl From<RusLeg> for vertebra::RusLeg {
    fn from(l: RusLeg) -> Self {
        vertebra::RusLeg {
            pivot: core_vec3(l.pivot),
            axis: core_vec3(l.axis),
            crank: core_vec3(l.crank),
            crank_length: l.crank_length,
            rod_length: l.rod_length,
            platform_radius: l.platform_radius,
        }
    }
}

impl From<vertebra::DesignSpec> for DesignSpec {
    fn from(s: vertebra::DesignSpec) -> Self {
        DesignSpec {
            legs: s.legs.map(RusLeg::from),
            home: Some(s.home),
        }
    }
}

impl DesignSpec {
    /// The core spec; a missing home takes the core's default (yaw = π/4).
    pub fn to_core(self) -> vertebra::DesignSpec {
        let home = self
            .home
            .unwrap_or_else(|| vertebra::Design::default().home());
        vertebra::DesignSpec {
            legs: self.legs.map(vertebra::RusLeg::from),
            home,
        }
    }
}

impl Quaternion {
    /// The unit quaternion of a rotation.
    pub fn of(r: &Rotation) -> Self {
        let q = vertebra::to_quaternion(r);
        Quaternion {
            w: q.w,
            x: q.i,
            y: q.j,
            z: q.k,
        }
    }
}
