//! Reading a design file: at most [`MAX_DESIGN_BYTES`], from a file, a FIFO or stdin (`-`),
//! within [`READ_TIMEOUT`]; parsed as strict JSON (nothing after the document, no unknown key
//! anywhere).

use crate::error::CliError;
use std::io::Read;
use std::path::Path;
use std::sync::mpsc;
use std::time::Duration;
use vertebra::{Design, DesignSpec};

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

/// Reads, parses and validates a design file. Errors name the field inside the file
/// (`design file legs[1].crankLength: must be positive, got -1`), or `--design-file` when the
/// file cannot be read, is too big or is not JSON.
pub fn load_design(path: &Path) -> Result<Design, CliError> {
    let shown = path.display().to_string();
    let bytes = read_bytes(path)
        .map_err(|e| CliError::new("--design-file", format!("cannot read `{shown}`: {e}")))?;
    parse_design(&bytes, &shown)
}

/// Parses design-file bytes (`shown` names the file in messages): strict JSON, the
/// `DesignSpec` shape, then the design's own checks.
pub fn parse_design(bytes: &[u8], shown: &str) -> Result<Design, CliError> {
    let not_json = |e: &dyn std::fmt::Display| {
        CliError::new("--design-file", format!("`{shown}` is not valid JSON: {e}"))
    };
    let text = std::str::from_utf8(bytes).map_err(|e| not_json(&e))?;
    let mut de = serde_json::Deserializer::from_str(text);
    let spec: DesignSpec = serde_path_to_error::deserialize(&mut de).map_err(|e| {
        let path = e.path().to_string();
        let inner = e.into_inner();
        if inner.is_data() {
            let field = if path == "." {
                "design file".to_string()
            } else {
                format!("design file {path}")
            };
            CliError::new(field, inner.to_string())
        } else {
            not_json(&inner)
        }
    })?;
    // Nothing but whitespace after the document.
    de.end().map_err(|e| not_json(&e))?;
    Design::new(spec).map_err(|e| CliError::from_core(&format!("design file {}", e.field()), &e))
}
