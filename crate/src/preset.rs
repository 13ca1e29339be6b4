//! The paper's three designs (its "Condition number and isotropic configurations" section,
//! Figs. 5, 9 and 11), as presets of [`crate::Design`].

use crate::error::VertebraError;
use crate::leg::RusLeg;
use crate::orientation::Vec3;
use std::f64::consts::{FRAC_1_SQRT_2, SQRT_2};
use std::fmt;
use std::str::FromStr;

/// The paper's three designs (its "Condition number and isotropic configurations" section).
///
/// ```
/// use vertebra::Preset;
/// let p: Preset = "parallel-axes".parse().unwrap();
/// assert_eq!(p, Preset::ParallelAxes);
/// assert_eq!(p.to_string(), "parallel-axes");
/// assert!("nope".parse::<Preset>().is_err());
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "kebab-case"))]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub enum Preset {
    /// Fig. 11, the design the paper analyses: a = √2/2, b = 0, c = −1, actuator axes along x.
    ParallelActuators,
    /// Fig. 5: a = √2/2, b = (√2 − 2)/2, c = −1; L_i = 1 so B is isotropic at home (our
    /// reconstruction from the paper's isotropy conditions, docs/design.md).
    ParallelAxes,
    /// Fig. 9: A_1 = A_2 = O with orthogonal actuator axes (our reconstruction, docs/design.md).
    OrthogonalAxes,
}

impl Preset {
    /// Every preset, in the paper's order of discussion.
    pub const ALL: [Preset; 3] = [
        Preset::ParallelActuators,
        Preset::ParallelAxes,
        Preset::OrthogonalAxes,
    ];

    /// The kebab-case name used by the CLI, the page and design files.
    ///
    /// ```
    /// assert_eq!(vertebra::Preset::OrthogonalAxes.name(), "orthogonal-axes");
    /// ```
    pub const fn name(self) -> &'static str {
        match self {
            Preset::ParallelActuators => "parallel-actuators",
            Preset::ParallelAxes => "parallel-axes",
            Preset::OrthogonalAxes => "orthogonal-axes",
        }
    }

    pub(crate) fn legs(self) -> [RusLeg; 2] {
        let h = FRAC_1_SQRT_2;
        let x = Vec3::x();
        let y = Vec3::y();
        let unit = |pivot: Vec3, axis: Vec3, crank: Vec3, crank_length: f64| RusLeg {
            pivot,
            axis,
            crank,
            crank_length,
            rod_length: 1.0,
            platform_radius: 1.0,
        };
        match self {
            Preset::ParallelActuators => [
                unit(Vec3::new(h, 0.0, -1.0), x, y, h),
                unit(Vec3::new(-h, 0.0, -1.0), x, y, h),
            ],
            Preset::ParallelAxes => {
                let b = (SQRT_2 - 2.0) / 2.0;
                [
                    unit(Vec3::new(h, b, -1.0), x, y, 1.0),
                    unit(Vec3::new(-h, b, -1.0), x, y, 1.0),
                ]
            }
            Preset::OrthogonalAxes => [
                unit(
                    Vec3::zeros(),
                    Vec3::new(h, -h, 0.0),
                    Vec3::new(0.5, 0.5, -h),
                    SQRT_2,
                ),
                unit(
                    Vec3::zeros(),
                    Vec3::new(h, h, 0.0),
                    Vec3::new(-0.5, 0.5, -h),
                    SQRT_2,
                ),
            ],
        }
    }
}

impl fmt::Display for Preset {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Preset {
    type Err = VertebraError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Preset::ALL
            .into_iter()
            .find(|p| p.name() == s)
            .ok_or_else(|| VertebraError::Unknown {
                field: "design".into(),
                got: s.into(),
                expected: Preset::ALL.map(Preset::name).join(", "),
            })
    }
}
