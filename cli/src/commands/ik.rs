//! `vertebra ik`: the paper's inverse kinematic model (Fig. 14), all real solutions.

use crate::error::CliError;
use crate::options::{Context, OrientationArgs};
use crate::output::{render, IkOutput, IkSolution};
use clap::Args;

/// Arguments of `ik`.
#[derive(Args, Debug, Clone)]
pub struct IkArgs {
    #[command(flatten)]
    orientation: OrientationArgs,
}

/// `{"solutions":[{"theta":[..],"working_mode":[m1,m2],"valid":..,"violations":[..]}, ..]}`,
/// ordered by working modes (+,+), (+,−), (−,+), (−,−); empty when out of reach.
pub fn run(args: &IkArgs, ctx: &Context) -> Result<String, CliError> {
    let r = args.orientation.rotation(ctx)?;
    let solutions = vertebra::inverse_kinematics(&ctx.design, &ctx.limits, &r)
        .map_err(|e| CliError::from_core("orientation", &e))?;
    render(
        &IkOutput {
            solutions: solutions
                .iter()
                .map(|s| IkSolution::new(s, ctx.units))
                .collect(),
        },
        ctx.pretty,
    )
}
