//! The eel exports (issue 6; the paper's "Biomimetic robotics" section, Figs. 1–2, 6): the whole
//! swim of ten vertebrae with its feasibility report (`swim`), and one instant of it, cheap
//! enough for every animation frame (`swimFrame`). Series cross as typed arrays, time-major:
//! entry `(i, k)` of an `[time × vertebra]` array is at `i·n + k`, of a `[time × vertebra × 3]`
//! array at `(i·n + k)·3 + j`. Radians, seconds, metres.

mod design;
mod types;

pub use design::*;
pub use types::*;

use super::{design, limits, number, to_js, valid_or_default};
use vertebra::swim as core;
use vertebra::{Constraint, PoseChecker};
use wasm_bindgen::prelude::*;

// The gait and the body are checked by the core (`Gait::validate`, `Body::validate`), whose
// physical bounds keep every bend finite, so that the boundary search of `swim` always ends.
// `undefined` or `null` is the default gait or body.
pub(crate) fn gait_body(g: &JsValue, b: &JsValue) -> Result<(core::Gait, core::Body), JsError> {
    Ok((
        valid_or_default(g, "gait", core::Gait::validate)?,
        valid_or_default(b, "body", core::Body::validate)?,
    ))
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
    let o = valid_or_default(value, "options", core::SwimOptions::validate)?;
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
#[wasm_bindgen(js_name = defaultGait, unchecked_return_type = "Required<Gait>")]
pub fn default_gait() -> Result<JsValue, JsError> {
    to_js(&core::Gait::default())
}

/// The default body: the prototype's 10 vertebrae 0.1 m apart, 0.25 m head, 0.35 m tail.
#[wasm_bindgen(js_name = defaultBody, unchecked_return_type = "Required<Body>")]
pub fn default_body() -> Result<JsValue, JsError> {
    to_js(&core::Body::default())
}

/// One vertebra over a swim.
fn triples(v: Option<[f64; 3]>) -> [f64; 3] {
    v.unwrap_or([f64::NAN; 3])
}

fn time(t: &JsValue) -> Result<f64, JsError> {
    let t = number(t, "t")?;
    if t.abs() > MAX_TIME {
        return Err(JsError::new(&format!(
            "t: must be in [-{MAX_TIME}, {MAX_TIME}] s, got {t}"
        )));
    }
    Ok(t)
}

/// Numbers per vertebra of each field of a frame (`Eel.frameInto`'s row, `FlatLayouts`): bend 3,
/// position 3, rotation 9, valid, violations, theta 3, thetaDot 3, tiltTorsion 3, knees 6,
/// tips 6, fixedFromMobile 9.
const EEL_FIELDS: [usize; 11] = [3, 3, 9, 1, 1, 3, 3, 3, 6, 6, 9];
/// Numbers per vertebra of `Eel.frameInto` (`FlatLayouts.eelVertebra`).
pub const EEL_STRIDE: usize = 47;
const _: () = assert!(3 + 3 + 9 + 1 + 1 + 3 + 3 + 3 + 6 + 6 + 9 == EEL_STRIDE);

/// The frame at `t` of a validated gait and body (the core's `eel_frame`): vertebra after
/// vertebra, `EEL_STRIDE` numbers each, in the order of [`EEL_FIELDS`].
fn rows(checker: &PoseChecker, g: &core::Gait, b: &core::Body, t: f64) -> Vec<f64> {
    let mut out = Vec::with_capacity(b.vertebrae * EEL_STRIDE);
    for v in core::eel_frame(checker, g, b, t) {
        let tt = v.tilt_torsion;
        out.extend([v.bend.yaw, v.bend.pitch, v.bend.roll]);
        out.extend(v.pose.position.iter());
        out.extend(v.pose.rotation.iter().flatten());
        out.push(f64::from(u8::from(v.violations.is_empty())));
        out.push(f64::from(v.violations.bits()));
        out.extend(triples(v.theta));
        out.extend(triples(v.theta_dot));
        out.extend([tt.azimuth, tt.tilt, tt.torsion]);
        for k in 0..2 {
            out.extend(triples(v.knees.map(|c| [c[k].x, c[k].y, c[k].z])));
        }
        for tip in v.tips {
            out.extend([tip.x, tip.y, tip.z]);
        }
        out.extend(v.fixed_from_mobile.iter().flatten());
    }
    out
}

/// The frame at `t` of a validated gait and body, field by field.
fn frame_of(
    checker: &PoseChecker,
    g: &core::Gait,
    b: &core::Body,
    t: f64,
) -> Result<JsValue, JsError> {
    let rows = rows(checker, g, b, t);
    // Field `j` of every vertebra, flat.
    let field = |j: usize| -> Vec<f64> {
        let at: usize = EEL_FIELDS[..j].iter().sum();
        rows.chunks_exact(EEL_STRIDE)
            .flat_map(|r| r[at..at + EEL_FIELDS[j]].iter().copied())
            .collect()
    };
    to_js(&SwimFrame {
        vertebrae: b.vertebrae,
        t,
        bends: field(0).into(),
        positions: field(1).into(),
        rotations: field(2).into(),
        valid: field(3).iter().map(|&x| x as u8).collect::<Vec<_>>().into(),
        violations: field(4)
            .iter()
            .map(|&x| x as u16)
            .collect::<Vec<_>>()
            .into(),
        theta: field(5).into(),
        theta_dot: field(6).into(),
        tilt_torsion: field(7).into(),
        knees: field(8).into(),
        tips: field(9).into(),
        fixed_from_mobile: field(10).into(),
    })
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
        let (gait, body) = gait_body(gait_spec, body_spec)?;
        Ok(EelHandle {
            checker: PoseChecker::new(d, &l),
            gait,
            body,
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
        target.write(&rows(&self.checker, &self.gait, &self.body, t))?;
        Ok(self.body.vertebrae as u32)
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
