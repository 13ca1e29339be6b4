//! MJCF (MuJoCo's XML model format) for one vertebra and for the whole eel: string generation
//! only, no I/O.
//!
//! The models are closed loops that MuJoCo's constraint solver closes by itself, so they double
//! as an independent check of our closed forms (docs/design.md, "Closed forms", "The eel"):
//!
//! - leg 3 (the paper's RRR leg, Fig. 5) is the revolute chain `yaw` (z, actuated) →
//!   `pitch` (y′) → `roll` (x″) ending in the body `platform`, whose frame is the mobile frame:
//!   its orientation is `fixed_from_mobile` = Rz(yaw) Ry(pitch) Rx(roll);
//! - legs 1 and 2 (RUS) are a body `crank{i}` on a revolute about i_i at A_i (actuated) and a
//!   body `rod{i}` on a ball joint `knee{i}` at B_i (the universal joint's extra freedom is the
//!   rod's spin about itself); the site `rod{i}_end` is tied to the platform's site `c{i}`
//!   (C_i = p_i x_m, p_i y_m) by a `connect` equality: the spherical joint at C_i;
//! - position actuators `theta1`, `theta2`, `theta3` on `crank1`, `crank2`, `yaw`; every
//!   hinge's `ref` is its home angle and the bodies are written in the home pose, so qpos0 is
//!   the design's home ([`Design::home`], [`Design::home_theta`]) and qpos = θ_i: `ctrl = θ`
//!   drives the pose;
//! - joint ranges where a limit is a joint range (docs/design.md, "Mechanical constraints"):
//!   the crank–base clearance L_i sin θ_i ≥ −lim d (Fig. 17) gives θ_i ∈ [−asin(lim d / L_i),
//!   π + asin(lim d / L_i)], and cos pitch ≥ the singularity margin gives the pitch range; the
//!   cones (Fig. 16), the rod clearance and det A are not joint ranges and are left to
//!   [`crate::check_pose`];
//! - masses and inertias of the prototype (Fig. 6: elliptic plates of 150 × 100 mm), in
//!   aluminium ([`mass`]): plates 1.5 × 1.0 design units (semi-axes) and 0.08 thick, cranks and
//!   rods bars of radius 0.07 and 0.05, leg 3's links balls of radius 0.14, at
//!   [`PROTOTYPE_SCALE`] m per design unit. Masses are kilograms whatever the scale; inertias use
//!   the exported lengths;
//! - no contacts between the parts (every geom has `contype="2" conaffinity="0"`; a floor with
//!   `conaffinity="2"` would still touch them).
//!
//! The eel ([`eel_mjcf`]) chains [`crate::swim::Body::vertebrae`] such vertebrae platform to base
//! as the Swim tab and [`crate::swim::body_poses`] do: the frame after wrist k is the platform's
//! frame times R_home⁻¹, and the next wrist centre is [`crate::swim::Body::spacing`] further along
//! its z. A free `head` body carries the first base, each `v{k}_base` (k = 2…n) the segment before
//! it, a `tail` body follows the last platform; names are prefixed `v{k}_` (k = 1 at the head), the
//! actuators are `v{k}_theta{i}`. The skin is one ellipsoid per segment (the 150 × 100 mm section),
//! neutrally buoyant, with MuJoCo's ellipsoid fluid model (`fluidshape="ellipsoid"`) in water
//! ([`WATER_DENSITY`], [`WATER_VISCOSITY`]).
//!
//! ```
//! use vertebra::{mjcf::{vertebra_mjcf, MjcfOptions}, Design, Limits};
//! let xml = vertebra_mjcf(&Design::default(), &Limits::default(), &MjcfOptions::default()).unwrap();
//! assert!(xml.starts_with("<!--") && xml.contains(r#"<compiler angle="radian""#));
//! assert!(xml.contains(r#"<position name="theta3" joint="yaw""#));
//! ```

mod ctrl;
mod eel;
pub mod mass;
mod parts;
mod ranges;
mod xml;

pub use ctrl::{actuator_names, ctrl_series, CtrlSeries};
pub use eel::eel_mjcf;
pub use xml::number;

use crate::budget::Range;
use crate::design::Design;
use crate::error::VertebraError;
use crate::limits::Limits;
use parts::{Drive, VertebraNames};
use std::f64::consts::PI;
use xml::Xml;

/// Metres per design unit of the prototype, as in the Swim tab: the 150 × 100 mm plates are
/// 1.5 × 1 units (semi-axes), the wrist (ρ = p = 1) 50 mm and a vertebra with its spacer 100 mm.
pub const PROTOTYPE_SCALE: f64 = 0.05;
/// Semi-axes of the elliptic plates, design units (150 × 100 mm at [`PROTOTYPE_SCALE`]).
pub const PLATE_SEMI_AXES: [f64; 2] = [1.5, 1.0];
/// Thickness of the plates, design units (4 mm at [`PROTOTYPE_SCALE`]).
pub const PLATE_THICKNESS: f64 = 0.08;
/// Fresh water at 20 °C, kg/m³.
pub const WATER_DENSITY: f64 = 998.2;
/// Fresh water at 20 °C, Pa·s.
pub const WATER_VISCOSITY: f64 = 1.002e-3;

/// What an export needs besides the design: the scale and a note for the leading comment.
///
/// ```
/// let o = vertebra::mjcf::MjcfOptions::default();
/// assert_eq!(o.scale, 1.0);
/// assert_eq!(vertebra::mjcf::MjcfOptions::eel().scale, vertebra::mjcf::PROTOTYPE_SCALE);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct MjcfOptions {
    /// Exported length = design length × `scale` (for the eel, metres per design unit: its body
    /// lengths are metres). In [1e-6, 1e6].
    pub scale: f64,
    /// Free text written in the leading comment (a preset name, a page link), at most 4096
    /// characters.
    pub note: String,
}

impl Default for MjcfOptions {
    fn default() -> Self {
        MjcfOptions {
            scale: 1.0,
            note: String::new(),
        }
    }
}

/// The accepted range of [`MjcfOptions::scale`].
const SCALE: Range = Range {
    field: "scale",
    lo: 1e-6,
    hi: 1e6,
    lo_open: false,
    angle: false,
    zero_ok: false,
    text: "in [1e-6, 1e6]",
};

impl MjcfOptions {
    /// The eel's default: the prototype's scale, so the model is in metres.
    pub fn eel() -> Self {
        MjcfOptions {
            scale: PROTOTYPE_SCALE,
            note: String::new(),
        }
    }

    /// Rejects a scale that is not a positive number in [1e-6, 1e6] (field `scale`) and a note
    /// longer than 4096 characters (field `note`).
    ///
    /// ```
    /// let o = vertebra::mjcf::MjcfOptions { scale: 0.0, ..Default::default() };
    /// assert_eq!(o.validate().unwrap_err().field(), "scale");
    /// ```
    pub fn validate(&self) -> Result<&Self, VertebraError> {
        SCALE.check(self.scale)?;
        if self.note.chars().count() > 4096 {
            return Err(VertebraError::OutOfRange {
                field: "note".into(),
                expected: "at most 4096 characters",
                got: self.note.chars().count() as f64,
            });
        }
        Ok(self)
    }
}

/// The servo of the single vertebra: the actuated joints carry an armature equal to the
/// platform plate's moment of inertia (a geared motor's reflected inertia of that order), a
/// 20 Hz critically damped position loop on it; the passive joints carry 1 % of it and some
/// damping, so the loops settle.
fn vertebra_drive(scale: f64) -> Drive {
    let [a, b] = PLATE_SEMI_AXES;
    let plate =
        mass::aluminium(PI * a * b * PLATE_THICKNESS) * scale * scale * (a * a + b * b) / 4.0;
    let omega = 2.0 * PI * 20.0;
    Drive {
        kp: plate * omega * omega,
        kv: 2.0 * plate * omega,
        armature: plate,
        passive_armature: 0.01 * plate,
        passive_damping: 0.2 * plate * omega,
    }
}

/// The leading comment's lines about the design and the limits.
pub(crate) fn parameter_lines(
    design: &Design,
    limits: &Limits,
    options: &MjcfOptions,
) -> Vec<String> {
    let v = |p: crate::Vec3| format!("({}, {}, {})", number(p.x), number(p.y), number(p.z));
    let mut lines = Vec::new();
    if !options.note.is_empty() {
        lines.push(format!("note: {}", options.note.replace(['\r', '\n'], " ")));
    }
    for (i, leg) in design.legs().iter().enumerate() {
        lines.push(format!(
            "design legs[{i}]: pivot {} axis {} crank {} crankLength {} rodLength {} platformRadius {}",
            v(leg.pivot),
            v(leg.axis),
            v(leg.crank),
            number(leg.crank_length),
            number(leg.rod_length),
            number(leg.platform_radius)
        ));
    }
    let home = design.home();
    let t = design.home_theta();
    lines.push(format!(
        "design home: yaw {} pitch {} roll {} rad; joints at home theta ({}, {}, {}) rad",
        number(home.yaw),
        number(home.pitch),
        number(home.roll),
        number(t[0]),
        number(t[1]),
        number(t[2])
    ));
    lines.push(format!(
        "limits: coneLimit {} rad, baseClearance {}, rodClearance {}, singularityMargin {}",
        number(limits.cone_limit),
        number(limits.base_clearance),
        number(limits.rod_clearance),
        number(limits.singularity_margin)
    ));
    lines.push(format!(
        "scale: {} (exported length = design length x scale; {} m per unit is the prototype)",
        number(options.scale),
        number(PROTOTYPE_SCALE)
    ));
    lines.push(
        "joints: qpos of crank1, crank2, yaw = theta1, theta2, theta3 (ctrl of theta1..3); pitch, \
         roll = leg 3's pitch and roll; qpos0 = home. Ranges: cranks from baseClearance, pitch \
         from singularityMargin; cones, rod clearance and det A are checked by vertebra, not here."
            .into(),
    );
    lines.push(
        "masses: the prototype's aluminium plates (150 x 100 mm ellipse, 4 mm), bars and links, kg; \
         no contacts between parts (contype 2, conaffinity 0)."
            .into(),
    );
    lines
}

/// One vertebra as MJCF (see the module documentation): the base is the world, the platform a
/// body named `platform`. Errors name the bad option (`scale`, `note`) or limit (`limits.…`).
///
/// ```
/// use vertebra::{mjcf::{vertebra_mjcf, MjcfOptions}, Design, Limits};
/// let o = MjcfOptions { scale: 0.05, note: "parallel-actuators".into() };
/// let xml = vertebra_mjcf(&Design::default(), &Limits::default(), &o).unwrap();
/// assert!(xml.contains("note: parallel-actuators"));
/// assert!(xml.contains(r#"<connect name="close1" site1="rod1_end" site2="c1"/>"#));
/// // The knee's base clearance as the crank's range: θ ≥ −asin(0.2 / (√2/2)).
/// let lo = -(0.2f64 / std::f64::consts::FRAC_1_SQRT_2).asin();
/// assert!(xml.contains(&format!(r#"range="{lo} "#)));
/// ```
pub fn vertebra_mjcf(
    design: &Design,
    limits: &Limits,
    options: &MjcfOptions,
) -> Result<String, VertebraError> {
    let limits = limits.validate().map_err(|e| e.within("limits"))?;
    options.validate()?;
    let s = options.scale;
    let drive = vertebra_drive(s);
    let names = VertebraNames {
        prefix: String::new(),
    };
    let mut x = Xml::new();
    let mut lines = vec![
        "vertebra MJCF export: one vertebra of the eel-like robot (Chablat, IDETC 2008, Figs. 5, 11); \
         closed loops by <connect> equalities."
            .to_string(),
    ];
    lines.extend(parameter_lines(design, &limits, options));
    x.comment(&lines);
    x.open("mujoco", &[("model", "vertebra".into())]);
    preamble(
        &mut x,
        &Solver {
            timestep: 0.001,
            integrator: "implicitfast",
            solref: 0.002,
        },
        None,
    );
    x.open("worldbody", &[]);
    x.empty(
        "light",
        &[
            ("pos", parts::vec(crate::Vec3::new(0.0, -2.0 * s, 4.0 * s))),
            ("dir", "0 0.5 -1".into()),
        ],
    );
    parts::base_plate(&mut x, design, &names, s);
    parts::vertebra_bodies(&mut x, design, &limits, &names, s, &drive, |_| {});
    x.close("worldbody");
    x.open("equality", &[]);
    parts::closures(&mut x, &names);
    x.close("equality");
    x.open("actuator", &[]);
    parts::actuators(&mut x, &names, &drive);
    x.close("actuator");
    x.close("mujoco");
    Ok(x.finish())
}

/// The time step, the integrator and the time constant of the loop closures.
pub(crate) struct Solver {
    pub timestep: f64,
    pub integrator: &'static str,
    pub solref: f64,
}

/// `<compiler>`, `<option>` (with the fluid, for the eel) and the defaults shared by both models:
/// no contacts between parts, hard loop closures (solimp 0.99–0.999).
pub(crate) fn preamble(x: &mut Xml, solver: &Solver, fluid: Option<(f64, f64)>) {
    x.empty(
        "compiler",
        &[("angle", "radian".into()), ("autolimits", "true".into())],
    );
    let mut option = vec![
        ("timestep", number(solver.timestep)),
        ("integrator", solver.integrator.to_string()),
    ];
    if let Some((density, viscosity)) = fluid {
        option.push(("density", number(density)));
        option.push(("viscosity", number(viscosity)));
        option.push(("gravity", "0 0 0".into()));
    }
    x.empty("option", &option);
    x.open("default", &[]);
    x.empty(
        "geom",
        &[("contype", "2".into()), ("conaffinity", "0".into())],
    );
    x.empty(
        "equality",
        &[
            ("solref", format!("{} 1", number(solver.solref))),
            ("solimp", "0.99 0.999 0.001".into()),
        ],
    );
    x.close("default");
}
