//! Maps of one torsion plane (the paper's Figs. 19–20 planes, docs/design.md "Velocities and
//! singularities"): per cell of a grid over the polar plane, validity, the first broken
//! constraint, det A and the dexterity 1/κ(J⁻¹), for colour overlays.

use crate::budget::{check_max_work, in_table, Range};
use crate::constraints::PoseChecker;
use crate::design::Design;
use crate::error::{finite, VertebraError};
use crate::jacobian::jacobians;
use crate::limits::Limits;
use crate::orientation::TiltTorsion;
use crate::violations::Constraint;

/// The grid of a [`torsion_map`]: `resolution` × `resolution` cells covering the square of
/// half-width `extent` around `center` in the polar plane (radians).
///
/// ```
/// let o = vertebra::workspace::MapOptions::default();
/// assert_eq!(o.resolution, 101);
/// assert!(o.validate().is_ok());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(
    feature = "serde",
    serde(rename_all = "camelCase", deny_unknown_fields, default)
)]
#[cfg_attr(feature = "ts", derive(tsify::Tsify))]
pub struct MapOptions {
    /// Cells per side, a whole number from 1 to 2000.
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub resolution: usize,
    /// Half-width of the square, in (0, π] (default 60°, past the presets' workspaces).
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub extent: f64,
    /// Centre of the square in the polar plane (default home, [0, 0]).
    #[cfg_attr(feature = "ts", tsify(optional, type = "[number, number]"))]
    pub center: [f64; 2],
    /// The work budget ([`crate::budget`]): the map is refused when its estimate
    /// ([`MapOptions::estimate`]) is over it; in [1, 1e12].
    #[cfg_attr(feature = "ts", tsify(optional))]
    pub max_work: f64,
}

impl Default for MapOptions {
    fn default() -> Self {
        MapOptions {
            resolution: 101,
            extent: 60f64.to_radians(),
            center: [0.0, 0.0],
            max_work: crate::budget::DEFAULT_MAX_WORK,
        }
    }
}

impl MapOptions {
    /// The ranges [`MapOptions::validate`] enforces (`resolution` a whole number; `center`
    /// any finite point).
    pub const RANGES: &'static [Range] = &[
        Range {
            field: "resolution",
            lo: 1.0,
            hi: 2000.0,
            lo_open: false,
            angle: false,
            zero_ok: false,
            text: "from 1 to 2000",
        },
        Range {
            field: "extent",
            lo: 0.0,
            hi: std::f64::consts::PI,
            lo_open: true,
            angle: true,
            zero_ok: false,
            text: "in (0, π]",
        },
    ];

    /// Rejects a grid that cannot be used, naming `resolution`, `extent` or `center[i]`.
    ///
    /// ```
    /// let o = vertebra::workspace::MapOptions { resolution: 0, ..Default::default() };
    /// assert_eq!(o.validate().unwrap_err().field(), "resolution");
    /// ```
    pub fn validate(self) -> Result<Self, VertebraError> {
        if !(1..=2000).contains(&self.resolution) {
            return Err(VertebraError::OutOfRange {
                field: "resolution".into(),
                expected: "from 1 to 2000",
                got: self.resolution as f64,
            });
        }
        in_table(Self::RANGES, "extent", self.extent)?;
        finite("center[0]", self.center[0])?;
        finite("center[1]", self.center[1])?;
        check_max_work("maxWork", self.max_work)?;
        Ok(self)
    }

    /// The polar-plane point (x, y) at the centre of cell (`col`, `row`).
    ///
    /// ```
    /// let o = vertebra::workspace::MapOptions { resolution: 2, extent: 1.0, center: [0.0, 0.0], ..Default::default() };
    /// assert_eq!(o.cell_center(0, 1), [-0.5, 0.5]);
    /// ```
    pub fn cell_center(&self, col: usize, row: usize) -> [f64; 2] {
        let h = 2.0 * self.extent / self.resolution as f64;
        [
            self.center[0] - self.extent + (col as f64 + 0.5) * h,
            self.center[1] - self.extent + (row as f64 + 0.5) * h,
        ]
    }
}

/// Per-cell data of one torsion plane, row-major: cell (col, row) at index
/// row·resolution + col, x growing with col, y with row.
#[derive(Clone, Debug, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "camelCase"))]
pub struct TorsionMap {
    /// The plane's torsion.
    pub torsion: f64,
    /// The grid.
    pub options: MapOptions,
    /// The pose is valid (home working mode, every constraint).
    pub valid: Vec<bool>,
    /// [`Constraint::code`] of the first broken constraint, 255 when valid.
    pub first_broken: Vec<u8>,
    /// det A (the paper's parallel-singularity measure, Fig. 7) in the home working mode; NaN
    /// (null in JSON) where a leg cannot reach.
    pub det_a: Vec<f64>,
    /// 1/κ(J⁻¹), 2-norm: 1 isotropic, 0 singular or unreachable (the dexterity map).
    pub inverse_condition: Vec<f64>,
}

impl TorsionMap {
    /// The first broken constraint of a cell, if any.
    pub fn first_broken_at(&self, index: usize) -> Option<Constraint> {
        Constraint::ALL
            .get(self.first_broken[index] as usize)
            .copied()
    }
}

/// The map of the plane `torsion` (docs/design.md: "1/κ as a dexterity map over each torsion
/// plane"); each cell is the pose `TiltTorsion::from_polar(x, y, torsion)` relative to home,
/// solved by [`PoseChecker::inverse_home`] and measured by [`jacobians`]. Errors name
/// `torsion`, `limits.<field>` or the grid's field.
///
/// ```
/// use vertebra::{workspace::{torsion_map, MapOptions}, Design, Limits};
/// let o = MapOptions { resolution: 3, extent: 0.3, center: [0.0, 0.0], ..Default::default() };
/// let m = torsion_map(&Design::default(), &Limits::default(), 0.0, &o).unwrap();
/// assert!(m.valid[4]); // the centre cell is home
/// assert!((m.det_a[4] - 1.0).abs() < 1e-12 && (m.inverse_condition[4] - 0.5f64.sqrt()).abs() < 1e-12);
/// ```
pub fn torsion_map(
    design: &Design,
    limits: &Limits,
    torsion: f64,
    options: &MapOptions,
) -> Result<TorsionMap, VertebraError> {
    let map = torsion_map_until(design, limits, torsion, options, &mut || false)?;
    Ok(map.expect("never stopped"))
}

/// [`torsion_map`], asking `stop` before each row: `Ok(None)` when it says so (a CLI's
/// Ctrl-C, a page's cancel).
///
/// ```
/// use vertebra::{workspace::{torsion_map_until, MapOptions}, Design, Limits};
/// let o = MapOptions::default();
/// let m = torsion_map_until(&Design::default(), &Limits::default(), 0.0, &o, &mut || true).unwrap();
/// assert!(m.is_none());
/// ```
pub fn torsion_map_until(
    design: &Design,
    limits: &Limits,
    torsion: f64,
    options: &MapOptions,
    stop: &mut dyn FnMut() -> bool,
) -> Result<Option<TorsionMap>, VertebraError> {
    finite("torsion", torsion)?;
    let limits = limits.validate().map_err(|e| e.within("limits"))?;
    let options = options.validate()?;
    options.check_budget()?;
    let checker = PoseChecker::new(design, &limits);
    let home = design.home_rotation();
    let n = options.resolution * options.resolution;
    let mut map = TorsionMap {
        torsion,
        options,
        valid: Vec::with_capacity(n),
        first_broken: Vec::with_capacity(n),
        det_a: Vec::with_capacity(n),
        inverse_condition: Vec::with_capacity(n),
    };
    for row in 0..options.resolution {
        if stop() {
            return Ok(None);
        }
        for col in 0..options.resolution {
            let [x, y] = options.cell_center(col, row);
            let r = TiltTorsion::from_polar(x, y, torsion).to_rotation(&home);
            let (theta, v) = checker.inverse_home(&r);
            map.valid.push(v.is_empty());
            map.first_broken
                .push(v.first().map_or(255, Constraint::code));
            match theta {
                Some(theta) => {
                    let j = jacobians(design, &r, theta, limits.singularity_margin);
                    map.det_a.push(j.det_a);
                    map.inverse_condition.push(1.0 / j.cond_j_inv);
                }
                None => {
                    map.det_a.push(f64::NAN);
                    map.inverse_condition.push(0.0);
                }
            }
        }
    }
    Ok(Some(map))
}
