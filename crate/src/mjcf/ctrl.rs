//! The actuator targets of the eel model over time for a gait: the swim's joints in the home
//! working mode (the paper's "Biomimetic robotics" section), one column per actuator.

use crate::closed_form::wrap;
use crate::design::Design;
use crate::swim::SwimRun;
use std::fmt::Write;

/// The eel model's actuator names, head first: `v1_theta1`, `v1_theta2`, `v1_theta3`,
/// `v2_theta1`, …
///
/// ```
/// let names = vertebra::mjcf::actuator_names(2);
/// assert_eq!(names, ["v1_theta1", "v1_theta2", "v1_theta3", "v2_theta1", "v2_theta2", "v2_theta3"]);
/// ```
pub fn actuator_names(vertebrae: usize) -> Vec<String> {
    (1..=vertebrae)
        .flat_map(|k| (1..=3).map(move |i| format!("v{k}_theta{i}")))
        .collect()
}

/// Actuator targets over time: `values[t][j]` is actuator `names[j]` at `times[t]`, radians,
/// `None` where a leg cannot reach.
#[derive(Clone, Debug, PartialEq)]
pub struct CtrlSeries {
    /// Actuator names ([`actuator_names`]).
    pub names: Vec<String>,
    /// Sample times, seconds.
    pub times: Vec<f64>,
    /// One row per time, one value per actuator.
    pub values: Vec<Vec<Option<f64>>>,
}

/// The targets of a swim: each vertebra's θ in the home working mode, written as the MJCF
/// joints' qpos (θ_home + wrap(θ − θ_home), continuous through ±π).
///
/// ```
/// use vertebra::{mjcf::ctrl_series, swim::{swim, Body, Gait, SwimOptions}, Design, Limits};
/// let d = Design::default();
/// let run = swim(&d, &Limits::default(), &Gait::default(), &Body::default(), &SwimOptions::default()).unwrap();
/// let c = ctrl_series(&d, &run);
/// assert_eq!((c.names.len(), c.values.len()), (30, 51));
/// assert_eq!(c.values[3][2], run.samples[3][0].theta.map(|t| t[2]));
/// ```
pub fn ctrl_series(design: &Design, run: &SwimRun) -> CtrlSeries {
    let home = design.home_theta();
    let n = run.samples.first().map_or(0, Vec::len);
    CtrlSeries {
        names: actuator_names(n),
        times: run.times.clone(),
        values: run
            .samples
            .iter()
            .map(|row| {
                row.iter()
                    .flat_map(|s| {
                        (0..3).map(move |i| s.theta.map(|t| home[i] + wrap(t[i] - home[i])))
                    })
                    .collect()
            })
            .collect(),
    }
}

impl CtrlSeries {
    /// CSV: `comment` lines prefixed by `# `, a header `time,<actuator names>`, one row per
    /// time (an empty cell where a leg cannot reach). Radians, seconds.
    ///
    /// ```
    /// let c = vertebra::mjcf::CtrlSeries { names: vec!["theta1".into()], times: vec![0.0, 0.5], values: vec![vec![Some(0.25)], vec![None]] };
    /// assert_eq!(c.to_csv(&["p".into()]), "# p\ntime,theta1\n0,0.25\n0.5,\n");
    /// ```
    pub fn to_csv(&self, comment: &[String]) -> String {
        let mut out = String::with_capacity(16 * (self.times.len() + 1) * (self.names.len() + 1));
        for line in comment {
            let _ = writeln!(out, "# {}", line.replace(['\r', '\n'], " "));
        }
        let _ = writeln!(out, "time,{}", self.names.join(","));
        for (t, row) in self.times.iter().zip(&self.values) {
            let _ = write!(out, "{t}");
            for v in row {
                match v {
                    Some(x) => {
                        let _ = write!(out, ",{x}");
                    }
                    None => out.push(','),
                }
            }
            out.push('\n');
        }
        out
    }
}
