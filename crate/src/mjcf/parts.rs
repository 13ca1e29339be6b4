//! One vertebra as an MJCF body tree (the paper's Fig. 5 / Fig. 11 mechanism): leg 3 as the
//! revolute chain z → y′ → x″ (its "RPY" angles, R = R(z, θ3) R(y′, φ) R(x″, ψ)) ending in the
//! platform, legs 1 and 2 as a crank on a revolute about i_i and a rod on a ball joint at B_i,
//! each rod's end tied to the platform point C_i by a `connect` equality (the spherical joint
//! at C_i: MuJoCo closes the loop itself).

use super::mass::{aluminium, MassProps};
use super::ranges::{crank_range, pitch_range};
use super::xml::{number, numbers, Xml};
use super::{PLATE_SEMI_AXES, PLATE_THICKNESS};
use crate::design::Design;
use crate::limits::Limits;
use crate::math;
use crate::orientation::{Rotation, Vec3};
use nalgebra::UnitQuaternion;
use std::f64::consts::PI;

/// Radii of the drawn parts, design units (the page's bars and balls).
const CRANK_RADIUS: f64 = 0.07;
const ROD_RADIUS: f64 = 0.05;
const CENTRE_RADIUS: f64 = 0.14;

/// Servo and joint parameters of one vertebra.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Drive {
    pub kp: f64,
    pub kv: f64,
    pub armature: f64,
    pub passive_armature: f64,
    pub passive_damping: f64,
}

/// The names of what one vertebra adds outside its body tree (actuators, equalities).
pub(crate) struct VertebraNames {
    pub prefix: String,
}

impl VertebraNames {
    pub fn name(&self, part: &str) -> String {
        format!("{}{part}", self.prefix)
    }
}

pub(crate) fn vec(v: Vec3) -> String {
    numbers(&[v.x, v.y, v.z])
}

/// MJCF's `quat` (w x y z) of a rotation.
pub(crate) fn quat(r: &Rotation) -> String {
    let q = UnitQuaternion::from_rotation_matrix(r);
    numbers(&[q.w, q.i, q.j, q.k])
}

fn inertial(x: &mut Xml, m: &MassProps) {
    x.empty(
        "inertial",
        &[
            ("pos", vec(m.com)),
            ("mass", number(m.mass)),
            ("fullinertia", numbers(&m.full_inertia())),
        ],
    );
}

/// The major axis of the platform's elliptic plate in the mobile frame: the fixed x at home,
/// projected on the plate.
fn platform_major(home: &Rotation) -> Vec3 {
    let x = home.inverse() * Vec3::x();
    let p = Vec3::new(x.x, x.y, 0.0);
    if p.norm() > 1e-9 {
        p.normalize()
    } else {
        Vec3::x()
    }
}

/// The height of the base plate (the lower pivot), design units.
pub(crate) fn base_height(design: &Design) -> f64 {
    design.legs()[0].pivot.z.min(design.legs()[1].pivot.z)
}

/// The base plate's geom and mass, in a frame whose origin is the wrist centre O.
pub(crate) fn base_plate(x: &mut Xml, design: &Design, names: &VertebraNames, s: f64) -> MassProps {
    let [a, b] = PLATE_SEMI_AXES;
    let z = (base_height(design) - PLATE_THICKNESS / 2.0) * s;
    x.empty(
        "geom",
        &[
            ("name", names.name("base_plate")),
            ("type", "ellipsoid".into()),
            ("size", numbers(&[a * s, b * s, PLATE_THICKNESS / 2.0 * s])),
            ("pos", numbers(&[0.0, 0.0, z])),
            ("mass", "0".into()),
            ("rgba", "0.73 0.7 0.65 1".into()),
        ],
    );
    MassProps::plate(
        aluminium(PI * a * b * PLATE_THICKNESS),
        Vec3::new(0.0, 0.0, z),
        [a * s, b * s, PLATE_THICKNESS * s],
        Vec3::x(),
        Vec3::z(),
    )
}

/// Writes the moving bodies of one vertebra inside the current body (whose frame is the
/// vertebra's fixed frame, origin O), at scale `s`, in the home pose. The platform body's
/// frame is the mobile frame, so its orientation is `fixed_from_mobile`. Calls `inside` with
/// the writer positioned inside the platform body (for the next vertebra of the eel).
pub(crate) fn vertebra_bodies(
    x: &mut Xml,
    design: &Design,
    limits: &Limits,
    names: &VertebraNames,
    s: f64,
    drive: &Drive,
    inside: impl FnOnce(&mut Xml),
) {
    let home = design.home();
    let home_r = design.home_rotation();
    let theta = design.home_theta();
    for (i, (leg, &home_theta)) in design.legs().iter().zip(&theta).enumerate() {
        let knee = design.knee(i, home_theta);
        let tip = design.platform_point(i, &home_r);
        let n = i + 1;
        x.open(
            "body",
            &[
                ("name", names.name(&format!("crank{n}"))),
                ("pos", vec(leg.pivot * s)),
            ],
        );
        inertial(
            x,
            &MassProps::bar(
                aluminium(PI * CRANK_RADIUS * CRANK_RADIUS * leg.crank_length),
                Vec3::zeros(),
                (knee - leg.pivot) * s,
                CRANK_RADIUS * s,
            ),
        );
        let mut joint = vec![
            ("name", names.name(&format!("crank{n}"))),
            ("type", "hinge".to_string()),
            ("axis", vec(leg.axis)),
            ("ref", number(home_theta)),
            ("armature", number(drive.armature)),
        ];
        if let Some(range) = crank_range(limits.base_clearance, leg.crank_length, home_theta) {
            joint.push(("range", numbers(&range)));
        }
        x.empty("joint", &joint);
        x.empty(
            "geom",
            &[
                ("type", "capsule".into()),
                ("fromto", format!("0 0 0 {}", vec((knee - leg.pivot) * s))),
                ("size", number(CRANK_RADIUS * s)),
                (
                    "rgba",
                    if i == 0 {
                        "0 0.45 0.7 1"
                    } else {
                        "0.8 0.47 0.65 1"
                    }
                    .into(),
                ),
            ],
        );
        x.empty(
            "site",
            &[
                ("name", names.name(&format!("b{n}"))),
                ("pos", vec((knee - leg.pivot) * s)),
            ],
        );
        x.open(
            "body",
            &[
                ("name", names.name(&format!("rod{n}"))),
                ("pos", vec((knee - leg.pivot) * s)),
            ],
        );
        let rod = (tip - knee) * s;
        inertial(
            x,
            &MassProps::bar(
                aluminium(PI * ROD_RADIUS * ROD_RADIUS * leg.rod_length),
                Vec3::zeros(),
                rod,
                ROD_RADIUS * s,
            ),
        );
        x.empty(
            "joint",
            &[
                ("name", names.name(&format!("knee{n}"))),
                ("type", "ball".into()),
                ("armature", number(drive.passive_armature)),
                ("damping", number(drive.passive_damping)),
            ],
        );
        x.empty(
            "geom",
            &[
                ("type", "capsule".into()),
                ("fromto", format!("0 0 0 {}", vec(rod))),
                ("size", number(ROD_RADIUS * s)),
                (
                    "rgba",
                    if i == 0 {
                        "0 0.45 0.7 1"
                    } else {
                        "0.8 0.47 0.65 1"
                    }
                    .into(),
                ),
            ],
        );
        x.empty(
            "site",
            &[
                ("name", names.name(&format!("rod{n}_end"))),
                ("pos", vec(rod)),
            ],
        );
        x.close("body");
        x.close("body");
    }
    // Leg 3: yaw about z, pitch about y′, roll about x″, each link's frame turned by its home
    // angle so that every hinge's axis is a frame axis and qpos is the paper's angle.
    let link = || {
        MassProps::sphere(
            aluminium(4.0 / 3.0 * PI * CENTRE_RADIUS.powi(3)),
            Vec3::zeros(),
            CENTRE_RADIUS * s,
        )
    };
    let about =
        |axis: Vec3, angle: f64| math::rotation_about(&nalgebra::Unit::new_normalize(axis), angle);
    let passive =
        |x: &mut Xml, name: String, axis: &str, reference: f64, range: Option<[f64; 2]>| {
            let mut joint = vec![
                ("name", name),
                ("type", "hinge".to_string()),
                ("axis", axis.to_string()),
                ("ref", number(reference)),
                ("armature", number(drive.passive_armature)),
                ("damping", number(drive.passive_damping)),
            ];
            if let Some(r) = range {
                joint.push(("range", numbers(&r)));
            }
            x.empty("joint", &joint);
        };
    x.open(
        "body",
        &[
            ("name", names.name("yaw_link")),
            ("quat", quat(&about(Vec3::z(), home.yaw))),
        ],
    );
    inertial(x, &link());
    x.empty(
        "joint",
        &[
            ("name", names.name("yaw")),
            ("type", "hinge".into()),
            ("axis", "0 0 1".into()),
            ("ref", number(home.yaw)),
            ("armature", number(drive.armature)),
        ],
    );
    x.empty(
        "geom",
        &[
            ("type", "sphere".into()),
            ("size", number(CENTRE_RADIUS * s)),
            ("rgba", "0.6 0.6 0.6 1".into()),
        ],
    );
    x.open(
        "body",
        &[
            ("name", names.name("pitch_link")),
            ("quat", quat(&about(Vec3::y(), home.pitch))),
        ],
    );
    inertial(x, &link());
    passive(
        x,
        names.name("pitch"),
        "0 1 0",
        home.pitch,
        Some(pitch_range(limits.singularity_margin)),
    );
    x.open(
        "body",
        &[
            ("name", names.name("platform")),
            ("quat", quat(&about(Vec3::x(), home.roll))),
        ],
    );
    passive(x, names.name("roll"), "1 0 0", home.roll, None);
    let [a, b] = PLATE_SEMI_AXES;
    let major = platform_major(&home_r);
    let angle = math::atan2(major.y, major.x);
    x.empty(
        "geom",
        &[
            ("name", names.name("platform_plate")),
            ("type", "ellipsoid".into()),
            ("size", numbers(&[a * s, b * s, PLATE_THICKNESS / 2.0 * s])),
            ("quat", quat(&about(Vec3::z(), angle))),
            ("mass", "0".into()),
            ("rgba", "0.85 0.81 0.75 1".into()),
        ],
    );
    inertial(
        x,
        &MassProps::plate(
            aluminium(PI * a * b * PLATE_THICKNESS),
            Vec3::zeros(),
            [a * s, b * s, PLATE_THICKNESS * s],
            major,
            Vec3::z(),
        ),
    );
    for i in 0..2 {
        let mut c = Vec3::zeros();
        c[i] = design.legs()[i].platform_radius * s;
        x.empty(
            "site",
            &[
                ("name", names.name(&format!("c{}", i + 1))),
                ("pos", vec(c)),
            ],
        );
    }
    inside(x);
    x.close("body");
    x.close("body");
    x.close("body");
}

/// The three position actuators of a vertebra: `theta1`, `theta2` on the cranks, `theta3` on
/// the yaw joint (qpos = θ_i, so ctrl = θ drives the pose).
pub(crate) fn actuators(x: &mut Xml, names: &VertebraNames, drive: &Drive) {
    for (i, joint) in ["crank1", "crank2", "yaw"].iter().enumerate() {
        x.empty(
            "position",
            &[
                ("name", names.name(&format!("theta{}", i + 1))),
                ("joint", names.name(joint)),
                ("kp", number(drive.kp)),
                ("kv", number(drive.kv)),
            ],
        );
    }
}

/// The two loop closures: rod i's end site on the platform's C_i site.
pub(crate) fn closures(x: &mut Xml, names: &VertebraNames) {
    for n in 1..=2 {
        x.empty(
            "connect",
            &[
                ("name", names.name(&format!("close{n}"))),
                ("site1", names.name(&format!("rod{n}_end"))),
                ("site2", names.name(&format!("c{n}"))),
            ],
        );
    }
}
