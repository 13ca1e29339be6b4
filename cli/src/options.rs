//! The options every command shares (design, limits, units) and the parsers of angle flags.
//!
//! Parsers reject bad input (NaN, ±inf, a wrong count) while clap parses, so a command only
//! ever sees finite numbers; what they reject is reported as one line naming the flag.

use crate::design_file::FileResolution;
use crate::error::CliError;
use clap::Args;
use std::path::PathBuf;
use vertebra::{Design, Limits, Preset, Rotation, TiltTorsion, YawPitchRoll};

/// Options of every command (global: they may come before or after the subcommand).
#[derive(Args, Debug, Clone)]
#[command(next_help_heading = "Design, limits and output")]
pub struct CommonArgs {
    /// Preset design: parallel-actuators, parallel-axes or orthogonal-axes
    #[arg(long, global = true, value_name = "NAME", default_value = "parallel-actuators",
          value_parser = parse_preset, conflicts_with = "design_file")]
    pub design: Preset,

    /// Custom design: a JSON file holding a DesignSpec (camelCase keys, as `vertebra::DesignSpec`)
    /// or a "vertebra-design/1" file that also carries its limits and resolution (flags given
    /// here override the file's values), at most 1 MiB; `-` reads stdin. `compare` takes it up
    /// to 16 times (one row each, under its own limits)
    #[arg(long, global = true, value_name = "FILE", allow_hyphen_values = true,
          action = clap::ArgAction::Append)]
    pub design_file: Vec<PathBuf>,

    /// Starting limits, before the flags below: `default`, or `paper-prototype` (chosen so the
    /// joint ranges match the paper's prototype: 37.3° cones, knee cones turned 14.3° towards
    /// x = 0, θ_i ≥ −17°; docs/prototype.md); given, it replaces a design file's limits
    /// [default: default, or the design file's limits]
    #[arg(long, global = true, value_name = "NAME", value_parser = parse_limits_preset)]
    pub limits: Option<Limits>,

    /// Half-angle of the joint-limit cones at B_i and C_i, degrees [default: 45]
    #[arg(long, global = true, value_name = "DEG", value_parser = parse_finite,
          allow_hyphen_values = true)]
    pub cone_limit_deg: Option<f64>,

    /// How far a knee B_i may go below its pivot A_i (L_i sin θ_i ≥ −this) [default: 0.2]
    #[arg(long, global = true, value_name = "LENGTH", value_parser = parse_finite,
          allow_hyphen_values = true)]
    pub base_clearance: Option<f64>,

    /// Least distance between the rods B_1C_1 and B_2C_2 [default: 0.1]
    #[arg(long, global = true, value_name = "LENGTH", value_parser = parse_finite,
          allow_hyphen_values = true)]
    pub rod_clearance: Option<f64>,

    /// Normalised distance kept from singularities, in [0, 1) [default: 0.05]
    #[arg(long, global = true, value_name = "MARGIN", value_parser = parse_finite,
          allow_hyphen_values = true)]
    pub singularity_margin: Option<f64>,

    /// Rotation of the knee cones' axes about A_iB_i, degrees; positive turns both towards the
    /// mid-plane x = 0, in [−180, 180] [default: 0; paper-prototype: its fitted value]
    #[arg(long, global = true, value_name = "DEG", value_parser = parse_finite,
          allow_hyphen_values = true)]
    pub knee_cone_rotation_deg: Option<f64>,

    /// Every angle in and out is in degrees (theta included), not radians
    #[arg(long, global = true)]
    pub deg: bool,

    /// Indent the JSON output
    #[arg(long, global = true)]
    pub pretty: bool,

    /// Work budget of workspace, surface, map, swim, compare, sweep and optimize: pose checks
    /// plus output numbers, in [1, 1e12]; a job whose estimate is over it is refused before it
    /// starts [default: 1e8]
    #[arg(long, global = true, value_name = "UNITS", value_parser = parse_finite,
          allow_hyphen_values = true)]
    pub max_work: Option<f64>,
}

/// Radians or degrees at the edges; radians inside.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Units {
    /// Angles in and out are degrees.
    pub deg: bool,
}

impl Units {
    /// A user-given angle (in the user's unit) in radians.
    pub fn input(self, angle: f64) -> f64 {
        if self.deg {
            angle.to_radians()
        } else {
            angle
        }
    }

    /// An output angle in the user's unit.
    pub fn output(self, angle: f64) -> f64 {
        if self.deg {
            angle.to_degrees()
        } else {
            angle
        }
    }

    /// Three angles in the user's unit.
    pub fn output3(self, angles: [f64; 3]) -> [f64; 3] {
        angles.map(|a| self.output(a))
    }
}

/// One `--design-file`, with the limits its design is measured under.
#[derive(Clone, Debug)]
pub struct FileDesign {
    /// The row's name: the file's `name`, else its path as given.
    pub name: String,
    /// The design.
    pub design: Design,
    /// Its limits: the file's (or the command line's when it has none or `--limits` is
    /// given), each limit flag given replacing its field; validated.
    pub limits: Limits,
    /// The resolution the file asks for (the command's flags, when given, replace it).
    pub workspace: FileResolution,
}

/// What a command runs against: the validated design and limits, and the angle unit.
#[derive(Clone, Debug)]
pub struct Context {
    /// The design (preset or the first file).
    pub design: Design,
    /// The design's limits, validated (the first file's own, when it has them, under the
    /// flags given).
    pub limits: Limits,
    /// The command line's limits (`--limits` and the limit flags over the defaults): those of
    /// the presets `compare` measures.
    pub base_limits: Limits,
    /// The resolution the first design file asks for (empty without one).
    pub resolution: FileResolution,
    /// Degrees or radians at the edges.
    pub units: Units,
    /// Indent the JSON output.
    pub pretty: bool,
    /// The work budget of a job (`max_work` of its options).
    pub max_work: f64,
    /// Every `--design-file`, in order (`compare`).
    pub design_files: Vec<FileDesign>,
}

/// The most `--design-file` flags (`compare`; every other command takes one).
pub const MAX_DESIGN_FILES: usize = 16;

impl CommonArgs {
    /// Builds and validates the design and the limits; `many` when the command takes several
    /// `--design-file` (at most [`MAX_DESIGN_FILES`]), else one at most.
    pub fn context(&self, many: bool) -> Result<Context, CliError> {
        let most = if many { MAX_DESIGN_FILES } else { 1 };
        if self.design_file.len() > most {
            return Err(CliError::new(
                "--design-file",
                format!(
                    "given {} times, at most {most} here{}",
                    self.design_file.len(),
                    if many {
                        ""
                    } else {
                        " (only `compare` takes several)"
                    }
                ),
            ));
        }
        let base_limits = self.limits(self.limits.unwrap_or_default())?;
        let mut design_files = Vec::with_capacity(self.design_file.len());
        for path in &self.design_file {
            let f = crate::design_file::load_design(path)?;
            let limits = match (self.limits, f.limits) {
                (None, Some(own)) => self.limits(own)?,
                _ => base_limits,
            };
            design_files.push(FileDesign {
                name: f.name.unwrap_or_else(|| path.display().to_string()),
                design: f.design,
                limits,
                workspace: f.workspace,
            });
        }
        let first = design_files.first();
        Ok(Context {
            design: first.map_or_else(|| Design::preset(self.design), |f| f.design),
            limits: first.map_or(base_limits, |f| f.limits),
            resolution: first.map_or_else(FileResolution::default, |f| f.workspace),
            base_limits,
            design_files,
            units: Units { deg: self.deg },
            pretty: self.pretty,
            max_work: self.max_work(),
        })
    }

    /// `--max-work` as given (checked by the job's options), or the default budget.
    fn max_work(&self) -> f64 {
        self.max_work.unwrap_or(vertebra::budget::DEFAULT_MAX_WORK)
    }

    /// `defaults` (the `--limits` preset, or a file's own limits) with each limit flag given
    /// replacing its field, validated.
    fn limits(&self, defaults: Limits) -> Result<Limits, CliError> {
        let limits = Limits {
            cone_limit: self
                .cone_limit_deg
                .map_or(defaults.cone_limit, f64::to_radians),
            base_clearance: self.base_clearance.unwrap_or(defaults.base_clearance),
            rod_clearance: self.rod_clearance.unwrap_or(defaults.rod_clearance),
            singularity_margin: self
                .singularity_margin
                .unwrap_or(defaults.singularity_margin),
            knee_cone_rotation: self
                .knee_cone_rotation_deg
                .map_or(defaults.knee_cone_rotation, f64::to_radians),
        };
        limits.validate().map_err(|e| match e.field() {
            // The core speaks radians; the flag is in degrees.
            "coneLimit" => CliError::new(
                "--cone-limit-deg",
                format!(
                    "must be in (0, 180], got {}",
                    self.cone_limit_deg.unwrap_or(f64::NAN)
                ),
            ),
            "baseClearance" => CliError::from_core("--base-clearance", &e),
            "rodClearance" => CliError::from_core("--rod-clearance", &e),
            "singularityMargin" => CliError::from_core("--singularity-margin", &e),
            "kneeConeRotation" => CliError::new(
                "--knee-cone-rotation-deg",
                format!(
                    "must be in [-180, 180], got {}",
                    self.knee_cone_rotation_deg.unwrap_or(f64::NAN)
                ),
            ),
            other => CliError::from_core(&format!("limits.{other}"), &e),
        })
    }
}

/// One orientation, as leg-3 angles or as tilt-and-torsion relative to the design's home.
#[derive(Args, Debug, Clone)]
#[command(next_help_heading = "Orientation (--yaw --pitch --roll, or --azimuth --tilt --torsion)")]
pub struct OrientationArgs {
    /// Leg-3 yaw (θ3): R = Rz(yaw) Ry(pitch) Rx(roll)
    #[arg(long, value_name = "ANGLE", value_parser = parse_finite, allow_hyphen_values = true,
          conflicts_with_all = ["azimuth", "tilt", "torsion"])]
    pub yaw: Option<f64>,
    /// Leg-3 pitch
    #[arg(long, value_name = "ANGLE", value_parser = parse_finite, allow_hyphen_values = true,
          conflicts_with_all = ["azimuth", "tilt", "torsion"])]
    pub pitch: Option<f64>,
    /// Leg-3 roll
    #[arg(long, value_name = "ANGLE", value_parser = parse_finite, allow_hyphen_values = true,
          conflicts_with_all = ["azimuth", "tilt", "torsion"])]
    pub roll: Option<f64>,
    /// T&T azimuth, relative to the design's home: R = Rz(az) Ry(tilt) Rz(torsion − az) R_home
    #[arg(long, value_name = "ANGLE", value_parser = parse_finite, allow_hyphen_values = true)]
    pub azimuth: Option<f64>,
    /// T&T tilt, relative to home
    #[arg(long, value_name = "ANGLE", value_parser = parse_finite, allow_hyphen_values = true)]
    pub tilt: Option<f64>,
    /// T&T torsion, relative to home
    #[arg(long, value_name = "ANGLE", value_parser = parse_finite, allow_hyphen_values = true)]
    pub torsion: Option<f64>,
}

impl OrientationArgs {
    /// The rotation `fixed_from_mobile` these flags describe. Needs all three of one set
    /// (clap already refuses a mix of the two sets).
    pub fn rotation(&self, ctx: &Context) -> Result<Rotation, CliError> {
        let ypr = [
            ("--yaw", self.yaw),
            ("--pitch", self.pitch),
            ("--roll", self.roll),
        ];
        let tt = [
            ("--azimuth", self.azimuth),
            ("--tilt", self.tilt),
            ("--torsion", self.torsion),
        ];
        let given = |set: &[(&str, Option<f64>); 3]| set.iter().any(|(_, v)| v.is_some());
        if given(&ypr) {
            let [yaw, pitch, roll] = all_three(&ypr, ctx.units)?;
            Ok(YawPitchRoll::new(yaw, pitch, roll).to_rotation())
        } else if given(&tt) {
            let [azimuth, tilt, torsion] = all_three(&tt, ctx.units)?;
            Ok(TiltTorsion::new(azimuth, tilt, torsion).to_rotation(&ctx.design.home_rotation()))
        } else {
            Err(CliError::new(
                "--yaw",
                "no orientation given: use --yaw, --pitch and --roll, or --azimuth, --tilt and \
                 --torsion",
            ))
        }
    }
}

/// The three angles of one set, in radians, naming the first missing flag.
fn all_three(set: &[(&str, Option<f64>); 3], units: Units) -> Result<[f64; 3], CliError> {
    let mut angles = [0.0; 3];
    for (angle, (flag, value)) in angles.iter_mut().zip(set) {
        let value = value.ok_or_else(|| {
            let names: Vec<&str> = set.iter().map(|(f, _)| *f).collect();
            CliError::new(*flag, format!("missing ({} go together)", names.join(", ")))
        })?;
        *angle = units.input(value);
    }
    Ok(angles)
}

/// A finite number (NaN and ±inf rejected).
pub fn parse_finite(s: &str) -> Result<f64, String> {
    let x: f64 = s
        .trim()
        .parse()
        .map_err(|_| format!("not a number: `{s}`"))?;
    if x.is_finite() {
        Ok(x)
    } else {
        Err(format!("must be a finite number, got {s}"))
    }
}

/// A whole number (a count such as `--rays`); negative and fractional values are named.
pub fn parse_count(s: &str) -> Result<usize, String> {
    let t = s.trim();
    if let Ok(n) = t.parse::<usize>() {
        return Ok(n);
    }
    match t.parse::<f64>() {
        Ok(x) if x.is_finite() => Err(format!("must be a whole number ≥ 0, got {t}")),
        _ => Err(format!("not a whole number: `{s}`")),
    }
}

/// A flag in degrees checked against the range of a core field (bounds shown and enforced
/// in degrees, see [`vertebra::budget::Range::degrees`]); the value in radians.
pub fn check_degrees(
    flag: &str,
    deg: f64,
    range: &vertebra::budget::Range,
) -> Result<f64, CliError> {
    if range.contains_degrees(deg) {
        Ok(range.radians_of(deg))
    } else {
        Err(CliError::new(
            flag,
            format!(
                "must be {}, got {}",
                range.degrees_text(),
                vertebra::budget::number(deg)
            ),
        ))
    }
}

/// Three comma-separated finite numbers, `T1,T2,T3`.
pub fn parse_theta(s: &str) -> Result<[f64; 3], String> {
    let parts: Vec<&str> = s.split(',').collect();
    if parts.len() != 3 {
        return Err(format!("needs 3 values, got {}", parts.len()));
    }
    let mut theta = [0.0; 3];
    for (i, p) in parts.iter().enumerate() {
        theta[i] = parse_finite(p).map_err(|e| format!("theta[{i}] {e}"))?;
    }
    Ok(theta)
}

/// A preset name.
pub fn parse_preset(s: &str) -> Result<Preset, String> {
    s.parse().map_err(|_| {
        let names: Vec<&str> = Preset::ALL.iter().map(|p| p.name()).collect();
        format!("unknown design `{s}`, expected one of {}", names.join(", "))
    })
}

/// The limits preset named `s`: `default` or `paper-prototype`.
pub fn parse_limits_preset(s: &str) -> Result<Limits, String> {
    match s {
        "default" => Ok(Limits::default()),
        "paper-prototype" => Ok(Limits::paper_prototype()),
        other => Err(format!(
            "unknown limits `{other}`, expected one of default, paper-prototype"
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn theta_needs_exactly_three_finite_values() {
        assert_eq!(parse_theta("0.1,-0.2,3"), Ok([0.1, -0.2, 3.0]));
        assert_eq!(parse_theta("1,2"), Err("needs 3 values, got 2".into()));
        assert_eq!(parse_theta("1,2,3,4"), Err("needs 3 values, got 4".into()));
        assert!(parse_theta("1,nan,3").unwrap_err().starts_with("theta[1]"));
        assert!(parse_theta("1,2,").unwrap_err().starts_with("theta[2]"));
    }

    #[test]
    fn finite_rejects_nan_and_infinity() {
        assert_eq!(parse_finite(" 1.5"), Ok(1.5));
        for bad in ["nan", "NaN", "inf", "-inf", "infinity", "1e999", "x", ""] {
            assert!(parse_finite(bad).is_err(), "{bad}");
        }
    }

    #[test]
    fn degrees_convert_at_the_edges() {
        let u = Units { deg: true };
        assert!((u.input(180.0) - std::f64::consts::PI).abs() < 1e-15);
        assert_eq!(u.output(std::f64::consts::PI), 180.0);
        assert_eq!(Units { deg: false }.input(2.0), 2.0);
    }
}
