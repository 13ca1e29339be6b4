//! The wasm side's own caps on workspace work, so that no accepted option makes a call trap
//! (out of memory) or run without end: every `Workspace.step()` and `workspaceSlice` traces one
//! slice, whose pose checks the core bounds from the options (`WorkspaceOptions::
//! slice_check_bound`); a whole sweep stores `slices × rays` boundary points. What stays here
//! is the caps, the field to blame and the JS-facing messages.
//!
//! The core's work budget (issue 12) estimates and refuses jobs for CLI and wasm alike; these
//! bounds stay as the per-step cap of the stepped `Workspace` (a step never runs unbounded, as
//! the issue asks) and as a memory guard.

use vertebra::workspace as ws;
use wasm_bindgen::JsError;

/// Most pose checks one slice (one `step()`, one `workspaceSlice`) may make, upper bound.
pub const MAX_STEP_CHECKS: f64 = 5e7;
/// Most pose checks one call may make when it runs a whole sweep (`computeWorkspace`,
/// `Workspace.result()` before the sweep is over), upper bound.
pub const MAX_SWEEP_CHECKS: f64 = 2e9;
/// Most boundary points (slices × rays) a sweep may store (≈ 90 bytes each, plus a mesh).
pub const MAX_POINTS: f64 = 2e6;

/// The field to blame: the first of `candidates` the caller gave, else the first.
fn blame(given: &[String], candidates: &[&'static str]) -> &'static str {
    candidates
        .iter()
        .copied()
        .find(|f| given.iter().any(|g| g == f))
        .unwrap_or(candidates[0])
}

/// Refuses options whose one slice could exceed [`MAX_STEP_CHECKS`] (naming the given field
/// that drives the cost), and, when `sweep`, whose whole sweep could store more than
/// [`MAX_POINTS`] points.
pub fn check(o: &ws::WorkspaceOptions, given: &[String], sweep: bool) -> Result<(), JsError> {
    let per_slice = o.slice_check_bound();
    if per_slice > MAX_STEP_CHECKS {
        let scan = o.star_scan_check_bound();
        let field = if scan > per_slice / 2.0 {
            blame(given, &["starScanStep", "starScanExtent", "rays"])
        } else {
            blame(given, &["rays", "tolerance"])
        };
        return Err(JsError::new(&format!(
            "options.{field}: one slice would take up to {per_slice:.3e} pose checks, at most \
             {MAX_STEP_CHECKS:.0e} (fewer rays, a coarser tolerance or starScanStep)"
        )));
    }
    let points = o.max_slices() * o.rays as f64;
    if sweep && points > MAX_POINTS {
        let field = blame(given, &["rays", "torsionStep", "maxTorsion"]);
        return Err(JsError::new(&format!(
            "options.{field}: the sweep would store up to {points:.3e} boundary points (slices × \
             rays), at most {MAX_POINTS:.0e} (fewer rays or a larger torsionStep)"
        )));
    }
    Ok(())
}

/// Refuses to run the rest of a sweep in one call when it could exceed [`MAX_SWEEP_CHECKS`].
pub fn check_sweep(
    o: &ws::WorkspaceOptions,
    given: &[String],
    slices_left: f64,
) -> Result<(), JsError> {
    let per_slice = o.slice_check_bound();
    let checks = slices_left * per_slice;
    if checks > MAX_SWEEP_CHECKS {
        let field = if o.star_scan_check_bound() > per_slice / 2.0 {
            blame(given, &["starScanStep", "torsionStep", "rays", "tolerance"])
        } else {
            blame(given, &["rays", "torsionStep", "tolerance", "maxTorsion"])
        };
        return Err(JsError::new(&format!(
            "options.{field}: the sweep would take up to {checks:.3e} pose checks in one call, \
             at most {MAX_SWEEP_CHECKS:.0e}: use new Workspace(...) and step() it, or coarser options"
        )));
    }
    Ok(())
}
