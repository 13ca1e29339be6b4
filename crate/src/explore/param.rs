//! The design and limit parameters an exploration varies, by name: a leg's pivot coordinates
//! (the paper's a, b, c of Eq. (1)), its crank length L_i, rod length ρ_i and platform radius
//! p_i (Fig. 5), and the limits of the "Mechanical constraints" section (Figs. 15–17).

use crate::design::{Design, DesignSpec};
use crate::error::VertebraError;
use crate::limits::Limits;
use std::fmt;
use std::str::FromStr;

/// One parameter of a design or of its limits, named as in JSON and on the CLI.
///
/// Names: `a`, `b`, `c` move both pivots as the paper's Eq. (1) places them, A_1 = (a, b, c)
/// and A_2 = (−a, b, c) (the value read is leg 1's); `leg1.a` … `leg2.c` move one pivot
/// coordinate (x, y, z); `crankLength`, `rodLength`, `platformRadius` set both legs (read from
/// leg 1), `leg1.crankLength` … one leg; `coneLimit`, `baseClearance`, `rodClearance`,
/// `singularityMargin`, `kneeConeRotation` are the [`Limits`] fields (angles in radians).
///
/// ```
/// use vertebra::explore::Param;
/// let p: Param = "leg2.c".parse().unwrap();
/// assert_eq!(p, Param::Pivot { leg: Some(1), axis: 2 });
/// assert_eq!(p.to_string(), "leg2.c");
/// assert_eq!("nope".parse::<Param>().unwrap_err().field(), "param");
/// assert!(Param::ALL.iter().all(|p| p.to_string().parse::<Param>() == Ok(*p)));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(into = "String"))]
pub enum Param {
    /// Pivot coordinate `axis` (0: a = x, 1: b = y, 2: c = z) of leg `leg` (0 or 1), or of both
    /// legs mirrored through x = 0 (`None`).
    Pivot {
        /// 0 or 1; `None` for both.
        leg: Option<usize>,
        /// 0, 1, 2 for a, b, c.
        axis: usize,
    },
    /// L_i of one leg or both.
    CrankLength {
        /// 0 or 1; `None` for both.
        leg: Option<usize>,
    },
    /// ρ_i of one leg or both.
    RodLength {
        /// 0 or 1; `None` for both.
        leg: Option<usize>,
    },
    /// p_i of one leg or both.
    PlatformRadius {
        /// 0 or 1; `None` for both.
        leg: Option<usize>,
    },
    /// [`Limits::cone_limit`], radians.
    ConeLimit,
    /// [`Limits::base_clearance`].
    BaseClearance,
    /// [`Limits::rod_clearance`].
    RodClearance,
    /// [`Limits::singularity_margin`].
    SingularityMargin,
    /// [`Limits::knee_cone_rotation`], radians.
    KneeConeRotation,
}

const LEGS: [Option<usize>; 3] = [None, Some(0), Some(1)];

impl Param {
    /// Every parameter, design ones first.
    pub const ALL: [Param; 23] = {
        let mut all = [Param::ConeLimit; 23];
        let mut n = 0;
        let mut l = 0;
        while l < 3 {
            let mut axis = 0;
            while axis < 3 {
                all[n] = Param::Pivot { leg: LEGS[l], axis };
                n += 1;
                axis += 1;
            }
            l += 1;
        }
        let mut l = 0;
        while l < 3 {
            all[n] = Param::CrankLength { leg: LEGS[l] };
            all[n + 1] = Param::RodLength { leg: LEGS[l] };
            all[n + 2] = Param::PlatformRadius { leg: LEGS[l] };
            n += 3;
            l += 1;
        }
        all[n] = Param::ConeLimit;
        all[n + 1] = Param::BaseClearance;
        all[n + 2] = Param::RodClearance;
        all[n + 3] = Param::SingularityMargin;
        all[n + 4] = Param::KneeConeRotation;
        all
    };

    /// True for the angles (radians in the core; the CLI takes them in degrees).
    ///
    /// ```
    /// use vertebra::explore::Param;
    /// assert!(Param::ConeLimit.is_angle() && !Param::BaseClearance.is_angle());
    /// ```
    pub fn is_angle(self) -> bool {
        matches!(self, Param::ConeLimit | Param::KneeConeRotation)
    }

    /// True for the fields of [`Limits`] (the rest change the design).
    pub fn is_limit(self) -> bool {
        matches!(
            self,
            Param::ConeLimit
                | Param::BaseClearance
                | Param::RodClearance
                | Param::SingularityMargin
                | Param::KneeConeRotation
        )
    }

    /// The parameter's value in a design and limits (leg 1's for a parameter of both legs).
    ///
    /// ```
    /// use vertebra::{explore::Param, Design, Limits};
    /// let d = Design::default();
    /// assert_eq!(Param::Pivot { leg: None, axis: 2 }.get(&d.spec(), &Limits::default()), -1.0);
    /// ```
    pub fn get(self, spec: &DesignSpec, limits: &Limits) -> f64 {
        let leg = |l: Option<usize>| &spec.legs[l.unwrap_or(0)];
        match self {
            Param::Pivot { leg: l, axis } => leg(l).pivot[axis],
            Param::CrankLength { leg: l } => leg(l).crank_length,
            Param::RodLength { leg: l } => leg(l).rod_length,
            Param::PlatformRadius { leg: l } => leg(l).platform_radius,
            Param::ConeLimit => limits.cone_limit,
            Param::BaseClearance => limits.base_clearance,
            Param::RodClearance => limits.rod_clearance,
            Param::SingularityMargin => limits.singularity_margin,
            Param::KneeConeRotation => limits.knee_cone_rotation,
        }
    }

    /// Sets the parameter to `value` (nothing is validated here: [`Design::new`] and
    /// [`Limits::validate`] do it when the candidate is built).
    ///
    /// ```
    /// use vertebra::{explore::Param, Design, Limits};
    /// let (mut spec, mut limits) = (Design::default().spec(), Limits::default());
    /// Param::Pivot { leg: None, axis: 0 }.set(&mut spec, &mut limits, 0.5);
    /// assert_eq!((spec.legs[0].pivot.x, spec.legs[1].pivot.x), (0.5, -0.5));
    /// ```
    pub fn set(self, spec: &mut DesignSpec, limits: &mut Limits, value: f64) {
        let legs = |l: Option<usize>| match l {
            Some(i) => i..i + 1,
            None => 0..2,
        };
        match self {
            Param::Pivot { leg: l, axis } => {
                for i in legs(l) {
                    // Both legs: leg 2 mirrors leg 1 through x = 0 in a (Eq. (1)).
                    let mirrored = l.is_none() && axis == 0 && i == 1;
                    spec.legs[i].pivot[axis] = if mirrored { -value } else { value };
                }
            }
            Param::CrankLength { leg: l } => {
                legs(l).for_each(|i| spec.legs[i].crank_length = value)
            }
            Param::RodLength { leg: l } => legs(l).for_each(|i| spec.legs[i].rod_length = value),
            Param::PlatformRadius { leg: l } => {
                legs(l).for_each(|i| spec.legs[i].platform_radius = value)
            }
            Param::ConeLimit => limits.cone_limit = value,
            Param::BaseClearance => limits.base_clearance = value,
            Param::RodClearance => limits.rod_clearance = value,
            Param::SingularityMargin => limits.singularity_margin = value,
            Param::KneeConeRotation => limits.knee_cone_rotation = value,
        }
    }

    /// Every name, comma separated (for messages).
    pub fn names() -> String {
        Param::ALL.map(|p| p.to_string()).join(", ")
    }
}

impl fmt::Display for Param {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let prefix = |leg: &Option<usize>| leg.map_or(String::new(), |i| format!("leg{}.", i + 1));
        match self {
            Param::Pivot { leg, axis } => write!(f, "{}{}", prefix(leg), ["a", "b", "c"][*axis]),
            Param::CrankLength { leg } => write!(f, "{}crankLength", prefix(leg)),
            Param::RodLength { leg } => write!(f, "{}rodLength", prefix(leg)),
            Param::PlatformRadius { leg } => write!(f, "{}platformRadius", prefix(leg)),
            Param::ConeLimit => f.write_str("coneLimit"),
            Param::BaseClearance => f.write_str("baseClearance"),
            Param::RodClearance => f.write_str("rodClearance"),
            Param::SingularityMargin => f.write_str("singularityMargin"),
            Param::KneeConeRotation => f.write_str("kneeConeRotation"),
        }
    }
}

impl FromStr for Param {
    type Err = VertebraError;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Param::ALL
            .into_iter()
            .find(|p| p.to_string() == s)
            .ok_or_else(|| VertebraError::Unknown {
                field: "param".into(),
                // Bounded: a hostile name is not echoed whole.
                got: s.chars().take(64).collect(),
                expected: Param::names(),
            })
    }
}

impl TryFrom<String> for Param {
    type Error = VertebraError;
    fn try_from(s: String) -> Result<Self, Self::Error> {
        s.parse()
    }
}

/// A name, as [`FromStr`] reads it; the error is the reason alone (`unknown value …`), where
/// the name was being the deserializer's to say (`spec.param: unknown value …`, not
/// `spec.param: param: …`).
///
/// ```
/// use vertebra::explore::Param;
/// let p: Param = serde_json::from_str("\"leg1.c\"").unwrap();
/// assert_eq!(p, Param::Pivot { leg: Some(0), axis: 2 });
/// let e = serde_json::from_str::<Param>("\"nope\"").unwrap_err().to_string();
/// assert!(e.starts_with("unknown value `nope`, expected one of a, b, c"), "{e}");
/// ```
#[cfg(feature = "serde")]
impl<'de> serde::Deserialize<'de> for Param {
    fn deserialize<D: serde::Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let s = String::deserialize(d)?;
        s.parse()
            .map_err(|e: VertebraError| serde::de::Error::custom(e.reason()))
    }
}

impl From<Param> for String {
    fn from(p: Param) -> Self {
        p.to_string()
    }
}

/// `design` and `limits` with each parameter set to its value, built and validated: the
/// error (naming the field, e.g. `legs[0]` for a leg that cannot reach home, or
/// `limits.coneLimit`) is what a sweep records as a gap.
///
/// ```
/// use vertebra::{explore::{candidate, Param}, Design, Limits};
/// let d = Design::default();
/// let (d2, _) = candidate(&d, &Limits::default(), &[(Param::CrankLength { leg: None }, 0.8)]).unwrap();
/// assert_eq!(d2.legs()[1].crank_length, 0.8);
/// let far = candidate(&d, &Limits::default(), &[(Param::Pivot { leg: None, axis: 2 }, -5.0)]);
/// assert_eq!(far.unwrap_err().field(), "legs[0]");
/// ```
pub fn candidate(
    design: &Design,
    limits: &Limits,
    values: &[(Param, f64)],
) -> Result<(Design, Limits), VertebraError> {
    let (mut spec, mut limits) = (design.spec(), *limits);
    let mut design_changed = false;
    for &(p, v) in values {
        crate::error::finite(&p.to_string(), v)?;
        p.set(&mut spec, &mut limits, v);
        design_changed |= !p.is_limit();
    }
    let limits = limits.validate().map_err(|e| e.within("limits"))?;
    let design = if design_changed {
        Design::new(spec)?
    } else {
        *design
    };
    Ok((design, limits))
}
