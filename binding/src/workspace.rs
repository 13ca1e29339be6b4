//! The workspace job (the paper's last section, Figs. 18–21): an incremental `Workspace` a page
//! or worker steps through (progress, time slices, cancel by dropping it), the joint space,
//! closed meshes with STL/OBJ text. Bulk data is typed arrays. Slices and maps of one plane are
//! `Design` methods ([`super::design_workspace`]).

use super::plain::Plain;
use super::workspace_types::{
    DisplayMeshes, JointSpace, MeshData, SliceData, Surface, WorkspaceData,
};
use super::{budget, core_error, number, parse, parse_or_default, to_js};
use std::cell::{RefCell, RefMut};
use vertebra::workspace::{self as ws, WorkspaceBuilder};
use wasm_bindgen::prelude::*;

/// The `options` of a workspace job (`undefined` or `null`: every default), validated, with
/// the keys the caller gave (the budget's messages name only those). An absent `starScanStep`
/// follows a coarse tolerance (it may not be finer), so that `{tolerance: 0.1}` alone is
/// accepted and an error names only fields given.
pub(crate) fn workspace_options(
    value: &JsValue,
) -> Result<(ws::WorkspaceOptions, Vec<String>), JsError> {
    let (mut o, given) = parse_or_default::<ws::WorkspaceOptions>(value, "options")?;
    if !given.iter().any(|k| k == "starScanStep") {
        o.star_scan_step = o.star_scan_step.max(o.tolerance).min(1.0);
    }
    let o = o.validate().map_err(|e| core_error(e, "options"))?;
    Ok((o, given))
}

/// The default workspace options: the paper's resolution made finer (1° torsion step, 360
/// rays, 0.01° tolerance, 2° star-shape scan, torsion up to π).
#[wasm_bindgen(js_name = defaultWorkspaceOptions, unchecked_return_type = "Required<WorkspaceOptions>")]
pub fn default_workspace_options() -> Result<JsValue, JsError> {
    to_js(&ws::WorkspaceOptions::default())
}

/// The paper's workspace algorithm one slice at a time: `step()` computes the next slice
/// (torsion 0, +step, … until the centre is invalid or the torsion limit, then −step, …) and
/// returns it, `null` when the sweep is over; `progress()` says how far it is; `result()`,
/// the meshes and the exports finish the sweep first. Cancel by calling `free()`.
#[wasm_bindgen(js_name = Workspace)]
pub struct WorkspaceHandle {
    /// Borrowed only while a method runs, after its arguments are read: a call made from
    /// inside another (from a getter of an argument) gets an error, not a wasm-bindgen panic.
    state: RefCell<State>,
    pub(crate) max_slices: usize,
    pub(crate) options: ws::WorkspaceOptions,
    /// The keys of the options given (to name a field the caller set in errors).
    pub(crate) given: Vec<String>,
}

struct State {
    /// The sweep, until it is finished.
    builder: Option<Box<WorkspaceBuilder>>,
    /// The finished workspace.
    done: Option<Box<ws::Workspace>>,
}

#[wasm_bindgen(js_class = Workspace)]
impl WorkspaceHandle {
    /// Validates everything (throws an `Error` naming the field); computes nothing yet. Options
    /// whose one slice could take more than 5·10⁷ pose checks, or whose sweep could store more
    /// than 2·10⁶ boundary points (slices × rays), are refused.
    #[wasm_bindgen(constructor)]
    pub fn new(
        #[wasm_bindgen(unchecked_param_type = "DesignSpec")] design: JsValue,
        #[wasm_bindgen(unchecked_param_type = "Limits")] limits: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "WorkspaceOptions")] options: JsValue,
    ) -> Result<WorkspaceHandle, JsError> {
        Self::of(&super::design(&design)?, &limits, &options)
    }

    /// Computes the next slice and returns it; `null` once the sweep is over. One step traces
    /// one slice: at most 5·10⁷ pose checks (the constructor refuses options that could take
    /// more).
    #[wasm_bindgen(unchecked_return_type = "SliceData | null")]
    pub fn step(&self) -> Result<JsValue, JsError> {
        let mut state = self.state()?;
        if let Some(b) = state.builder.as_mut() {
            if let Some(s) = b.next_slice() {
                return to_js(&SliceData::from(s));
            }
            self.finish(&mut state)?;
        }
        Ok(JsValue::NULL)
    }

    /// Computes slices until `ms` milliseconds of the global scope's `performance.now()` clock
    /// (a window, a worker or node) have passed, at least one while the sweep is not over, and
    /// returns them in order (empty once the sweep is over): a worker's time slice. `ms` is a
    /// finite number ≥ 0; each slice is bounded like `step()`'s.
    #[wasm_bindgen(js_name = stepFor, unchecked_return_type = "SliceData[]")]
    pub fn step_for(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] ms: JsValue,
    ) -> Result<JsValue, JsError> {
        let ms = number(&ms, "ms")?;
        if ms < 0.0 {
            return Err(JsError::new(&format!("ms: must be at least 0, got {ms}")));
        }
        let clock = super::clock::Clock::global()?;
        let end = clock.now().ok_or_else(|| {
            JsError::new("performance.now: threw or gave no finite number of milliseconds")
        })? + ms;
        let mut state = self.state()?;
        let mut slices = Vec::new();
        if let Some(b) = state.builder.as_mut() {
            loop {
                match b.next_slice() {
                    Some(s) => slices.push(SliceData::from(s)),
                    None => {
                        self.finish(&mut state)?;
                        break;
                    }
                }
                // A clock that fails once slices are made ends the time slice: they are
                // returned, never lost with an error.
                if clock.now().map_or(true, |t| t >= end) {
                    break;
                }
            }
        }
        to_js(&slices)
    }

    /// How far the sweep has got.
    #[wasm_bindgen(unchecked_return_type = "Progress")]
    pub fn progress(&self) -> Result<JsValue, JsError> {
        let state = self.state()?;
        let p = match (&state.builder, &state.done) {
            (Some(b), _) => b.progress(),
            (None, w) => ws::Progress {
                slices: w.as_ref().map_or(0, |w| w.slices.len()),
                max_slices: self.max_slices,
                torsion: w.as_ref().and_then(|w| w.torsion_range).map(|[lo, hi]| {
                    if lo < 0.0 {
                        lo
                    } else {
                        hi
                    }
                }),
                done: true,
            },
        };
        to_js(&p)
    }

    /// True once every slice is computed.
    pub fn done(&self) -> bool {
        // Busy (only from inside one of its own calls) means not done.
        match self.state.try_borrow() {
            Ok(s) => match &s.builder {
                Some(b) => b.progress().done,
                None => true,
            },
            Err(_) => false,
        }
    }

    /// The whole workspace (finishing the sweep first): slices by increasing torsion, torsion
    /// and joint ranges.
    #[wasm_bindgen(unchecked_return_type = "WorkspaceData")]
    pub fn result(&self) -> Result<JsValue, JsError> {
        let mut state = self.state()?;
        to_js(&WorkspaceData::from(self.finish(&mut state)?))
    }

    /// The joint space: every boundary point's θ1, θ2, θ3 (flat, 3 per point, slices by
    /// increasing torsion) with its slice's torsion, and the ranges (Fig. 21).
    #[wasm_bindgen(js_name = jointSpace, unchecked_return_type = "JointSpace")]
    pub fn joint_space(&self) -> Result<JsValue, JsError> {
        let mut state = self.state()?;
        let w = self.finish(&mut state)?;
        let joints: Vec<f64> = w
            .slices
            .iter()
            .flat_map(|s| s.joints.iter().flatten().copied())
            .collect();
        let torsion: Vec<f64> = w
            .slices
            .iter()
            .flat_map(|s| std::iter::repeat(s.torsion).take(s.joints.len()))
            .collect();
        to_js(&JointSpace {
            joints: joints.into(),
            torsion: torsion.into(),
            ranges: w.joint_ranges,
            ranges_from_home: w.joint_ranges_from_home,
            home_joints: w.home_joints,
        })
    }

    /// A closed mesh of `surface`: `"workspace"`, the boundary surface in (x, y, torsion)
    /// (Fig. 18), or `"joints"`, the joint-space surface θ − home (Fig. 21).
    #[wasm_bindgen(unchecked_return_type = "MeshData")]
    pub fn mesh(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Surface")] surface: JsValue,
    ) -> Result<JsValue, JsError> {
        to_js(&MeshData::from(&self.surface(&surface)?))
    }

    /// Both surfaces as the page draws them, `samples` points per slice instead of one per ray
    /// (the core's `sampled_surfaces`): `workspace` (Fig. 18) and `joints` (Fig. 21), positions
    /// in degrees and unit normals as `Float32Array`s, `Uint32Array` indices. `samples` is a
    /// whole number from 3 to 100000; more than the rays keeps every ray (then the meshes are
    /// `mesh()`'s).
    #[wasm_bindgen(js_name = displayMeshesDeg, unchecked_return_type = "DisplayMeshes")]
    pub fn display_meshes_deg(
        &self,
        #[wasm_bindgen(unchecked_param_type = "number")] samples: JsValue,
    ) -> Result<JsValue, JsError> {
        let n = super::whole(&samples, "samples", 3.0, 100_000.0)?;
        let mut state = self.state()?;
        let w = self.finish(&mut state)?;
        let [workspace, joints] = ws::sampled_surfaces(w, n);
        to_js(&DisplayMeshes {
            workspace: (&workspace).into(),
            joints: (&joints).into(),
        })
    }

    /// The mesh of `surface` as ASCII STL, solid named `name` (for CAD).
    pub fn stl(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Surface")] surface: JsValue,
        #[wasm_bindgen(unchecked_optional_param_type = "string")] name: JsValue,
    ) -> Result<String, JsError> {
        let name = if name.is_undefined() || name.is_null() {
            "vertebra".to_string()
        } else if name.is_string() {
            match super::read::read(&name, "name").map_err(|m| JsError::new(&m))? {
                Plain::String(n) if n.chars().all(|c| c.is_ascii_graphic()) && n.len() <= 80 => n,
                _ => {
                    return Err(JsError::new(
                        "name: must be at most 80 printable ASCII characters without spaces",
                    ))
                }
            }
        } else {
            return Err(JsError::new("name: must be a string"));
        };
        Ok(self.surface(&surface)?.to_stl(&name))
    }

    /// The mesh of `surface` as binary STL.
    #[wasm_bindgen(js_name = stlBinary)]
    pub fn stl_binary(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Surface")] surface: JsValue,
    ) -> Result<Vec<u8>, JsError> {
        Ok(self.surface(&surface)?.to_stl_binary())
    }

    /// The mesh of `surface` as Wavefront OBJ.
    pub fn obj(
        &self,
        #[wasm_bindgen(unchecked_param_type = "Surface")] surface: JsValue,
    ) -> Result<String, JsError> {
        Ok(self.surface(&surface)?.to_obj())
    }
}

impl WorkspaceHandle {
    /// The job of a validated design (`new Workspace` and `Design.workspace`).
    pub(crate) fn of(
        d: &vertebra::Design,
        limits: &JsValue,
        options: &JsValue,
    ) -> Result<WorkspaceHandle, JsError> {
        let l = super::limits(limits)?;
        let (o, given) = workspace_options(options)?;
        budget::check(&o, &given, true)?;
        let b = WorkspaceBuilder::new(d, &l, &o).map_err(|e| core_error(e, "options"))?;
        Ok(WorkspaceHandle {
            max_slices: b.progress().max_slices,
            state: RefCell::new(State {
                builder: Some(Box::new(b)),
                done: None,
            }),
            options: o,
            given,
        })
    }

    fn state(&self) -> Result<RefMut<'_, State>, JsError> {
        self.state.try_borrow_mut().map_err(|_| {
            JsError::new("this: the Workspace is busy (called again from inside one of its calls)")
        })
    }

    /// Runs the sweep to its end once (refused when the rest could exceed the sweep budget);
    /// afterwards the finished workspace.
    fn finish<'a>(&self, state: &'a mut State) -> Result<&'a ws::Workspace, JsError> {
        if let Some(b) = state.builder.as_ref() {
            let p = b.progress();
            if !p.done {
                let left = self.max_slices.saturating_sub(p.slices);
                budget::check_sweep(&self.options, &self.given, left as f64)?;
            }
        }
        if let Some(b) = state.builder.take() {
            state.done = Some(Box::new(b.finish()));
        }
        state
            .done
            .as_deref()
            .ok_or_else(|| JsError::new("workspace: no result"))
    }

    fn surface(&self, surface: &JsValue) -> Result<ws::Mesh, JsError> {
        // The argument is read before the state is borrowed.
        let s: Surface = parse(surface, "surface")?;
        let mut state = self.state()?;
        let w = self.finish(&mut state)?;
        Ok(match s {
            Surface::Workspace => ws::workspace_surface(w),
            Surface::Joints => ws::joint_surface(w),
        })
    }
}
