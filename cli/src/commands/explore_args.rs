//! What `compare`, `sweep` and `optimize` share: the resolution each design is measured at
//! (`vertebra::explore::ExploreOptions`, its ranges those of `WorkspaceOptions::RANGES` in
//! degrees), the metrics' JSON form, and a JSON document written piece by piece (so rows
//! stream out as designs finish and Ctrl-C stops between designs).

use super::workspace::{resolution_flag, GivenResolution};
use crate::design_file::FileResolution;
use crate::error::CliError;
use crate::options::{parse_count, parse_finite, Context, Units};
use crate::output::render;
use clap::Args;
use serde::Serialize;
use std::io::Write;
use vertebra::explore::{DesignMetrics, ExploreOptions};
use vertebra::VertebraError;

/// The resolution of each design's workspace and samples (defaults: 90 rays, 2° slices, no
/// star-shape scan, 4 samples per ray).
#[derive(Args, Debug, Clone)]
#[command(next_help_heading = "Resolution of each design")]
pub struct ExploreArgs {
    /// Distance between torsion slices, degrees, in [0.00573, 180] [default: 2]
    #[arg(long, value_parser = parse_finite, allow_hyphen_values = true)]
    torsion_step_deg: Option<f64>,
    /// Rays per slice, from 3 to 100000 [default: 90]
    #[arg(long, value_parser = parse_count, allow_hyphen_values = true)]
    rays: Option<usize>,
    /// Boundary tolerance along each ray, degrees, in [5.73e-8, 5.729] [default: 0.01]
    #[arg(long, value_parser = parse_finite, allow_hyphen_values = true)]
    tolerance_deg: Option<f64>,
    /// Step of the star-shape scan, degrees, 0 (off) or in [5.73e-8, 57.29], and at least
    /// --tolerance-deg [default: 0]
    #[arg(long, value_parser = parse_finite, allow_hyphen_values = true)]
    star_scan_step_deg: Option<f64>,
    /// How far beyond each boundary the scan looks, degrees, in [0, 360] [default: 10]
    #[arg(long, value_parser = parse_finite, allow_hyphen_values = true)]
    star_scan_extent_deg: Option<f64>,
    /// The largest |torsion| computed, degrees, in (0, 180] [default: 180]
    #[arg(long, value_parser = parse_finite, allow_hyphen_values = true)]
    max_torsion_deg: Option<f64>,
    /// Interior samples per ray of each slice (dexterity, det A), from 1 to 64
    #[arg(long, default_value_t = 4, value_parser = parse_count, allow_hyphen_values = true)]
    radial_samples: usize,
    /// Use one core (the results are the same on every core)
    #[arg(long)]
    serial: bool,
}

/// The defaults of the explorations: 2°, 0.01°, no star scan, 10°, 180°, 90 rays.
const DEFAULTS: ([f64; 5], usize) = ([2.0, 0.01, 0.0, 10.0, 180.0], 90);

/// The flag of a core field of `ExploreOptions` (`workspace.*`: each design's resolution) or
/// of the job (`extra`: the command's own fields and flags, found before the resolution's:
/// `optimize`'s `tolerance` is its own `--tolerance`, not the workspace's `--tolerance-deg`).
pub fn flag_of(field: &str, extra: &[(&str, &str)]) -> String {
    let own = || {
        extra
            .iter()
            .find(|(_, core)| *core == field)
            .map(|(flag, _)| *flag)
    };
    let known = match field.strip_prefix("workspace.") {
        Some(f) => resolution_flag(f),
        None => own().or_else(|| match field {
            "radialSamples" => Some("--radial-samples"),
            f => resolution_flag(f),
        }),
    };
    known.map_or_else(|| field.to_string(), str::to_string)
}

impl ExploreArgs {
    fn given(&self) -> GivenResolution {
        GivenResolution {
            degrees: [
                self.torsion_step_deg,
                self.tolerance_deg,
                self.star_scan_step_deg,
                self.star_scan_extent_deg,
                self.max_torsion_deg,
            ],
            rays: self.rays,
        }
    }

    /// The core's options of the command's design (the first design file's resolution where
    /// no flag is given), each degree flag checked against its range in degrees.
    pub fn options(&self, ctx: &Context) -> Result<ExploreOptions, CliError> {
        self.options_for(ctx, &ctx.resolution)
    }

    /// The core's options of a design whose file asks for `file`: each flag given, else the
    /// file's value, else the default.
    pub fn options_for(
        &self,
        ctx: &Context,
        file: &FileResolution,
    ) -> Result<ExploreOptions, CliError> {
        let o = ExploreOptions {
            workspace: self.given().options(DEFAULTS, file, ctx.max_work)?,
            radial_samples: self.radial_samples,
            parallel: !self.serial,
            max_work: ctx.max_work,
        };
        o.validate().map_err(|e| self.error(&e, &o, &[]))
    }

    /// A core error about a job at options `o` as one line naming the flag.
    pub fn error(&self, e: &VertebraError, o: &ExploreOptions, extra: &[(&str, &str)]) -> CliError {
        let flag = flag_of(e.field(), extra);
        match e {
            VertebraError::Inconsistent { .. } if e.field().starts_with("workspace.") => {
                self.given().star_scan_error(&flag, &o.workspace)
            }
            _ => CliError::from_core(&flag, e),
        }
    }
}

/// One constraint's share of the boundary.
#[derive(Serialize)]
pub struct ShareOut {
    /// The constraint's name, `none` for rays that reach tilt = 180° valid.
    constraint: &'static str,
    share: f64,
}

/// The margin to the swimming envelope.
#[derive(Serialize)]
pub struct EnvelopeOut {
    scale: f64,
    margin: f64,
    binding: Option<&'static str>,
}

/// The metrics of one design, angles in the user's unit.
#[derive(Serialize)]
pub struct MetricsOut {
    torsion_range: Option<[f64; 2]>,
    torsion_span: f64,
    volume_rad3: f64,
    volume_deg3: f64,
    so3_fraction: f64,
    joint_ranges: Option<[[f64; 2]; 3]>,
    joint_ranges_from_home: Option<[[f64; 2]; 3]>,
    mean_dexterity: Option<f64>,
    min_dexterity: Option<f64>,
    min_abs_det_a: Option<f64>,
    bound_by: Vec<ShareOut>,
    envelope: EnvelopeOut,
    slices: usize,
    samples: usize,
    invalid_samples: usize,
    star_shaped: bool,
}

fn ranges(r: Option<[[f64; 2]; 3]>, u: Units) -> Option<[[f64; 2]; 3]> {
    r.map(|r| r.map(|x| x.map(|a| u.output(a))))
}

impl MetricsOut {
    /// The JSON form of `m`.
    pub fn new(m: &DesignMetrics, u: Units) -> Self {
        MetricsOut {
            torsion_range: m.torsion_range.map(|r| r.map(|a| u.output(a))),
            torsion_span: u.output(m.torsion_span),
            volume_rad3: m.volume,
            volume_deg3: m.volume_deg3,
            so3_fraction: m.so3_fraction,
            joint_ranges: ranges(m.joint_ranges, u),
            joint_ranges_from_home: ranges(m.joint_ranges_from_home, u),
            mean_dexterity: m.mean_dexterity,
            min_dexterity: m.min_dexterity,
            min_abs_det_a: m.min_abs_det_a,
            bound_by: m
                .bound_by
                .iter()
                .map(|b| ShareOut {
                    constraint: b.constraint.map_or("none", |c| c.name()),
                    share: b.share,
                })
                .collect(),
            envelope: EnvelopeOut {
                scale: m.envelope.scale,
                margin: m.envelope.margin,
                binding: m.envelope.binding.map(|c| c.name()),
            },
            slices: m.slices,
            samples: m.samples,
            invalid_samples: m.invalid_samples,
            star_shaped: m.star_shaped,
        }
    }
}

/// A JSON object written field by field, with one array streamed item by item; `--pretty`
/// output is what serde_json's pretty printer would give for the whole document.
pub struct JsonStream<'a> {
    out: &'a mut dyn Write,
    pretty: bool,
    fields: usize,
    items: Option<usize>,
}

impl<'a> JsonStream<'a> {
    /// Opens the object.
    pub fn new(out: &'a mut dyn Write, pretty: bool) -> Result<Self, CliError> {
        let mut s = JsonStream {
            out,
            pretty,
            fields: 0,
            items: None,
        };
        s.raw("{")?;
        Ok(s)
    }

    fn raw(&mut self, text: &str) -> Result<(), CliError> {
        self.out
            .write_all(text.as_bytes())
            .map_err(|e| CliError::output(&e))
    }

    /// `value` rendered and indented by `depth` levels after its first line.
    fn value<T: Serialize>(&self, value: &T, depth: usize) -> Result<String, CliError> {
        let text = render(value, self.pretty)?;
        Ok(if self.pretty {
            text.replace('\n', &format!("\n{}", "  ".repeat(depth)))
        } else {
            text
        })
    }

    fn key(&mut self, name: &str) -> Result<(), CliError> {
        let sep = if self.fields > 0 { "," } else { "" };
        let key =
            serde_json::to_string(name).map_err(|e| CliError::new("output", e.to_string()))?;
        let text = if self.pretty {
            format!("{sep}\n  {key}: ")
        } else {
            format!("{sep}{key}:")
        };
        self.fields += 1;
        self.raw(&text)
    }

    /// One field.
    pub fn field<T: Serialize>(&mut self, name: &str, value: &T) -> Result<(), CliError> {
        self.key(name)?;
        let v = self.value(value, 1)?;
        self.raw(&v)
    }

    /// Opens the streamed array `name`.
    pub fn begin_array(&mut self, name: &str) -> Result<(), CliError> {
        self.key(name)?;
        self.items = Some(0);
        self.raw("[")
    }

    /// One item of the open array, flushed at once.
    pub fn item<T: Serialize>(&mut self, value: &T) -> Result<(), CliError> {
        let n = self.items.unwrap_or(0);
        let sep = if n > 0 { "," } else { "" };
        let v = self.value(value, 2)?;
        let text = if self.pretty {
            format!("{sep}\n    {v}")
        } else {
            format!("{sep}{v}")
        };
        self.items = Some(n + 1);
        self.raw(&text)?;
        self.out.flush().map_err(|e| CliError::output(&e))
    }

    /// Closes the open array.
    pub fn end_array(&mut self) -> Result<(), CliError> {
        let n = self.items.take().unwrap_or(0);
        let text = if self.pretty && n > 0 { "\n  ]" } else { "]" };
        self.raw(text)
    }

    /// Closes the object and ends the line.
    pub fn finish(mut self) -> Result<(), CliError> {
        let text = if self.pretty && self.fields > 0 {
            "\n}\n"
        } else {
            "}\n"
        };
        self.raw(text)
    }
}

/// A CSV cell: quoted (with quotes doubled) when it holds a comma, a quote or a newline.
pub fn csv_cell(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_stream_writes_what_serde_json_would() {
        #[derive(Serialize)]
        struct Doc {
            a: u32,
            rows: Vec<[u32; 2]>,
            b: &'static str,
        }
        let doc = Doc {
            a: 1,
            rows: vec![[1, 2], [3, 4]],
            b: "x",
        };
        for pretty in [false, true] {
            let mut buf = Vec::new();
            let mut s = JsonStream::new(&mut buf, pretty).unwrap();
            s.field("a", &doc.a).unwrap();
            s.begin_array("rows").unwrap();
            for r in &doc.rows {
                s.item(r).unwrap();
            }
            s.end_array().unwrap();
            s.field("b", &doc.b).unwrap();
            s.finish().unwrap();
            let want = format!("{}\n", render(&doc, pretty).unwrap());
            assert_eq!(String::from_utf8(buf).unwrap(), want, "pretty: {pretty}");
        }
    }

    #[test]
    fn csv_cells_are_quoted_when_needed() {
        assert_eq!(csv_cell("a"), "a");
        assert_eq!(csv_cell("a, b"), "\"a, b\"");
        assert_eq!(csv_cell("say \"x\""), "\"say \"\"x\"\"\"");
    }
}
