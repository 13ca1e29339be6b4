//! The eel exports (issue 6; the paper's "Biomimetic robotics" section, Figs. 1–2, 6): the whole
//! swim of ten vertebrae with its feasibility report (`swim`), and one instant of it, cheap
//! enough for every animation frame (`swimFrame`). Series cross as typed arrays, time-major:
//! entry `(i, k)` of an `[time × vertebra]` array is at `i·n + k`, of a `[time × vertebra × 3]`
//! array at `(i·n + k)·3 + j`. Radians, seconds, metres.

mod design;
mod types;

pub use design::*;
pub use types::*;

use super::{core_error, design, limits, number, parse_or_default, to_js};
use vertebra::swim as core;
use vertebra::{pose_geometry, Constraint, PoseChecker, TiltTorsion};
use wasm_bindgen::prelude::*;

/// `x` within `[lo, hi]`, naming `field` otherwise.
fn within(field: &str, x: f64, lo: f64, hi: f64) -> Result<(), JsError> {
    if (lo..=hi).contains(&x) {
        Ok(())
    } else {
        Err(JsError::new(&format!(
            "{field}: must be in [{lo}, {hi}], got {x}"
        )))
    }
}

// The gait and the body are checked by the core (`Gait::validate`, `Body::validate`), whose
// physical bounds keep every bend finite, so that the boundary search of `swim` always ends.
pub(crate) fn gait(value: &JsValue) -> Result<core::Gait, JsError> {
    let (g, _) = parse_or_default::<core::Gait>(value, "gait")?;
    g.validate().map_err(|e| core_error(e, "gait"))
}

pub(crate) fn body(value: &JsValue) -> Result<core::Body, JsError> {
    let (b, _) = parse_or_default::<core::Body>(value, "body")?;
    b.validate().map_err(|e| core_error(e, "body"))
}

/// Largest |t| `swimFrame` accepts, seconds (f·t stays far from overflow).
pub const MAX_TIME: f64 = 1e9;

/// Most vertebra samples one `swim` call computes (≈ 200 pose checks each: about a second).
pub const MAX_SWIM_SAMPLES: usize = 200_000;
/// Most pose checks per cycle the report's amplitude search may make (vertebrae × rate / f).
pub const MAX_CYCLE_CHECKS: f64 = 1e6;

pub(crate) fn options(
    value: &JsValue,
    g: &core::Gait,
    b: &core::Body,
) -> Result<core::SwimOptions, JsError> {
    let (o, _) = parse_or_default::<core::SwimOptions>(value, "options")?;
    let o = o.validate().map_err(|e| core_error(e, "options"))?;
    if o.samples() * b.vertebrae > MAX_SWIM_SAMPLES {
        return Err(JsError::new(&format!(
            "options.duration: at most {MAX_SWIM_SAMPLES} vertebra samples (vertebrae × (duration × rate + 1)), got {}",
            o.samples() * b.vertebrae
        )));
    }
    // The report samples one cycle (1/f s) at `rate` for every vertebra, ~15 times over.
    if g.frequency > 0.0 && (o.rate / g.frequency).ceil() * b.vertebrae as f64 > MAX_CYCLE_CHECKS {
        return Err(JsError::new(&format!(
            "gait.frequency: too low for options.rate {} (one cycle must have at most {MAX_CYCLE_CHECKS} vertebra samples), got {}",
            o.rate, g.frequency
        )));
    }
    Ok(o)
}

/// The default gait: 1 Hz, wavelength 0.6 body lengths, 20° tail amplitude, envelope growth 2,
/// forward, no dive, roll compensation on.
#[wasm_bindgen(js_name = defaultGait, unchecked_return_type = "Gait")]
pub fn default_gait() -> Result<JsValue, JsError> {
    to_js(&core::Gait::default())
}

/// The default body: the prototype's 10 vertebrae 0.1 m apart, 0.25 m head, 0.35 m tail.
#[wasm_bindgen(js_name = defaultBody, unchecked_return_type = "Body")]
pub fn default_body() -> Result<JsValue, JsError> {
    to_js(&core::Body::default())
}

/// One vertebra over a swim.
fn triples(v: Option<[f64; 3]>) -> [f64; 3] {
    v.unwrap_or([f64::NAN; 3])
}

fn time(t: &JsValue) -> Result<f64, JsError> {
    let t = number(t, "t")?;
    within("t", t.abs(), 0.0, MAX_TIME).map_err(|_| {
        JsError::new(&format!(
            "t: must be in [-{MAX_TIME}, {MAX_TIME}] s, got {t}"
        ))
    })?;
    Ok(t)
}

/// The frame at `t` of a validated gait and body.
fn frame_of(
    checker: &PoseChecker,
    g: &core::Gait,
    b: &core::Body,
    t: f64,
) -> Result<JsValue, JsError> {
    let out = buffers_of(checker, g, b, t);
    let n = b.vertebrae;
    to_js(&SwimFrame {
        vertebrae: n,
        t,
        bends: out.bends.into(),
        positions: out.positions.into(),
        rotations: out.rotations.into(),
        valid: out.valid.into(),
        violations: out.violations.into(),
        theta: out.theta.into(),
        theta_dot: out.theta_dot.into(),
        tilt_torsion: out.tilt_torsion.into(),
        knees: out.knees.into(),
        tips: out.tips.into(),
        fixed_from_mobile: out.fixed_from_mobile.into(),
    })
}

/// Numbers per vertebra of `Eel.frameInto` (`FlatLayouts.eelVertebra`).
pub const EEL_STRIDE: usize = 47;

/// The frame at `t` into `out`, vertebra after vertebra, `EEL_STRIDE` numbers each.
fn frame_into(
    checker: &PoseChecker,
    g: &core::Gait,
    b: &core::Body,
    t: f64,
    target: &js_sys::Float64Array,
) -> Result<u32, JsError> {
    let n = b.vertebrae;
    let f = buffers_of(checker, g, b, t);
    let mut out = vec![0.0; n * EEL_STRIDE];
    for (k, row) in out.chunks_exact_mut(EEL_STRIDE).take(n).enumerate() {
        let parts: [&[f64]; 11] = [
            &f.bends[3 * k..3 * k + 3],
            &f.positions[3 * k..3 * k + 3],
            &f.rotations[9 * k..9 * k + 9],
            &[f64::from(f.valid[k])],
            &[f64::from(f.violations[k])],
            &f.theta[3 * k..3 * k + 3],
            &f.theta_dot[3 * k..3 * k + 3],
            &f.tilt_torsion[3 * k..3 * k + 3],
            &f.knees[6 * k..6 * k + 6],
            &f.tips[6 * k..6 * k + 6],
            &f.fixed_from_mobile[9 * k..9 * k + 9],
        ];
        let mut at = 0;
        for p in parts {
            row[at..at + p.len()].copy_from_slice(p);
            at += p.len();
        }
    }
    target.copy_from(&out);
    Ok(n as u32)
}

/// The frame's numbers at `t` of a validated gait and body.
fn buffers_of(checker: &PoseChecker, g: &core::Gait, b: &core::Body, t: f64) -> FrameBuffers {
    let d = checker.design();
    let home = d.home_rotation();
    let n = b.vertebrae;
    let bends: Vec<core::Bend> = (0..n).map(|k| g.bend(b.joint_position(k), t)).collect();
    let poses = core::body_poses(b, &bends);
    let mut out = FrameBuffers::with_capacity(n);
    for (bend, pose) in bends.iter().zip(&poses) {
        let r = core::orientation_of(bend, &home);
        let (theta, violations) = checker.inverse_home(&r);
        let theta_dot = theta.and_then(|th| {
            vertebra::joint_velocities(d, &r, th, core::angular_velocity_of(bend))
                .map(|v| [v.x, v.y, v.z])
        });
        // The rod ends depend on the orientation only; the knees need the joints.
        let geometry = pose_geometry(d, &r, theta.unwrap_or([0.0, 0.0, 0.0]));
        let tt = TiltTorsion::from_rotation(&r, &home);
        out.bends.extend([bend.yaw, bend.pitch, bend.roll]);
        out.positions
            .extend([pose.position.x, pose.position.y, pose.position.z]);
        out.rotations.extend(pose.rotation.iter().flatten());
        out.valid.push(u8::from(violations.is_empty()));
        out.violations.push(violations.bits());
        out.theta.extend(triples(theta));
        out.theta_dot.extend(triples(theta_dot));
        out.tilt_torsion.extend([tt.azimuth, tt.tilt, tt.torsion]);
        for knee in geometry.knees {
            let k = if theta.is_some() {
                [knee.x, knee.y, knee.z]
            } else {
                [f64::NAN; 3]
            };
            out.knees.extend(k);
        }
        for tip in geometry.tips {
            out.tips.extend([tip.x, tip.y, tip.z]);
        }
        out.fixed_from_mobile
            .extend(geometry.fixed_from_mobile.iter().flatten());
    }
    out
}

#[derive(Default)]
struct FrameBuffers {
    bends: Vec<f64>,
    positions: Vec<f64>,
    rotations: Vec<f64>,
    valid: Vec<u8>,
    violations: Vec<u16>,
    theta: Vec<f64>,
    theta_dot: Vec<f64>,
    tilt_torsion: Vec<f64>,
    knees: Vec<f64>,
    tips: Vec<f64>,
    fixed_from_mobile: Vec<f64>,
}

impl FrameBuffers {
    fn with_capacity(n: usize) -> Self {
        FrameBuffers {
            bends: Vec::with_capacity(3 * n),
            positions: Vec::with_capacity(3 * n),
            rotations: Vec::with_capacity(9 * n),
            valid: Vec::with_capacity(n),
            violations: Vec::with_capacity(n),
            theta: Vec::with_capacity(3 * n),
            theta_dot: Vec::with_capacity(3 * n),
            tilt_torsion: Vec::with_capacity(3 * n),
            knees: Vec::with_capacity(6 * n),
            tips: Vec::with_capacity(6 * n),
            fixed_from_mobile: Vec::with_capacity(9 * n),
        }
    }
}

// The bit of a constraint in `violations` is its code: the page decodes with `constraintNames()`.
const _: () = assert!(Constraint::ALL.len() <= 16);

/// A validated eel (design, limits, gait and body checked once): `frame(t)` is `swimFrame`
/// without re-validating its arguments, for animation. Call `free()` when done.
#[wasm_bindgen(js_name = Eel)]
pub struct EelHandle {
    checker: PoseChecker,
    gait: core::Gait,
    body: core::Body,
}

impl EelHandle {
    /// The eel of a validated design (`new Eel` and `Design.eel`).
    fn of(
        d: &vertebra::Design,
        limits_spec: &JsValue,
        gait_spec: &JsValue,
        body_spec: &JsValue,
    ) -> Result<EelHandle, JsError> {
        let l = limits(limits_spec)?;
        Ok(EelHandle {
            checker: PoseChecker::new(d, &l),
            gait: gait(gait_spec)?,
            body: body(body_spec)?,
        })
    }
}

#[wasm_bindgen(js_class = Eel)]
impl EelHandle {
    /// Validates everything like `swimFrame` (throws an `Error` naming the field).
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "DesignSpec")] design_spec: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Limits")] limits_spec: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "Gait")] gait_spec: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "Body")] body_spec: JsValue,
    ) -> Result<EelHandle, JsError> {
        EelHandle::of(&design(&design_spec)?, &limits_spec, &gait_spec, &body_spec)
    }

    /// The eel at time `t` (seconds) without objects: vertebra after vertebra, 47 numbers each
    /// (`FlatLayouts`: bend 3, position 3, rotation 9, valid, violations, theta 3, thetaDot 3,
    /// tiltTorsion 3, knees 6, tips 6, fixedFromMobile 9), into `out` (a Float64Array of exactly
    /// 47 × vertebrae); returns the number of vertebrae.
    #[wasm_bindgen(js_name = frameInto)]
    pub fn frame_into(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] t: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Float64Array")] out: JsValue,
    ) -> Result<u32, JsError> {
        let t = time(&t)?;
        let target = super::flat::output(&out, self.body.vertebrae * EEL_STRIDE)?;
        frame_into(&self.checker, &self.gait, &self.body, t, target)
    }

    /// The eel at time `t` (seconds), as `swimFrame`.
    #[wasm_bindgen(unchecked_return_type = "SwimFrame")]
    pub fn frame(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] t: JsValue,
    ) -> Result<JsValue, JsError> {
        frame_of(&self.checker, &self.gait, &self.body, time(&t)?)
    }
}
