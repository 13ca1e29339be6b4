//! The JSON the CLI prints: its own snake_case structs (names fixed by issue 2, `det_A` and
//! friends included), converted from the core's types with angles in the user's unit.

use crate::error::CliError;
use crate::options::Units;
use serde::Serialize;
use vertebra::{DirectSolution, InverseSolution, Jacobians, Singularity};

/// `vertebra ik`: every real inverse solution, home working mode first.
#[derive(Serialize, Debug)]
pub struct IkOutput {
    /// Up to 4 solutions; empty when the pose is out of reach.
    pub solutions: Vec<IkSolution>,
}

/// One inverse solution.
#[derive(Serialize, Debug)]
pub struct IkSolution {
    /// θ1, θ2, θ3 (= yaw).
    pub theta: [f64; 3],
    /// Working modes of legs 1 and 2, ±1 (+1 is the home one).
    pub working_mode: [i8; 2],
    /// No constraint broken.
    pub valid: bool,
    /// Names of the broken constraints.
    pub violations: Vec<&'static str>,
}

impl IkSolution {
    /// From the core's solution, angles in `units`.
    pub fn new(s: &InverseSolution, units: Units) -> Self {
        IkSolution {
            theta: units.output3(s.theta),
            working_mode: s.working_mode,
            valid: s.valid,
            violations: s.violations.names(),
        }
    }
}

/// `vertebra dk`: every real direct solution, the physical (home assembly mode) one first.
#[derive(Serialize, Debug)]
pub struct DkOutput {
    /// Up to 4 solutions; empty when the joints cannot be assembled.
    pub solutions: Vec<DkSolution>,
}

/// One direct solution.
#[derive(Serialize, Debug)]
pub struct DkSolution {
    /// Leg-3 yaw (= θ3).
    pub yaw: f64,
    /// Leg-3 pitch.
    pub pitch: f64,
    /// Leg-3 roll.
    pub roll: f64,
    /// pitch = ±π/2: yaw and roll are not separable (docs/design.md, the paper's Q = 1).
    pub degenerate: bool,
    /// +1 when det A has its home sign, −1 otherwise.
    pub assembly_mode: i8,
    /// No constraint broken and not degenerate.
    pub valid: bool,
    /// Names of the broken constraints.
    pub violations: Vec<&'static str>,
}

impl DkSolution {
    /// From the core's solution, angles in `units`.
    pub fn new(s: &DirectSolution, units: Units) -> Self {
        DkSolution {
            yaw: units.output(s.orientation.yaw),
            pitch: units.output(s.orientation.pitch),
            roll: units.output(s.orientation.roll),
            degenerate: s.degenerate,
            assembly_mode: s.assembly_mode,
            valid: s.valid,
            violations: s.violations.names(),
        }
    }
}

/// `vertebra jacobian` at a reachable pose. The matrices are unit-free (A ω = B θ̇, both sides
/// in rad/s), so `--deg` changes nothing here. Infinite condition numbers are `null`.
#[derive(Serialize, Debug)]
#[allow(non_snake_case)]
pub struct JacobianOutput {
    /// A, row-major, rows (p_1 × r_1)ᵀ, (p_2 × r_2)ᵀ, wᵀ.
    pub A: [[f64; 3]; 3],
    /// B, diagonal, row-major.
    pub B: [[f64; 3]; 3],
    /// J⁻¹ = B⁻¹ A; `null` at a serial singularity.
    pub J_inv: Option<[[f64; 3]; 3]>,
    /// det A.
    pub det_A: f64,
    /// det B.
    pub det_B: f64,
    /// κ(A), 2-norm.
    pub cond_A: Option<f64>,
    /// κ(B).
    pub cond_B: Option<f64>,
    /// κ(J⁻¹).
    pub cond_J_inv: Option<f64>,
    /// `"parallel"`, `"serial"`, `"parallel_and_serial"` or `null`.
    pub singular: Option<Singularity>,
}

fn finite(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}

impl From<&Jacobians> for JacobianOutput {
    fn from(j: &Jacobians) -> Self {
        JacobianOutput {
            A: j.a,
            B: j.b,
            J_inv: j.j_inv,
            det_A: j.det_a,
            det_B: j.det_b,
            cond_A: finite(j.cond_a),
            cond_B: finite(j.cond_b),
            cond_J_inv: finite(j.cond_j_inv),
            singular: j.singular,
        }
    }
}

/// `vertebra jacobian` without `--theta` at a pose the home working mode cannot reach:
/// `{"reachable":false,"violations":["unreachable_leg1"]}` (exit 0: an outcome, not an error).
#[derive(Serialize, Debug)]
pub struct UnreachableOutput {
    /// Always false.
    pub reachable: bool,
    /// Which legs cannot close (`unreachable_leg1`, `unreachable_leg2`).
    pub violations: Vec<&'static str>,
}

/// A command's result as the JSON text `main` prints, keys in declaration order, indented when
/// `pretty`.
pub fn render<T: Serialize>(value: &T, pretty: bool) -> Result<String, CliError> {
    let text = if pretty {
        serde_json::to_string_pretty(value)
    } else {
        serde_json::to_string(value)
    };
    text.map_err(|e| CliError::new("output", e.to_string()))
}

/// Writes `value` as JSON to `out` as it is serialised (never built whole in memory), then a
/// newline.
pub fn write_json<T: Serialize>(
    out: &mut dyn std::io::Write,
    value: &T,
    pretty: bool,
) -> Result<(), CliError> {
    let result = if pretty {
        serde_json::to_writer_pretty(&mut *out, value)
    } else {
        serde_json::to_writer(&mut *out, value)
    };
    result.map_err(|e| match e.io_error_kind() {
        Some(kind) => CliError::output(&std::io::Error::from(kind)),
        None => CliError::new("output", e.to_string()),
    })?;
    writeln!(out).map_err(|e| CliError::output(&e))
}

/// A JSON array produced item by item from a fresh iterator when serialised, so the array is
/// never held in memory.
pub struct Seq<F>(pub F);

impl<F, I> Serialize for Seq<F>
where
    F: Fn() -> I,
    I: IntoIterator,
    I::Item: Serialize,
{
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq((self.0)())
    }
}

/// `writeln!` to stdout, a failure as [`CliError::output`].
#[macro_export]
macro_rules! out {
    ($out:expr, $($arg:tt)*) => {
        writeln!($out, $($arg)*).map_err(|e| $crate::error::CliError::output(&e))
    };
}

#[cfg(test)]
mod tests {
    use super::*;
    use vertebra::{jacobians, Design};

    #[test]
    fn jacobian_keys_are_the_documented_ones() {
        let d = Design::default();
        let j = jacobians(&d, &d.home_rotation(), d.home_theta(), 0.05);
        let text = render(&JacobianOutput::from(&j), false).unwrap();
        let v: serde_json::Value = serde_json::from_str(&text).unwrap();
        let keys: Vec<&str> = v.as_object().unwrap().keys().map(String::as_str).collect();
        let mut expected = [
            "A",
            "B",
            "J_inv",
            "det_A",
            "det_B",
            "cond_A",
            "cond_B",
            "cond_J_inv",
            "singular",
        ];
        expected.sort_unstable(); // serde_json's Value sorts its keys
        assert_eq!(keys, expected);
        assert!(text.starts_with(r#"{"A":[[0.7071067811865475,"#), "{text}");
        assert!(
            text.ends_with(r#""cond_J_inv":1.414213562373095,"singular":null}"#),
            "{text}"
        );
    }

    #[test]
    fn infinite_condition_numbers_are_null() {
        assert_eq!(finite(f64::INFINITY), None);
        assert_eq!(finite(2.0), Some(2.0));
    }
}
