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

impl From<vertebra::YawPitchRoll> for YawPitchRoll {
    fn from(o: vertebra::YawPitchRoll) -> Self {
        YawPitchRoll {
            yaw: o.yaw,
            pitch: o.pitch,
            roll: o.roll,
        }
    }
}

impl From<YawPitchRoll> for vertebra::YawPitchRoll {
    fn from(o: YawPitchRoll) -> Self {
        vertebra::YawPitchRoll::new(o.yaw, o.pitch, o.roll)
    }
}

impl From<vertebra::TiltTorsion> for TiltTorsion {
    fn from(t: vertebra::TiltTorsion) -> Self {
        TiltTorsion {
            azimuth: t.azimuth,
            tilt: t.tilt,
            torsion: t.torsion,
        }
    }
}

impl From<TiltTorsion> for vertebra::TiltTorsion {
    fn from(t: TiltTorsion) -> Self {
        vertebra::TiltTorsion::new(t.azimuth, t.tilt, t.torsion)
    }
}

impl From<vertebra::DesignSpec> for DesignSpec {
    fn from(s: vertebra::DesignSpec) -> Self {
        DesignSpec {
            legs: s.legs.map(RusLeg::from),
            home: Some(s.home.into()),
        }
    }
}

impl DesignSpec {
    /// The core spec; a missing home takes the core's default (yaw = π/4).
    pub fn to_core(self) -> vertebra::DesignSpec {
        let home = self.home.map_or_else(
            || vertebra::Design::default().home(),
            vertebra::YawPitchRoll::from,
        );
        vertebra::DesignSpec {
            legs: self.legs.map(vertebra::RusLeg::from),
            home,
        }
    }
}

impl From<vertebra::Limits> for Limits {
    fn from(l: vertebra::Limits) -> Self {
        Limits {
            cone_limit: Some(l.cone_limit),
            base_clearance: Some(l.base_clearance),
            rod_clearance: Some(l.rod_clearance),
            singularity_margin: Some(l.singularity_margin),
            knee_cone_rotation: Some(l.knee_cone_rotation),
        }
    }
}

impl From<Limits> for vertebra::Limits {
    fn from(l: Limits) -> Self {
        let d = vertebra::Limits::default();
        vertebra::Limits {
            cone_limit: l.cone_limit.unwrap_or(d.cone_limit),
            base_clearance: l.base_clearance.unwrap_or(d.base_clearance),
            rod_clearance: l.rod_clearance.unwrap_or(d.rod_clearance),
            singularity_margin: l.singularity_margin.unwrap_or(d.singularity_margin),
            knee_cone_rotation: l.knee_cone_rotation.unwrap_or(d.knee_cone_rotation),
        }
    }
}

impl From<vertebra::Constraint> for ConstraintName {
    fn from(c: vertebra::Constraint) -> Self {
        use vertebra::Constraint as C;
        match c {
            C::UnreachableLeg1 => Self::UnreachableLeg1,
            C::UnreachableLeg2 => Self::UnreachableLeg2,
            C::WorkingModeLeg1 => Self::WorkingModeLeg1,
            C::WorkingModeLeg2 => Self::WorkingModeLeg2,
            C::Leg3Singular => Self::Leg3Singular,
            C::DetASign => Self::DetASign,
            C::ConeB1 => Self::ConeB1,
            C::ConeC1 => Self::ConeC1,
            C::ConeB2 => Self::ConeB2,
            C::ConeC2 => Self::ConeC2,
            C::BaseB1 => Self::BaseB1,
            C::BaseB2 => Self::BaseB2,
            C::RodRod => Self::RodRod,
        }
    }
}

/// The violations as names.
pub fn violations(v: vertebra::Violations) -> Vec<ConstraintName> {
    v.iter().map(ConstraintName::from).collect()
}

impl From<PresetName> for vertebra::Preset {
    fn from(p: PresetName) -> Self {
        match p {
            PresetName::ParallelActuators => vertebra::Preset::ParallelActuators,
            PresetName::ParallelAxes => vertebra::Preset::ParallelAxes,
            PresetName::OrthogonalAxes => vertebra::Preset::OrthogonalAxes,
        }
    }
}

impl From<vertebra::InverseSolution> for InverseSolution {
    fn from(s: vertebra::InverseSolution) -> Self {
        InverseSolution {
            theta: s.theta,
            working_mode: s.working_mode,
            valid: s.valid,
            violations: violations(s.violations),
        }
    }
}

impl From<vertebra::DirectSolution> for DirectSolution {
    fn from(s: vertebra::DirectSolution) -> Self {
        DirectSolution {
            orientation: s.orientation.into(),
            degenerate: s.degenerate,
            assembly_mode: s.assembly_mode,
            valid: s.valid,
            violations: violations(s.violations),
        }
    }
}

fn finite_or_null(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}

impl From<vertebra::Jacobians> for Jacobians {
    fn from(j: vertebra::Jacobians) -> Self {
        Jacobians {
            a: j.a,
            b: j.b,
            j_inv: j.j_inv,
            det_a: j.det_a,
            det_b: j.det_b,
            cond_a: finite_or_null(j.cond_a),
            cond_b: finite_or_null(j.cond_b),
            cond_j_inv: finite_or_null(j.cond_j_inv),
            singular: j.singular.map(|s| match s {
                vertebra::Singularity::Parallel => Singularity::Parallel,
                vertebra::Singularity::Serial => Singularity::Serial,
                vertebra::Singularity::ParallelAndSerial => Singularity::ParallelAndSerial,
            }),
        }
    }
}

impl From<vertebra::PoseGeometry> for PoseGeometry {
    fn from(g: vertebra::PoseGeometry) -> Self {
        PoseGeometry {
            pivots: g.pivots.map(|v| vec3(&v)),
            axes: g.axes.map(|v| vec3(&v)),
            knees: g.knees.map(|v| vec3(&v)),
            tips: g.tips.map(|v| vec3(&v)),
            leg3_axes: g.leg3_axes.map(|v| vec3(&v)),
            knee_cone_axes: g.knee_cone_axes.map(|v| vec3(&v)),
            platform_normal: vec3(&g.platform_normal),
            fixed_from_mobile: g.fixed_from_mobile,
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
