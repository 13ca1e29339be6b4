//! The shape of the singularity loci of one torsion plane (`vertebra::workspace::singular_loci`,
//! exported as `Design.singularLoci` / `singularLoci` in [`super::design_workspace`]).

use serde::Serialize;
use tsify::Tsify;

/// The loci of one torsion plane, polar plane (x, y) = (tilt cos azimuth, tilt sin azimuth),
/// radians. Empty lists where no locus crosses the grid.
#[derive(Clone, Debug, Serialize, Tsify)]
#[serde(rename_all = "camelCase")]
pub struct SingularLociData {
    /// The plane's torsion.
    pub torsion: f64,
    /// det A = 0 (parallel singularity), home working mode: polylines of [x, y].
    #[tsify(type = "[number, number][][]")]
    pub det_a: Vec<Vec<[f64; 2]>>,
    /// B_11 = 0 and B_22 = 0 (legs 1 and 2's serial singularities): polylines per leg.
    #[tsify(type = "[[number, number][][], [number, number][][]]")]
    pub det_b: [Vec<Vec<[f64; 2]>>; 2],
    /// cos pitch = 0 (leg 3's serial singularity): points.
    #[tsify(type = "[number, number][]")]
    pub cos_pitch: Vec<[f64; 2]>,
}
