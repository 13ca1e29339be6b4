//! `vertebra jacobian`: the velocity equations A ω = B θ̇ (the paper's Eqs. (7)–(9), exact leg-3
//! row of docs/design.md), determinants, condition numbers and the singularity of one pose.

use crate::error::CliError;
use crate::options::{parse_theta, Context, OrientationArgs};
use crate::output::{render, JacobianOutput, UnreachableOutput};
use clap::Args;
use vertebra::{check_pose, jacobians, Constraint, PoseChecker, Rotation};

/// Arguments of `jacobian`.
#[derive(Args, Debug, Clone)]
pub struct JacobianArgs {
    #[command(flatten)]
    orientation: OrientationArgs,
    /// Joint angles θ1,θ2,θ3 of the pose [default: the home working mode's inverse solution]
    #[arg(long, value_name = "T1,T2,T3", value_parser = parse_theta, allow_hyphen_values = true, help_heading = "Joints")]
    theta: Option<[f64; 3]>,
}

/// The Jacobians at the orientation, with the given joints (which must close the legs there)
/// or the home working mode's. Out of reach of the home working mode, without `--theta`:
/// `{"reachable":false,"violations":[..]}`.
pub fn run(args: &JacobianArgs, ctx: &Context) -> Result<String, CliError> {
    let r = args.orientation.rotation(ctx)?;
    let theta = match args.theta {
        Some(theta) => {
            let theta = theta.map(|t| ctx.units.input(t));
            check_closes(ctx, &r, theta)?;
            theta
        }
        None => match PoseChecker::new(&ctx.design, &ctx.limits).inverse_home(&r) {
            (Some(theta), _) => theta,
            (None, violations) => {
                let out = UnreachableOutput {
                    reachable: false,
                    violations: violations.names(),
                };
                return render(&out, ctx.pretty);
            }
        },
    };
    let j = jacobians(&ctx.design, &r, theta, ctx.limits.singularity_margin);
    render(&JacobianOutput::from(&j), ctx.pretty)
}

/// Rejects joints that do not assemble at `r`: each RUS leg must close (the core's rod-length
/// test) and θ3 must be a yaw of `r` (the x_m axis projects onto the xy plane at angle θ3).
fn check_closes(ctx: &Context, r: &Rotation, theta: [f64; 3]) -> Result<(), CliError> {
    let v = check_pose(&ctx.design, &ctx.limits, r, theta);
    for (i, c) in [Constraint::UnreachableLeg1, Constraint::UnreachableLeg2]
        .into_iter()
        .enumerate()
    {
        if v.contains(c) {
            return Err(CliError::new(
                "--theta",
                format!(
                    "theta[{i}] does not close leg {} at this orientation",
                    i + 1
                ),
            ));
        }
    }
    let m = r.matrix();
    let (s, c) = theta[2].sin_cos();
    let across = -s * m[(0, 0)] + c * m[(1, 0)];
    let along = c * m[(0, 0)] + s * m[(1, 0)];
    if across.abs() > 1e-7 || along < -1e-7 {
        return Err(CliError::new(
            "--theta",
            "theta[2] is not the yaw of this orientation",
        ));
    }
    Ok(())
}
