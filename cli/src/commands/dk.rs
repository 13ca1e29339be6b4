//! `vertebra dk`: the paper's direct kinematic model (Fig. 13), all real solutions.

use crate::error::CliError;
use crate::options::{parse_theta, Context};
use crate::output::{render, DkOutput, DkSolution};
use clap::Args;

/// Arguments of `dk`.
#[derive(Args, Debug, Clone)]
pub struct DkArgs {
    /// Joint angles θ1,θ2,θ3 (θ3 is the yaw of leg 3)
    #[arg(long, value_name = "T1,T2,T3", value_parser = parse_theta, allow_hyphen_values = true, help_heading = "Joints")]
    theta: [f64; 3],
}

/// `{"solutions":[{"yaw","pitch","roll","degenerate","assembly_mode","valid","violations"}, ..]}`,
/// non-degenerate and home assembly mode first; empty when the joints cannot be assembled.
pub fn run(args: &DkArgs, ctx: &Context) -> Result<String, CliError> {
    let theta = args.theta.map(|t| ctx.units.input(t));
    let solutions = vertebra::direct_kinematics(&ctx.design, &ctx.limits, theta)
        .map_err(|e| CliError::from_core("--theta", &e))?;
    render(
        &DkOutput {
            solutions: solutions
                .iter()
                .map(|s| DkSolution::new(s, ctx.units))
                .collect(),
        },
        ctx.pretty,
    )
}
