//! Bad input is an error that names the field, never a panic.

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use vertebra::{
    direct_kinematics, inverse_kinematics, Design, DesignSpec, Limits, Preset, Rotation, Vec3,
    VertebraError,
};

fn spec() -> DesignSpec {
    Design::preset(Preset::ParallelActuators).spec()
}

fn field_of(spec: DesignSpec) -> String {
    Design::new(spec).unwrap_err().field().to_string()
}

#[test]
fn unbuildable_designs_name_the_field() {
    let mut s = spec();
    s.legs[0].crank_length = 0.0;
    assert_eq!(field_of(s), "legs[0].crankLength");
    let mut s = spec();
    s.legs[1].rod_length = -1.0;
    assert_eq!(field_of(s), "legs[1].rodLength");
    let mut s = spec();
    s.legs[1].platform_radius = f64::NAN;
    assert_eq!(field_of(s), "legs[1].platformRadius");
    let mut s = spec();
    s.legs[1].axis = Vec3::new(1.0, 0.1, 0.0);
    assert_eq!(field_of(s), "legs[1].axis");
    let mut s = spec();
    s.legs[0].crank = Vec3::new(0.0, 0.0, 1.0) + Vec3::new(0.1, 0.0, 0.0);
    assert_eq!(field_of(s), "legs[0].crank");
    let mut s = spec();
    s.legs[0].crank = Vec3::new(0.6, 0.8, 0.0); // unit, but not ⊥ the x axis
    assert!(matches!(
        Design::new(s),
        Err(VertebraError::NotPerpendicular { .. })
    ));
    let mut s = spec();
    s.legs[0].pivot.z = f64::INFINITY;
    assert_eq!(field_of(s), "legs[0].pivot[2]");
    let mut s = spec();
    s.home.roll = f64::NAN;
    assert_eq!(field_of(s), "home.roll");
    // A rod far too short to reach the platform: the leg cannot be assembled at home.
    let mut s = spec();
    s.legs[0].rod_length = 0.1;
    assert!(
        matches!(Design::new(s), Err(VertebraError::Unbuildable { ref field, .. }) if field == "legs[0]")
    );
}

#[test]
fn nearly_unit_axes_are_accepted_and_normalised() {
    let mut s = spec();
    s.legs[0].axis = Vec3::new(1.00005, 0.0, 0.0);
    s.legs[0].crank = Vec3::new(0.0, 0.99995, 0.0);
    let d = Design::new(s).unwrap();
    assert!((d.legs()[0].axis.norm() - 1.0).abs() < 1e-15);
    assert!((d.legs()[0].crank.norm() - 1.0).abs() < 1e-15);
}

#[test]
fn design_files_are_validated_when_parsed() {
    let good = serde_json::to_string(&Design::preset(Preset::OrthogonalAxes)).unwrap();
    let back: Design = serde_json::from_str(&good).unwrap();
    assert_eq!(back, Design::preset(Preset::OrthogonalAxes));
    let bad = good.replacen(
        "\"crankLength\":1.4142135623730951",
        "\"crankLength\":-2",
        1,
    );
    let err = serde_json::from_str::<Design>(&bad)
        .unwrap_err()
        .to_string();
    assert!(err.contains("legs[0].crankLength"), "{err}");
    let unknown = good.replacen("\"home\"", "\"hme\"", 1);
    let err = serde_json::from_str::<Design>(&unknown)
        .unwrap_err()
        .to_string();
    assert!(err.contains("hme"), "{err}");
}

#[test]
fn limits_name_the_field() {
    let cases = [
        (
            Limits {
                cone_limit: 0.0,
                ..Limits::default()
            },
            "coneLimit",
        ),
        (
            Limits {
                cone_limit: 4.0,
                ..Limits::default()
            },
            "coneLimit",
        ),
        (
            Limits {
                base_clearance: f64::NAN,
                ..Limits::default()
            },
            "baseClearance",
        ),
        (
            Limits {
                rod_clearance: -0.01,
                ..Limits::default()
            },
            "rodClearance",
        ),
        (
            Limits {
                singularity_margin: 1.0,
                ..Limits::default()
            },
            "singularityMargin",
        ),
    ];
    for (limits, field) in cases {
        assert_eq!(limits.validate().unwrap_err().field(), field);
        let err = direct_kinematics(&Design::default(), &limits, [0.0; 3]).unwrap_err();
        assert_eq!(err.field(), format!("limits.{field}"));
    }
}

#[test]
fn kinematics_inputs_name_the_field() {
    let d = Design::default();
    let l = Limits::default();
    let err = direct_kinematics(&d, &l, [0.0, f64::NAN, 0.0]).unwrap_err();
    assert_eq!(err.field(), "theta[1]");
    let nan = Rotation::from_matrix_unchecked(nalgebra::Matrix3::from_element(f64::NAN));
    assert!(inverse_kinematics(&d, &l, &nan)
        .unwrap_err()
        .field()
        .starts_with("orientation["));
    let err = "wrist".parse::<Preset>().unwrap_err();
    assert_eq!(err.field(), "design");
    assert!(err.to_string().contains("parallel-actuators"));
}

#[test]
fn unreachable_and_extreme_poses_are_data_not_errors() {
    let d = Design::default();
    let l = Limits::default();
    // Upside down: no leg reaches.
    let r = vertebra::TiltTorsion::new(0.0, 3.0, 0.0).to_rotation(&d.home_rotation());
    assert!(inverse_kinematics(&d, &l, &r).unwrap().is_empty());
    // Huge joint angles are fine (they wrap).
    let s = direct_kinematics(&d, &l, [1e6, -1e6, 1e9]).unwrap();
    assert!(s.iter().all(|s| s.orientation.pitch.is_finite()));
}
