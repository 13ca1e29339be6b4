//! The joint space (the paper's Fig. 21 and the ranges it quotes): every boundary point mapped
//! through the home-working-mode inverse.

use super::Slice;
use crate::closed_form::wrap;

/// [min, max] of θ_i − home_i (wrapped to (−π, π] before comparing, so a range never jumps by
/// 2π) over every boundary point and every slice centre; None without slices. The extremes of
/// a joint over the workspace lie on its boundary surface, which the slices sample (the top
/// and bottom slices' interiors only through their centres).
///
/// ```
/// use vertebra::{workspace::{compute_workspace, joint_ranges, WorkspaceOptions}, Design, Limits};
/// let d = Design::default();
/// let w = compute_workspace(&d, &Limits::default(), &WorkspaceOptions { rays: 40, ..Default::default() }).unwrap();
/// assert_eq!(joint_ranges(&w.slices, d.home_theta()), w.joint_ranges_from_home);
/// ```
pub fn joint_ranges(slices: &[Slice], home: [f64; 3]) -> Option<[[f64; 2]; 3]> {
    let mut out: Option<[[f64; 2]; 3]> = None;
    let points = slices
        .iter()
        .flat_map(|s| s.joints.iter().chain(std::iter::once(&s.center_joints)));
    for theta in points {
        if theta.iter().any(|t| !t.is_finite()) {
            continue;
        }
        let rel = [0, 1, 2].map(|i| wrap(theta[i] - home[i]));
        let r = out.get_or_insert([[f64::INFINITY, f64::NEG_INFINITY]; 3]);
        for i in 0..3 {
            r[i][0] = r[i][0].min(rel[i]);
            r[i][1] = r[i][1].max(rel[i]);
        }
    }
    out
}
