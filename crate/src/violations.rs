//! The names of the constraints a pose can break, and the set of those it breaks.

#[cfg(feature = "serde")]
use serde::{Serialize, Serializer};
use std::fmt;

/// One constraint a pose can break. The order is the order in which the check evaluates them
/// (leg 1, leg 2, leg 3, det A, rods), of [`Violations::iter`] and of "the first broken
/// constraint" in workspace maps.
///
/// ```
/// use vertebra::Constraint;
/// assert_eq!(Constraint::ConeB1.name(), "cone_b1");
/// assert_eq!(Constraint::from_name("rod_rod"), Some(Constraint::RodRod));
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord)]
#[repr(u8)]
// The TypeScript type (the wasm binding's .d.ts) names the constraints as `name()` does; the
// serde attributes below only shape that declaration (the Serialize impl writes `name()`).
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
#[cfg_attr(
    feature = "ts",
    serde(rename = "ConstraintName", rename_all = "snake_case")
)]
pub enum Constraint {
    /// Leg 1 cannot close: the inverse kinematics has no real root.
    UnreachableLeg1,
    /// Leg 2 cannot close.
    UnreachableLeg2,
    /// Leg 1 is not in its home working mode: (l_1 × r_1)·i_1 ≤ 0 (docs/design.md erratum).
    WorkingModeLeg1,
    /// The rod leaves the cone at B_1 (axis [`crate::Design::knee_cone_axis`], the paper's Fig. 16).
    ConeB1,
    /// The rod leaves the cone at C_1 (axis the platform normal).
    ConeC1,
    /// Crank 1 dips into the base: L_1 sin θ_1 < −base_clearance (Fig. 17).
    BaseB1,
    /// Leg 2 is not in its home working mode.
    WorkingModeLeg2,
    /// The rod leaves the cone at B_2.
    ConeB2,
    /// The rod leaves the cone at C_2.
    ConeC2,
    /// Crank 2 dips into the base.
    BaseB2,
    /// Leg 3 at or near its serial singularity: cos(pitch) below the singularity margin.
    Leg3Singular,
    /// det A has lost its home sign or is within the margin of 0: a parallel singularity was
    /// reached or crossed (the paper's Fig. 7).
    DetASign,
    /// The rods B_1C_1 and B_2C_2 come closer than the rod clearance.
    RodRod,
}

impl Constraint {
    /// Every constraint, in check order.
    pub const ALL: [Constraint; 13] = [
        Constraint::UnreachableLeg1,
        Constraint::UnreachableLeg2,
        Constraint::WorkingModeLeg1,
        Constraint::ConeB1,
        Constraint::ConeC1,
        Constraint::BaseB1,
        Constraint::WorkingModeLeg2,
        Constraint::ConeB2,
        Constraint::ConeC2,
        Constraint::BaseB2,
        Constraint::Leg3Singular,
        Constraint::DetASign,
        Constraint::RodRod,
    ];

    /// The snake_case name used in JSON, CSV and on the page.
    ///
    /// ```
    /// assert_eq!(vertebra::Constraint::DetASign.name(), "det_a_sign");
    /// ```
    pub const fn name(self) -> &'static str {
        match self {
            Constraint::UnreachableLeg1 => "unreachable_leg1",
            Constraint::UnreachableLeg2 => "unreachable_leg2",
            Constraint::WorkingModeLeg1 => "working_mode_leg1",
            Constraint::WorkingModeLeg2 => "working_mode_leg2",
            Constraint::Leg3Singular => "leg3_singular",
            Constraint::DetASign => "det_a_sign",
            Constraint::ConeB1 => "cone_b1",
            Constraint::ConeC1 => "cone_c1",
            Constraint::ConeB2 => "cone_b2",
            Constraint::ConeC2 => "cone_c2",
            Constraint::BaseB1 => "base_b1",
            Constraint::BaseB2 => "base_b2",
            Constraint::RodRod => "rod_rod",
        }
    }

    /// The constraint of a name, if any.
    ///
    /// ```
    /// assert_eq!(vertebra::Constraint::from_name("x"), None);
    /// ```
    pub fn from_name(name: &str) -> Option<Constraint> {
        Constraint::ALL.into_iter().find(|c| c.name() == name)
    }

    /// Its index in [`Constraint::ALL`] (a stable code for typed arrays).
    ///
    /// ```
    /// assert_eq!(vertebra::Constraint::RodRod.code(), 12);
    /// assert_eq!(vertebra::Constraint::ALL[3], vertebra::Constraint::ConeB1);
    /// ```
    pub const fn code(self) -> u8 {
        self as u8
    }

    const fn bit(self) -> u16 {
        1 << (self as u8)
    }
}

// Each constraint's code is its index in `ALL` (the slack arrays, the typed arrays and
// `Violations::first` rely on it), and a `Violations` set holds every constraint in its u16.
const _: () = {
    let mut i = 0;
    while i < Constraint::ALL.len() {
        assert!(Constraint::ALL[i] as usize == i);
        i += 1;
    }
    assert!(Constraint::ALL.len() <= u16::BITS as usize);
};

impl fmt::Display for Constraint {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(feature = "serde")]
impl Serialize for Constraint {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.name())
    }
}

/// The set of constraints a pose breaks; empty means valid. Serialises as a list of names.
///
/// ```
/// use vertebra::{Constraint, Violations};
/// let v = Violations::EMPTY.with(Constraint::RodRod).with(Constraint::ConeB1);
/// assert_eq!(v.names(), vec!["cone_b1", "rod_rod"]);
/// assert_eq!(v.first(), Some(Constraint::ConeB1));
/// assert!(!v.is_empty() && v.contains(Constraint::RodRod));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Violations(u16);

impl Violations {
    /// No constraint broken.
    pub const EMPTY: Violations = Violations(0);

    /// This set plus `c`.
    #[inline]
    pub const fn with(self, c: Constraint) -> Self {
        Violations(self.0 | c.bit())
    }

    /// This set plus `c` when `broken`.
    #[inline]
    pub(crate) const fn with_if(self, c: Constraint, broken: bool) -> Self {
        Violations(self.0 | (c.bit() * broken as u16))
    }

    /// True when no constraint is broken: the pose is valid.
    #[inline]
    pub const fn is_empty(self) -> bool {
        self.0 == 0
    }

    /// Whether `c` is broken.
    #[inline]
    pub const fn contains(self, c: Constraint) -> bool {
        self.0 & c.bit() != 0
    }

    /// The first broken constraint in check order.
    #[inline]
    pub fn first(self) -> Option<Constraint> {
        (self.0 != 0).then(|| Constraint::ALL[self.0.trailing_zeros() as usize])
    }

    /// The broken constraints, in check order.
    pub fn iter(self) -> impl Iterator<Item = Constraint> {
        Constraint::ALL
            .into_iter()
            .filter(move |c| self.contains(*c))
    }

    /// Their names.
    pub fn names(self) -> Vec<&'static str> {
        self.iter().map(Constraint::name).collect()
    }

    /// The raw bit set (bit k is `Constraint::ALL[k]`), for typed arrays.
    pub const fn bits(self) -> u16 {
        self.0
    }
}

#[cfg(feature = "serde")]
impl Serialize for Violations {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(self.iter())
    }
}
