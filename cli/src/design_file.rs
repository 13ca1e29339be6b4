//! Reading a design file: at most [`MAX_DESIGN_BYTES`], from a file, a FIFO or stdin (`-`),
//! within [`READ_TIMEOUT`]; parsed as strict JSON (nothing after the document, no unknown key
//! anywhere). Two forms (docs/design-file.md): a bare `DesignSpec`, or the versioned wrapper
//! `{"format": "vertebra-design/1", "name"?, "design", "limits"?, "workspace"?}` that carries
//! the design's own limits and the resolution it is measured at.

use crate::error::CliError;
use serde::{Deserialize, Serialize};
use std::io::Read;
use std::path::Path;
use std::sync::mpsc;
use std::time::Duration;
use vertebra::workspace::WorkspaceOptions;
use vertebra::{Design, DesignSpec, Limits};

/// The `format` of the wrapper form this CLI reads and the page writes.
pub const FORMAT: &str = "vertebra-design/1";
/// The longest `name`, in characters (the page's limit).
pub const MAX_NAME_CHARS: usize = 60;

/// The largest design file read: 1 MiB (a design is about 600 bytes).
pub const MAX_DESIGN_BYTES: u64 = 1024 * 1024;
/// How long a read may wait (a FIFO with no writer, a silent stdin): 10 s.
pub const READ_TIMEOUT: Duration = Duration::from_secs(10);

/// At most `max` bytes of `reader`, or an error when there are more.
fn read_capped(mut reader: impl Read, max: u64) -> Result<Vec<u8>, String> {
    let mut bytes = Vec::new();
    reader
        .by_ref()
        .take(max + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| e.to_string())?;
    if bytes.len() as u64 > max {
        return Err(format!("larger than {max} bytes"));
    }
    Ok(bytes)
}

/// The bytes of `path` (`-`: stdin), capped and within the timeout. The read runs on a
/// helper thread so that an open or read that never returns (a FIFO nobody writes) is given
/// up on; the process exits soon after anyway.
fn read_bytes(path: &Path) -> Result<Vec<u8>, String> {
    let path = path.to_path_buf();
    let (tx, rx) = mpsc::channel();
    std::thread::spawn(move || {
        let result = if path.as_os_str() == "-" {
            read_capped(std::io::stdin().lock(), MAX_DESIGN_BYTES)
        } else {
            std::fs::File::open(&path)
                .map_err(|e| e.to_string())
                .and_then(|f| {
                    let is_dir = f.metadata().map(|m| m.is_dir()).unwrap_or(false);
                    if is_dir {
                        Err("is a directory".to_string())
                    } else {
                        read_capped(f, MAX_DESIGN_BYTES)
                    }
                })
        };
        let _ = tx.send(result);
    });
    rx.recv_timeout(READ_TIMEOUT).unwrap_or_else(|_| {
        Err(format!(
            "nothing to read within {} s",
            READ_TIMEOUT.as_secs()
        ))
    })
}

/// The workspace resolution a design file may carry: the fields of `WorkspaceOptions` in
/// radians, each optional (a missing one is the command's flag or default), and no `maxWork`
/// (the work budget is the command's `--max-work`, never the file's).
#[derive(Clone, Copy, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
pub struct FileResolution {
    /// Distance between torsion slices.
    pub torsion_step: Option<f64>,
    /// Rays per slice.
    pub rays: Option<usize>,
    /// Boundary tolerance along each ray.
    pub tolerance: Option<f64>,
    /// Step of the star-shape scan (0: off).
    pub star_scan_step: Option<f64>,
    /// How far beyond each boundary the scan looks.
    pub star_scan_extent: Option<f64>,
    /// The largest |torsion| computed.
    pub max_torsion: Option<f64>,
}

impl FileResolution {
    /// `base` with the fields this file gives.
    pub fn apply(&self, base: WorkspaceOptions) -> WorkspaceOptions {
        WorkspaceOptions {
            torsion_step: self.torsion_step.unwrap_or(base.torsion_step),
            rays: self.rays.unwrap_or(base.rays),
            tolerance: self.tolerance.unwrap_or(base.tolerance),
            star_scan_step: self.star_scan_step.unwrap_or(base.star_scan_step),
            star_scan_extent: self.star_scan_extent.unwrap_or(base.star_scan_extent),
            max_torsion: self.max_torsion.unwrap_or(base.max_torsion),
            ..base
        }
    }
}

/// The wrapper form as written (validated after).
#[derive(Deserialize)]
#[serde(rename_all = "camelCase", deny_unknown_fields)]
struct Wrapper {
    #[allow(dead_code)] // checked before, from the parsed value
    format: String,
    #[serde(default)]
    name: Option<String>,
    design: DesignSpec,
    #[serde(default)]
    limits: Option<Limits>,
    #[serde(default)]
    workspace: Option<FileResolution>,
}

/// A design file, read and validated.
#[derive(Clone, Debug, PartialEq)]
pub struct DesignFile {
    /// The file's `name` (the wrapper form only).
    pub name: Option<String>,
    /// The design.
    pub design: Design,
    /// The design's own limits (the wrapper form only), validated.
    pub limits: Option<Limits>,
    /// The resolution the file asks for (empty for a bare file).
    pub workspace: FileResolution,
}

/// Reads, parses and validates a design file. Errors name the field inside the file
/// (`design file legs[1].crankLength: must be positive, got -1`, `design file
/// limits.coneLimit: …`), or `--design-file` when the file cannot be read, is too big or is
/// not JSON.
pub fn load_design(path: &Path) -> Result<DesignFile, CliError> {
    let shown = path.display().to_string();
    let bytes = read_bytes(path)
        .map_err(|e| CliError::new("--design-file", format!("cannot read `{shown}`: {e}")))?;
    parse_design(&bytes, &shown).map_err(|e| {
        if e.to_string().starts_with("design file") {
            e.in_file(&shown)
        } else {
            e
        }
    })
}

/// `design file PATH` (`design file` for the document itself).
fn field_name(path: &str) -> String {
    if path == "." || path.is_empty() {
        "design file".to_string()
    } else {
        format!("design file {path}")
    }
}

/// Strict JSON of type `T` from `text` (nothing after the document); a data error names the
/// path inside the file.
fn strict<T: serde::de::DeserializeOwned>(text: &str, shown: &str) -> Result<T, CliError> {
    let not_json = |e: &dyn std::fmt::Display| {
        CliError::new("--design-file", format!("`{shown}` is not valid JSON: {e}"))
    };
    let mut de = serde_json::Deserializer::from_str(text);
    let value: T = serde_path_to_error::deserialize(&mut de).map_err(|e| {
        let path = e.path().to_string();
        let inner = e.into_inner();
        if inner.is_data() {
            CliError::new(field_name(&path), inner.to_string())
        } else {
            not_json(&inner)
        }
    })?;
    // Nothing but whitespace after the document.
    de.end().map_err(|e| not_json(&e))?;
    Ok(value)
}

/// Parses design-file bytes (`shown` names the file in messages): strict JSON, the bare
/// `DesignSpec` or the [`FORMAT`] wrapper, then the design's, limits' and resolution's own
/// checks.
pub fn parse_design(bytes: &[u8], shown: &str) -> Result<DesignFile, CliError> {
    let text = std::str::from_utf8(bytes)
        .map_err(|e| CliError::new("--design-file", format!("`{shown}` is not valid JSON: {e}")))?;
    // Which form: the parsed document's top-level keys (the document is parsed again as its
    // type, so duplicate keys and the paths of errors are the typed parser's).
    let value: serde_json::Value = strict(text, shown)?;
    let wrapped = match &value {
        serde_json::Value::Object(map) => match map.get("format") {
            Some(serde_json::Value::String(f)) if f == FORMAT => true,
            Some(serde_json::Value::String(f)) => {
                return Err(CliError::new(
                    "design file format",
                    format!(
                        "unsupported version `{f}`, this vertebra reads `{FORMAT}` (or a bare \
                         design)"
                    ),
                ))
            }
            Some(_) => {
                return Err(CliError::new(
                    "design file format",
                    format!("must be the text `{FORMAT}`"),
                ))
            }
            None if ["design", "limits", "workspace", "name"]
                .iter()
                .any(|k| map.contains_key(*k)) =>
            {
                return Err(CliError::new(
                    "design file format",
                    format!(
                        "missing: a file with `design`, `limits`, `workspace` or `name` starts \
                         with \"format\": \"{FORMAT}\""
                    ),
                ))
            }
            None => false,
        },
        _ => false,
    };
    drop(value);
    let build = |spec: DesignSpec, prefix: &str| {
        Design::new(spec)
            .map_err(|e| CliError::from_core(&field_name(&format!("{prefix}{}", e.field())), &e))
    };
    if !wrapped {
        let spec: DesignSpec = strict(text, shown)?;
        return Ok(DesignFile {
            name: None,
            design: build(spec, "")?,
            limits: None,
            workspace: FileResolution::default(),
        });
    }
    let w: Wrapper = strict(text, shown)?;
    if let Some(name) = &w.name {
        let n = name.chars().count();
        if n == 0 || n > MAX_NAME_CHARS || name.chars().any(char::is_control) {
            return Err(CliError::new(
                "design file name",
                format!(
                    "must be 1 to {MAX_NAME_CHARS} characters and no control character, got {n} \
                     characters"
                ),
            ));
        }
    }
    let design = build(w.design, "design.")?;
    let limits = w
        .limits
        .map(|l| {
            l.validate()
                .map_err(|e| CliError::from_core(&field_name(&format!("limits.{}", e.field())), &e))
        })
        .transpose()?;
    let workspace = w.workspace.unwrap_or_default();
    // Each value the file gives is checked against the core's ranges, the star scan (off
    // unless given) against the tolerance (the command's flags may still replace some: the
    // merged options are checked again by the command).
    workspace
        .apply(WorkspaceOptions {
            max_work: vertebra::budget::MAX_WORK_CEILING,
            star_scan_step: 0.0,
            ..WorkspaceOptions::default()
        })
        .validate()
        .map_err(|e| CliError::from_core(&field_name(&format!("workspace.{}", e.field())), &e))?;
    Ok(DesignFile {
        name: w.name,
        design,
        limits,
        workspace,
    })
}
