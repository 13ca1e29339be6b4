//! A core error carries its field and its reason apart, and displays as `{field}: {reason}`:
//! callers that name the field their own way (a CLI flag, a JS argument) take the reason as it
//! is, and the messages stay those every other suite pins.

#[cfg(target_arch = "wasm32")]
use wasm_bindgen_test::wasm_bindgen_test as test;

use vertebra::VertebraError;

/// One error of every variant, with its whole message.
fn every_variant() -> Vec<(VertebraError, &'static str)> {
    vec![
        (
            VertebraError::NotFinite {
                field: "yaw".into(),
            },
            "yaw: must be a finite number",
        ),
        (
            VertebraError::OutOfRange {
                field: "coneLimit".into(),
                expected: "in (0, π]",
                got: 5.73e-8,
            },
            "coneLimit: must be in (0, π], got 5.73e-8",
        ),
        (
            VertebraError::NotUnit {
                field: "axis".into(),
                norm: 2.0,
            },
            "axis: must be a unit vector, its norm is 2",
        ),
        (
            VertebraError::NotPerpendicular {
                field: "crank".into(),
                other: "axis",
                dot: 0.5,
            },
            "crank: must be perpendicular to axis, their dot product is 0.5",
        ),
        (
            VertebraError::WrongLength {
                field: "theta".into(),
                expected: 3,
                got: 2,
            },
            "theta: needs 3 values, got 2",
        ),
        (
            VertebraError::Unknown {
                field: "design".into(),
                got: "nope".into(),
                expected: "a, b".into(),
            },
            "design: unknown value `nope`, expected one of a, b",
        ),
        (
            VertebraError::Unbuildable {
                field: "home".into(),
                reason: "the home pose is a parallel singularity (det A = 0)".into(),
            },
            "home: the home pose is a parallel singularity (det A = 0)",
        ),
        (
            VertebraError::Inconsistent {
                field: "starScanStep".into(),
                reason: "must be 0 (off) or at least tolerance".into(),
            },
            "starScanStep: must be 0 (off) or at least tolerance",
        ),
        (
            VertebraError::OverBudget {
                field: "rays".into(),
                memory: false,
                estimate: 2.5e8,
                limit: 1e8,
            },
            "rays: this job needs about 2.50e8 units of work (pose checks and output numbers, \
             estimated), over the budget of 1e8; lower it, or raise maxWork (at most 1e12)",
        ),
        (
            VertebraError::OverBudget {
                field: "rays".into(),
                memory: true,
                estimate: 3.0 * 1048576.0 * 1024.0,
                limit: 1048576.0 * 1024.0,
            },
            "rays: this job would hold about 3072 MiB, over the memory ceiling of 1024 \
             MiB",
        ),
    ]
}

#[test]
fn display_is_the_field_then_the_reason() {
    for (e, message) in every_variant() {
        assert_eq!(e.to_string(), message);
        assert_eq!(format!("{}: {}", e.field(), e.reason()), message);
        assert!(!e.reason().starts_with(e.field()), "{message}");
    }
}

#[test]
fn a_parent_or_a_new_name_changes_the_field_only() {
    for (e, _) in every_variant() {
        let reason = e.reason();
        let inner = e.field().to_string();
        let nested = e.clone().within("limits");
        assert_eq!(nested.field(), format!("limits.{inner}"));
        assert_eq!(nested.reason(), reason);
        let renamed = e.with_field("--flag");
        assert_eq!(renamed.field(), "--flag");
        assert_eq!(renamed.to_string(), format!("--flag: {reason}"));
    }
    let indexed = VertebraError::NotFinite {
        field: "[1]".into(),
    }
    .within("theta")
    .within("args");
    assert_eq!(
        indexed.to_string(),
        "args.theta[1]: must be a finite number"
    );
}

#[test]
fn a_field_that_looks_like_a_message_is_not_parsed() {
    // The reason does not depend on what the field's text holds.
    let e = VertebraError::NotFinite {
        field: "design file a: b".into(),
    };
    assert_eq!(e.reason(), "must be a finite number");
    assert_eq!(e.to_string(), "design file a: b: must be a finite number");
}
