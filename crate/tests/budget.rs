//! The work budget (issue 12): every job estimates its cost from its options before it starts
//! and refuses above its budget naming the field, the estimate and the limit; the defaults
//! stay well inside; the range tables are what validation enforces.

use std::f64::consts::PI;
use vertebra::budget::{DEFAULT_MAX_WORK, MEMORY_CEILING};
use vertebra::swim::{swim, Body, Gait, SwimOptions};
use vertebra::workspace::{
    compute_slice, torsion_map, MapOptions, WorkspaceBuilder, WorkspaceOptions,
};
use vertebra::{Design, Limits, VertebraError};

#[test]
fn default_jobs_are_well_inside_the_budget() {
    let ws = WorkspaceOptions::default().estimate();
    let surface = WorkspaceOptions::default().surface_estimate();
    let map = MapOptions::default().estimate();
    let swim = SwimOptions::default().estimate(&Gait::default(), &Body::default());
    println!(
        "default estimates: workspace {:.3e} units ({:.1} MiB), surface {:.3e}, map {:.3e}, swim {:.3e}",
        ws.work(),
        ws.memory_bytes / 1048576.0,
        surface.work(),
        map.work(),
        swim.work()
    );
    for work in [ws.work(), surface.work(), map.work(), swim.work()] {
        assert!(work > 0.0 && work < DEFAULT_MAX_WORK / 4.0, "{work}");
    }
    // The paper-resolution workspace: 361 slices of 360 rays, each ray at least its bisection.
    assert_eq!(WorkspaceOptions::default().max_slices(), 361.0);
    assert!(ws.pose_checks > 361.0 * 360.0 * 14.0);
}

fn over_budget(e: &VertebraError) -> (bool, f64, f64) {
    match *e {
        VertebraError::OverBudget {
            memory,
            estimate,
            limit,
            ..
        } => (memory, estimate, limit),
        ref other => panic!("not a budget error: {other}"),
    }
}

#[test]
fn runaway_workspaces_are_refused_before_they_start() {
    let (d, l) = (Design::default(), Limits::default());
    // The wasm reproductions: 107 s and 4 GB; 6.2 s (10 min at 1e-9) per step.
    let huge = WorkspaceOptions {
        rays: 100_000,
        torsion_step: 0.002,
        ..Default::default()
    };
    let e = WorkspaceBuilder::new(&d, &l, &huge).unwrap_err();
    assert_eq!(e.field(), "rays");
    let (memory, estimate, limit) = over_budget(&e);
    assert!(memory && estimate > 10.0 * MEMORY_CEILING && limit == MEMORY_CEILING);
    for tiny in [1e-7, 1e-9] {
        let o = WorkspaceOptions {
            rays: 3,
            tolerance: tiny,
            star_scan_step: tiny,
            star_scan_extent: 2.0 * PI,
            ..Default::default()
        };
        let e = WorkspaceBuilder::new(&d, &l, &o).unwrap_err();
        assert_eq!(e.field(), "starScanStep");
        // Over the work budget, and first over the memory ceiling: a ray's scan samples are
        // held at once (2π/step of them, 32 bytes each).
        let (memory, estimate, limit) = over_budget(&e);
        assert!(
            memory && estimate > 4.0 * MEMORY_CEILING && limit == MEMORY_CEILING,
            "{estimate}"
        );
        assert!(e.to_string().contains("memory ceiling"), "{e}");
        assert!(o.estimate().work() > 1e9 && o.estimate().work() > DEFAULT_MAX_WORK);
        // One slice is as expensive: refused too.
        let e = compute_slice(&d, &l, 0.0, [0.0, 0.0], &o).unwrap_err();
        assert_eq!(e.field(), "starScanStep");
    }
    // maxWork raises the work budget, not the memory ceiling.
    let big = WorkspaceOptions {
        rays: 20_000,
        ..Default::default()
    };
    assert_eq!(
        WorkspaceBuilder::new(&d, &l, &big).unwrap_err().field(),
        "rays"
    );
    assert!(WorkspaceBuilder::new(
        &d,
        &l,
        &WorkspaceOptions {
            max_work: 1e9,
            ..big
        }
    )
    .is_ok());
    let e = WorkspaceBuilder::new(
        &d,
        &l,
        &WorkspaceOptions {
            max_work: 1e12,
            ..huge
        },
    );
    assert!(over_budget(&e.unwrap_err()).0);
    // A budget below a job's cost names maxWork when no field is above its default.
    let e = WorkspaceBuilder::new(
        &d,
        &l,
        &WorkspaceOptions {
            max_work: 10.0,
            ..Default::default()
        },
    )
    .unwrap_err();
    assert_eq!(e.field(), "maxWork");
}

#[test]
fn maps_and_swims_are_held_to_the_budget() {
    let (d, l) = (Design::default(), Limits::default());
    let o = MapOptions {
        resolution: 2000,
        max_work: 1e7,
        ..Default::default()
    };
    let e = torsion_map(&d, &l, 0.0, &o).unwrap_err();
    assert_eq!(e.field(), "resolution");
    let o = SwimOptions {
        duration: 99999.9,
        rate: 10.0,
        ..Default::default()
    };
    let e = swim(&d, &l, &Gait::default(), &Body::default(), &o).unwrap_err();
    assert_eq!(e.field(), "options.duration");
    let o = SwimOptions {
        duration: 1000.0,
        ..Default::default()
    };
    let e = swim(&d, &l, &Gait::default(), &Body::default(), &o).unwrap_err();
    assert_eq!(e.field(), "options.duration");
    assert!(!over_budget(&e).0);
}

#[test]
fn max_work_is_checked_like_any_field() {
    for bad in [0.0, 0.5, f64::NAN, f64::INFINITY, 1e13, -1.0] {
        let o = WorkspaceOptions {
            max_work: bad,
            ..Default::default()
        };
        assert_eq!(o.validate().unwrap_err().field(), "maxWork", "{bad}");
        let o = MapOptions {
            max_work: bad,
            ..Default::default()
        };
        assert_eq!(o.validate().unwrap_err().field(), "maxWork", "{bad}");
        let o = SwimOptions {
            max_work: bad,
            ..Default::default()
        };
        assert_eq!(o.validate().unwrap_err().field(), "maxWork", "{bad}");
    }
}

#[test]
fn cross_field_errors_name_the_field_given() {
    // {tolerance: 0.1} alone used to blame starScanStep, a field not given.
    let o = WorkspaceOptions {
        tolerance: 0.1,
        ..Default::default()
    };
    let e = o.validate().unwrap_err();
    assert_eq!(e.field(), "tolerance");
    assert!(e.to_string().contains("starScanStep"), "{e}");
    let o = WorkspaceOptions {
        star_scan_step: 1e-5,
        ..Default::default()
    };
    assert_eq!(o.validate().unwrap_err().field(), "starScanStep");
    // Samples: the option further above its default.
    let o = SwimOptions {
        duration: 1e6,
        ..Default::default()
    };
    assert_eq!(o.validate().unwrap_err().field(), "duration");
    let o = SwimOptions {
        rate: 1e7,
        ..Default::default()
    };
    assert_eq!(o.validate().unwrap_err().field(), "rate");
}

#[test]
fn the_range_tables_are_what_validation_enforces() {
    for r in WorkspaceOptions::RANGES {
        let with = |x: f64| {
            let mut o = WorkspaceOptions {
                star_scan_step: 0.0,
                ..Default::default()
            };
            match r.field {
                "torsionStep" => o.torsion_step = x,
                "rays" => o.rays = x as usize,
                "tolerance" => o.tolerance = x,
                "starScanStep" => {
                    o.star_scan_step = x;
                    o.tolerance = 1e-9;
                }
                "starScanExtent" => o.star_scan_extent = x,
                "maxTorsion" => o.max_torsion = x,
                f => panic!("{f}"),
            }
            o.validate()
        };
        if !r.lo_open {
            assert!(with(r.lo).is_ok(), "{} at {}", r.field, r.lo);
        }
        assert!(with(r.hi).is_ok(), "{} at {}", r.field, r.hi);
        let step = if r.field == "rays" { 1.0 } else { 1e-12 * r.hi };
        let e = with(r.hi + step).unwrap_err();
        assert_eq!(e.field(), r.field);
        assert!(e.to_string().contains(r.text), "{e}");
        if r.field != "rays" {
            assert_eq!(with(-1.0).unwrap_err().field(), r.field);
        }
    }
    for r in MapOptions::RANGES {
        let o = MapOptions::default();
        let bad = match r.field {
            "resolution" => MapOptions {
                resolution: 2001,
                ..o
            },
            _ => MapOptions { extent: 3.2, ..o },
        };
        let e = bad.validate().unwrap_err();
        assert_eq!(e.field(), r.field);
        assert!(e.to_string().contains(r.text), "{e}");
    }
    for r in Gait::RANGES {
        let g = Gait::default();
        let above = r.hi * 1.01 + 1e-9;
        let bad = match r.field {
            "frequency" => Gait {
                frequency: above,
                ..g
            },
            "wavelength" => Gait {
                wavelength: above,
                ..g
            },
            "tailAmplitude" => Gait {
                tail_amplitude: above,
                ..g
            },
            "envelopeGrowth" => Gait {
                envelope_growth: above,
                ..g
            },
            "divePitch" => Gait {
                dive_pitch: above,
                ..g
            },
            f => panic!("{f}"),
        };
        let e = bad.validate().unwrap_err();
        assert_eq!(e.field(), r.field);
        assert!(e.to_string().contains(r.text), "{e}");
    }
}
