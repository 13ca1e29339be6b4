//! The whole eel as MJCF: ten vertebrae chained platform to base (the paper's Figs. 1, 6;
//! docs/design.md, "The eel"), a free head, a tail, and MuJoCo's ellipsoid fluid model.

use super::mass::MassProps;
use super::parts::{self, base_height, quat, vec, Drive, VertebraNames};
use super::xml::{number, numbers, Xml};
use super::{
    parameter_lines, preamble, MjcfOptions, PLATE_SEMI_AXES, WATER_DENSITY, WATER_VISCOSITY,
};
use crate::design::Design;
use crate::limits::Limits;
use crate::math;
use crate::orientation::Vec3;
use crate::swim::{Body, Gait, SwimDirection};
use std::f64::consts::PI;

/// Half-axes of the tail (a laterally flattened fin), in plate semi-axes × scale: as the Swim
/// tab draws it.
/// The eel's step and integrator: semi-implicit Euler, because implicitfast's derivatives of
/// the fluid forces make a step eight times slower here; hard loop closures (1 ms).
const EEL_SOLVER: super::Solver = super::Solver {
    timestep: 0.0005,
    integrator: "Euler",
    solref: 0.001,
};

const TAIL_SECTION: [f64; 2] = [0.9 * 1.5, 0.35];

/// The eel's servos: an armature of one skin segment's moment of inertia about the wrist, a
/// stiff position loop (125 Hz on that armature) with light damping, so that the platforms
/// follow the gait to 1e-3 rad against the water and the rest of the body (measured by
/// tests/mujoco).
fn eel_drive(segment_mass: f64, spacing: f64) -> Drive {
    let armature = segment_mass * spacing * spacing;
    let omega = 2.0 * PI * 125.0;
    Drive {
        kp: armature * omega * omega,
        kv: armature * 2.0 * PI * 20.0,
        armature,
        passive_armature: 0.01 * armature,
        passive_damping: 0.05 * armature * 2.0 * PI * 40.0,
    }
}

/// A neutrally buoyant skin ellipsoid with the fluid model, and its mass.
fn skin(x: &mut Xml, name: String, centre: Vec3, semi: [f64; 3]) -> MassProps {
    x.empty(
        "geom",
        &[
            ("name", name),
            ("type", "ellipsoid".into()),
            ("size", numbers(&semi)),
            ("pos", vec(centre)),
            ("mass", "0".into()),
            ("fluidshape", "ellipsoid".into()),
            ("rgba", "0.55 0.48 0.36 0.35".into()),
        ],
    );
    let volume = 4.0 / 3.0 * PI * semi[0] * semi[1] * semi[2];
    MassProps::ellipsoid(WATER_DENSITY * volume, centre, semi)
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

struct Chain<'a> {
    design: &'a Design,
    limits: &'a Limits,
    body: &'a Body,
    s: f64,
    drive: Drive,
}

impl Chain<'_> {
    fn names(k: usize) -> VertebraNames {
        VertebraNames {
            prefix: format!("v{k}_"),
        }
    }

    /// Vertebra `k` (1-based) inside the current body, then what follows its platform.
    fn vertebra(&self, x: &mut Xml, k: usize) {
        let names = Self::names(k);
        parts::vertebra_bodies(
            x,
            self.design,
            self.limits,
            &names,
            self.s,
            &self.drive,
            |x| {
                // The frame after wrist k: the platform's times R_home⁻¹ (body.rs, body_poses).
                let to_segment = self.design.home_rotation().inverse();
                let [a, b] = PLATE_SEMI_AXES;
                let s = self.s;
                if k < self.body.vertebrae {
                    let next = Self::names(k + 1);
                    x.open(
                        "body",
                        &[
                            ("name", next.name("base")),
                            (
                                "pos",
                                vec(to_segment * Vec3::new(0.0, 0.0, self.body.spacing)),
                            ),
                            ("quat", quat(&to_segment)),
                        ],
                    );
                    let plate = parts::base_plate(x, self.design, &next, s);
                    let half = self.body.spacing / 2.0;
                    let segment = skin(
                        x,
                        next.name("skin"),
                        Vec3::new(0.0, 0.0, -half),
                        [a * s, b * s, half],
                    );
                    inertial(x, &plate.combine(segment));
                    self.vertebra(x, k + 1);
                    x.close("body");
                } else {
                    x.open(
                        "body",
                        &[("name", "tail".into()), ("quat", quat(&to_segment))],
                    );
                    let half = self.body.tail_length / 2.0;
                    let fin = skin(
                        x,
                        "tail_skin".into(),
                        Vec3::new(0.0, 0.0, half),
                        [TAIL_SECTION[0] * s, TAIL_SECTION[1] * s, half],
                    );
                    inertial(x, &fin);
                    x.empty(
                        "site",
                        &[
                            ("name", "tail_tip".into()),
                            ("pos", numbers(&[0.0, 0.0, 2.0 * half])),
                        ],
                    );
                    x.close("body");
                }
            },
        );
    }
}

/// The eel as MJCF (see the module documentation): `head` is free, its frame the body frame of
/// [`crate::swim::body_poses`] (z along the body toward the tail, x the actuators' axis), laid
/// in the world as the Swim tab shows it: body x up, body z along −x (the snout toward +x,
/// forward swimming is +x). Gravity is off (the skin is neutrally buoyant); water fills the
/// world. `gait`, when given, is recorded in the leading comment (the targets come from
/// [`super::ctrl_series`]). Errors name the bad field (`limits.…`, `gait.…`, `body.…`,
/// `scale`, `note`).
///
/// ```
/// use vertebra::{mjcf::{eel_mjcf, MjcfOptions}, swim::{Body, Gait}, Design, Limits};
/// let xml = eel_mjcf(&Design::default(), &Limits::default(), Some(&Gait::default()), &Body::default(), &MjcfOptions::eel()).unwrap();
/// assert!(xml.contains(r#"<position name="v10_theta3" joint="v10_yaw""#));
/// assert!(xml.contains(r#"fluidshape="ellipsoid""#) && xml.contains(r#"density="998.2""#));
/// assert_eq!(xml.matches("<connect ").count(), 20);
/// ```
pub fn eel_mjcf(
    design: &Design,
    limits: &Limits,
    gait: Option<&Gait>,
    body: &Body,
    options: &MjcfOptions,
) -> Result<String, crate::VertebraError> {
    let limits = limits.validate().map_err(|e| e.within("limits"))?;
    let gait = gait
        .map(|g| g.validate().map_err(|e| e.within("gait")))
        .transpose()?;
    let body = body.validate().map_err(|e| e.within("body"))?;
    options.validate()?;
    let s = options.scale;
    let [a, b] = PLATE_SEMI_AXES;
    let segment_mass = WATER_DENSITY * 4.0 / 3.0 * PI * a * s * b * s * body.spacing / 2.0;
    let chain = Chain {
        design,
        limits: &limits,
        body: &body,
        s,
        drive: eel_drive(segment_mass, body.spacing),
    };
    let mut x = Xml::new();
    let mut lines = vec![format!(
        "vertebra MJCF export: the eel, {} vertebrae chained platform to base (Chablat, IDETC \
         2008, Figs. 1, 6), a free head and a tail, in water.",
        body.vertebrae
    )];
    lines.extend(parameter_lines(design, &limits, options));
    lines.push(format!(
        "body: vertebrae {}, spacing {} m, headLength {} m, tailLength {} m, length {} m",
        body.vertebrae,
        number(body.spacing),
        number(body.head_length),
        number(body.tail_length),
        number(body.length())
    ));
    lines.push(match gait {
        Some(gait) => format!(
            "gait: frequency {} Hz, wavelength {} body lengths, tailAmplitude {} rad, \
             envelopeGrowth {}, direction {}, divePitch {} rad, rollCompensation {}",
            number(gait.frequency),
            number(gait.wavelength),
            number(gait.tail_amplitude),
            number(gait.envelope_growth),
            match gait.direction {
                SwimDirection::Forward => "forward",
                SwimDirection::Backward => "backward",
            },
            number(gait.dive_pitch),
            gait.roll_compensation
        ),
        None => "gait: none recorded (the model does not depend on it)".into(),
    });
    lines.push(format!(
        "fluid: water, density {} kg/m3, viscosity {} Pa s; skin ellipsoids (150 x 100 mm \
         section) neutrally buoyant, so gravity is off. Actuators v{{k}}_theta{{i}}, k = 1 at the \
         head; targets over time: the mjcf-ctrl format of vertebra swim.",
        number(WATER_DENSITY),
        number(WATER_VISCOSITY)
    ));
    x.comment(&lines);
    x.open("mujoco", &[("model", "vertebra-eel".into())]);
    preamble(&mut x, &EEL_SOLVER, Some((WATER_DENSITY, WATER_VISCOSITY)));
    x.open("worldbody", &[]);
    x.empty(
        "light",
        &[("pos", "0 -1 2".into()), ("dir", "0 0.5 -1".into())],
    );
    // Body x up, body z along −x: the Swim tab's BODY_TO_SCENE.
    let lay = math::rotation_about(&Vec3::y_axis(), -PI / 2.0);
    x.open("body", &[("name", "head".into()), ("quat", quat(&lay))]);
    x.empty("freejoint", &[("name", "head".into())]);
    let first = Chain::names(1);
    let plate = parts::base_plate(&mut x, design, &first, s);
    let head_length = body.head_length + base_height(design) * s;
    let head = skin(
        &mut x,
        "head_skin".into(),
        Vec3::new(0.0, 0.0, -body.head_length + head_length / 2.0),
        [a * s, b * s, head_length / 2.0],
    );
    inertial(&mut x, &plate.combine(head));
    x.empty(
        "site",
        &[
            ("name", "snout".into()),
            ("pos", numbers(&[0.0, 0.0, -body.head_length])),
        ],
    );
    chain.vertebra(&mut x, 1);
    x.close("body");
    x.close("worldbody");
    x.open("equality", &[]);
    for k in 1..=body.vertebrae {
        parts::closures(&mut x, &Chain::names(k));
    }
    x.close("equality");
    x.open("actuator", &[]);
    for k in 1..=body.vertebrae {
        parts::actuators(&mut x, &Chain::names(k), &chain.drive);
    }
    x.close("actuator");
    x.close("mujoco");
    Ok(x.finish())
}
