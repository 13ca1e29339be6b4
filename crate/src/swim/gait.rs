//! The anguilliform gait: a wave of body bending travelling along the eel (the paper's
//! "Biomimetic robotics" section, Figs. 1–2; refs [5], [11]).

use crate::budget::{in_table, Range};
use crate::error::VertebraError;
use crate::math;
use std::f64::consts::{PI, TAU};

/// Which way the bending wave travels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub enum SwimDirection {
    /// The wave runs from head to tail: the eel swims forward (Fig. 2, forward swimming).
    Forward,
    /// The wave runs from tail to head: the eel swims backward.
    Backward,
}

/// Gait parameters. Every vertebra joint k, at arc length s_k ∈ (0, 1) from the head (in body
/// lengths), bends by
///
/// - eel yaw (about the actuators' axis x, the swimming bend):
///   `yaw_k(t) = A(s_k) sin(2π (f t − σ s_k / λ))`, σ = +1 forward, −1 backward;
/// - eel pitch (about y, diving): `dive_pitch`, constant;
/// - eel roll (torsion about z): with `roll_compensation`, `−yaw_k pitch_k / 2`, which cancels
///   to second order the torsion that bending in yaw then pitch creates
///   (exp(aX) exp(bY) ≈ exp(aX + bY + ab[X, Y]/2), [X, Y] = Z). At the paper's ±30° yaw and ±15°
///   pitch this is ±3.9°: the paper's "±4 degrees in rolling to compensate for torsion in diving".
///
/// The envelope A(s) = `tail_amplitude` · exp(`envelope_growth` (s − 1)) grows toward the tail,
/// as in anguilliform swimmers whose undulation amplitude rises along the body.
///
/// ```
/// let g = vertebra::swim::Gait::default();
/// assert_eq!(g.frequency, 1.0);
/// assert!(g.validate().is_ok());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(rename_all = "camelCase", deny_unknown_fields, default)
)]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub struct Gait {
    /// Tail-beat frequency f, Hz, in [0, 1000] (eels cruise at about 1 Hz).
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub frequency: f64,
    /// Wavelength λ of the bending wave, in body lengths, in [0.001, 1000] (about 0.6 for eels).
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub wavelength: f64,
    /// Yaw amplitude of the last vertebra's bend, radians, in [−π, π].
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub tail_amplitude: f64,
    /// Exponential growth rate of the amplitude from head to tail, in [0, 100] (0: uniform).
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub envelope_growth: f64,
    /// Forward or backward swimming.
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub direction: SwimDirection,
    /// Constant pitch bend of every vertebra (diving), radians, in [−π, π].
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub dive_pitch: f64,
    /// Add the roll −yaw·pitch/2 that cancels the torsion of yaw-then-pitch bending.
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub roll_compensation: bool,
}

impl Default for Gait {
    fn default() -> Self {
        Gait {
            frequency: 1.0,
            wavelength: 0.6,
            tail_amplitude: 20f64.to_radians(),
            envelope_growth: 2.0,
            direction: SwimDirection::Forward,
            dive_pitch: 0.0,
            roll_compensation: true,
        }
    }
}

/// One vertebra's bend at one instant and its time derivative: eel yaw, pitch, roll in radians
/// and radians per second.
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
pub struct Bend {
    /// Rotation about x (the swimming bend).
    pub yaw: f64,
    /// Rotation about y (diving).
    pub pitch: f64,
    /// Rotation about z (torsion).
    pub roll: f64,
    /// d yaw / dt.
    pub yaw_rate: f64,
    /// d pitch / dt.
    pub pitch_rate: f64,
    /// d roll / dt.
    pub roll_rate: f64,
}

impl Gait {
    /// The ranges [`Gait::validate`] enforces (angles in radians).
    pub const RANGES: &'static [Range] = &[
        Range {
            field: "frequency",
            lo: 0.0,
            hi: 1e3,
            lo_open: false,
            angle: false,
            zero_ok: false,
            text: "in [0, 1000]",
        },
        Range {
            field: "wavelength",
            lo: 1e-3,
            hi: 1e3,
            lo_open: false,
            angle: false,
            zero_ok: false,
            text: "in [0.001, 1000]",
        },
        Range {
            field: "tailAmplitude",
            lo: -PI,
            hi: PI,
            lo_open: false,
            angle: true,
            zero_ok: false,
            text: "in [-π, π]",
        },
        Range {
            field: "envelopeGrowth",
            lo: 0.0,
            hi: 100.0,
            lo_open: false,
            angle: false,
            zero_ok: false,
            text: "in [0, 100]",
        },
        Range {
            field: "divePitch",
            lo: -PI,
            hi: PI,
            lo_open: false,
            angle: true,
            zero_ok: false,
            text: "in [-π, π]",
        },
    ];

    /// Rejects unusable parameters, naming the field.
    ///
    /// ```
    /// let g = vertebra::swim::Gait { wavelength: 0.0, ..Default::default() };
    /// assert_eq!(g.validate().unwrap_err().field(), "wavelength");
    /// let g = vertebra::swim::Gait { frequency: 1e308, ..Default::default() };
    /// assert_eq!(g.validate().unwrap_err().field(), "frequency");
    /// ```
    pub fn validate(self) -> Result<Self, VertebraError> {
        // The bounds keep every phase and amplitude finite and meaningful (a frequency of
        // 1e308 or a wavelength of 5e-324 would turn the bends into NaN).
        for (field, value) in [
            ("frequency", self.frequency),
            ("wavelength", self.wavelength),
            ("tailAmplitude", self.tail_amplitude),
            ("envelopeGrowth", self.envelope_growth),
            ("divePitch", self.dive_pitch),
        ] {
            in_table(Gait::RANGES, field, value)?;
        }
        Ok(self)
    }

    /// The amplitude envelope A(s) at arc length `s` (body lengths from the head).
    ///
    /// ```
    /// let g = vertebra::swim::Gait::default();
    /// assert!((g.amplitude(1.0) - g.tail_amplitude).abs() < 1e-15);
    /// assert!(g.amplitude(0.2) < g.amplitude(0.8));
    /// ```
    pub fn amplitude(&self, s: f64) -> f64 {
        self.tail_amplitude * math::exp(self.envelope_growth * (s - 1.0))
    }

    /// The bend of the joint at arc length `s` at time `t` (seconds), with its rates.
    ///
    /// ```
    /// use vertebra::swim::Gait;
    /// let g = Gait::default();
    /// let b = g.bend(0.5, 0.0);
    /// assert!((b.yaw - g.amplitude(0.5) * (-std::f64::consts::TAU * 0.5 / 0.6).sin()).abs() < 1e-15);
    /// ```
    pub fn bend(&self, s: f64, t: f64) -> Bend {
        let sigma = match self.direction {
            SwimDirection::Forward => 1.0,
            SwimDirection::Backward => -1.0,
        };
        let amplitude = self.amplitude(s);
        let phase = TAU * (self.frequency * t - sigma * s / self.wavelength);
        let (sin, cos) = math::sincos(phase);
        let yaw = amplitude * sin;
        let yaw_rate = amplitude * cos * TAU * self.frequency;
        let pitch = self.dive_pitch;
        let (roll, roll_rate) = if self.roll_compensation {
            (-yaw * pitch / 2.0, -yaw_rate * pitch / 2.0)
        } else {
            (0.0, 0.0)
        };
        Bend {
            yaw,
            pitch,
            roll,
            yaw_rate,
            pitch_rate: 0.0,
            roll_rate,
        }
    }
}
