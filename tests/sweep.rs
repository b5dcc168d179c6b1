//! `railhunt sweep`: the specification parser and its errors, the Latin hypercube, and the
//! checkpoint (a re-run computes only the missing points). The computed points are cheap:
//! linear critical speed only, on a coarse scan.

use railhunt::analysis::cases::{paper_cases, StabilityCase};
use railhunt::analysis::sweep::{latin_hypercube, read_checkpoint, PointRow, Sweep, SweepSpec};
use railhunt::random::SplitMix64;
use railhunt::track::Track;
use std::path::Path;
use std::process::Command;

fn case(name: &str) -> StabilityCase {
    paper_cases().into_iter().find(|c| c.name == name).unwrap()
}

fn sweep(text: &str) -> Result<Sweep, String> {
    let spec: SweepSpec = toml::from_str(text).map_err(|e| e.to_string())?;
    Sweep::new(spec, case("no-aero"), None)
}

#[test]
fn a_grid_is_every_combination_with_the_first_axis_slowest() {
    let s = sweep(
        r#"
        [[axis]]
        field = "crosswind"
        values = [-5.0, 5.0]
        [[axis]]
        field = "configuration.track.superelevation"
        from = 0.0
        to = 0.3e-0
        step = 0.1
        "#,
    );
    // 0.3 m is above the allowed superelevation: the range's last value is refused.
    let e = s.unwrap_err();
    assert!(e.contains("superelevation") && e.contains("0.2"), "{e}");

    let s = sweep(
        r#"
        [[axis]]
        field = "crosswind"
        values = [-5.0, 5.0]
        [[axis]]
        field = "configuration.track.superelevation"
        from = 0.0
        to = 0.15
        step = 0.05
        "#,
    )
    .unwrap();
    assert_eq!(
        s.fields(),
        ["crosswind", "configuration.track.superelevation"]
    );
    let expected: Vec<Vec<f64>> = [-5.0, 5.0]
        .iter()
        .flat_map(|&w| [0.0, 0.05, 0.1, 0.15].map(|h| vec![w, h]))
        .collect();
    assert_eq!(s.points(), expected.as_slice());
    let c = s.case(7).unwrap();
    assert_eq!(c.crosswind, 5.0);
    match c.configuration.track {
        Track::Circular(curve) => assert_eq!(curve.superelevation, 0.15),
        other => panic!("{other:?}"),
    }
    // Everything else is the base case's.
    let mut back = c.clone();
    back.crosswind = 0.0;
    back.configuration.track = case("no-aero").configuration.track;
    assert_eq!(back, case("no-aero"));
}

#[test]
fn a_decreasing_range_and_the_curvature_axis_reach_straight_track() {
    let s = sweep(
        r#"
        [[axis]]
        field = "curvature"
        from = 5e-4
        to = 0.0
        step = -1e-4
        "#,
    )
    .unwrap();
    let values: Vec<f64> = s.points().iter().map(|p| p[0]).collect();
    assert_eq!(values, [5e-4, 4e-4, 3e-4, 2e-4, 1e-4, 0.0]);
    match s.case(0).unwrap().configuration.track {
        Track::Circular(curve) => {
            assert!((curve.radius - 2000.0).abs() < 1e-9);
            assert_eq!(curve.superelevation, 0.06);
        }
        other => panic!("{other:?}"),
    }
    assert_eq!(s.case(5).unwrap().configuration.track, Track::Straight);
}

#[test]
fn a_pair_field_changes_the_pair_put_into_the_case() {
    let s = sweep(
        r#"
        [[axis]]
        field = "pair.wheelset_geometry.flange_back_spacing"
        values = [1.351, 1.355]
        "#,
    )
    .unwrap();
    let c = s.case(1).unwrap();
    assert_eq!(c.configuration.wheelset_geometry.flange_back_spacing, 1.355);
    assert_eq!(
        c.configuration.profiles,
        case("no-aero").configuration.profiles
    );
}

#[test]
fn bad_specifications_are_refused_with_what_is_wrong() {
    let cases: [(&str, &[&str]); 11] = [
        (
            "[[axis]]\nfield = \"configuration.vehicle.car_body.colour\"\nvalues = [1.0]",
            &["colour", "cg_height_above_rail"],
        ),
        (
            "[[axis]]\nfield = \"wind\"\nvalues = [1.0]",
            &["unknown field 'wind'", "crosswind"],
        ),
        (
            "[[axis]]\nfield = \"pair.flange_back_spacing\"\nvalues = [1.35]",
            &["flange_back_spacing", "wheelset_geometry"],
        ),
        (
            "[[axis]]\nfield = \"crosswind\"\nvalues = []",
            &["crosswind", "empty"],
        ),
        (
            "[[axis]]\nfield = \"crosswind\"\nfrom = 5.0\nto = 0.0\nstep = 1.0",
            &["crosswind", "empty"],
        ),
        (
            "[[axis]]\nfield = \"crosswind\"\nfrom = 0.0\nto = 5.0\nstep = 0.0",
            &["step must not be 0"],
        ),
        (
            "[[axis]]\nfield = \"configuration.contact.friction_coefficient\"\nvalues = [0.3, -0.1]",
            &["point 1", "friction_coefficient"],
        ),
        (
            "[[axis]]\nfield = \"crosswind\"\nvalues = [99.0]",
            &["crosswind", "60"],
        ),
        (
            "[[axis]]\nfield = \"curvature\"\nvalues = [0.02]",
            &["radius", "100"],
        ),
        (
            "[compute]\nlinear = false\nhopf = false\nnonlinear = false\n[[axis]]\nfield = \"crosswind\"\nvalues = [1.0]",
            &["nothing to compute"],
        ),
        (
            "[[axis]]\nfield = \"crosswind\"\nvalues = [1.0]\n[[axis]]\nfield = \"crosswind\"\nvalues = [2.0]",
            &["swept twice"],
        ),
    ];
    for (text, words) in cases {
        let e = sweep(text).unwrap_err();
        for word in words {
            assert!(e.contains(word), "{text}\n→ {e}\n(missing {word})");
        }
    }
    let e = sweep("[[axis]]\nfield = \"crosswind\"\nvalue = [1.0]").unwrap_err();
    assert!(e.contains("value"), "{e}");
    let e = sweep("").unwrap_err();
    assert!(e.contains("no axis"), "{e}");
    let e =
        sweep("[[axis]]\nfield = \"crosswind\"\nfrom = 0.0\nto = 1e9\nstep = 1e-3\n").unwrap_err();
    assert!(e.contains("at most 100000"), "{e}");
    let e = sweep("[settings]\nspeed_range_kmh = [300.0, 200.0]\n[[axis]]\nfield = \"crosswind\"\nvalues = [1.0]")
        .unwrap_err();
    assert!(e.contains("[settings]"), "{e}");
    let e = sweep(
        "[latin_hypercube]\nseed = 1\nn = 4\n[[latin_hypercube.range]]\nfield = \"crosswind\"\nlow = 5.0\nhigh = 5.0",
    )
    .unwrap_err();
    assert!(e.contains("low below high"), "{e}");
    let axis = "[[axis]]\nfield = \"crosswind\"\nvalues = [1.0]\n";
    let running: [(&str, &[&str]); 5] = [
        (
            "[compute]\nlinear = false\nhopf = false\nnonlinear = false\nrunning_stability = true\n",
            &["[running_stability]", "f0", "frequency_hz"],
        ),
        (
            "[compute]\nrunning_stability = true\n[running_stability]\nspeeds_kmh = [200.0, 2000.0]\n",
            &["[running_stability]", "2000", "10–900"],
        ),
        (
            "[compute]\nrunning_stability = true\n[running_stability]\nspeeds_kmh = []\n",
            &["speeds_kmh", "1 to 100"],
        ),
        (
            "[compute]\nrunning_stability = true\n[running_stability]\nspectrum = \"german-medium\"\n",
            &["spectrum", "german-low"],
        ),
        (
            "[compute]\nrunning_stability = true\n[running_stability]\nlength_m = 50.0\n",
            &["length_m", "200–100000"],
        ),
    ];
    for (text, words) in running {
        let e = sweep(&format!("{text}{axis}")).unwrap_err();
        for word in words {
            assert!(e.contains(word), "{text}\n→ {e}\n(missing {word})");
        }
    }
}

/// The running-stability assessment of a point: on the straight track, well below the critical
/// speeds (v_n ≈ 255 km/h) the irregularity's ΣY stays far below its limit; far above them the
/// vehicle hunts and the ΣY criterion fails (f0 from the point's linear critical mode).
#[test]
fn a_point_is_assessed_for_running_stability_about_its_own_hunting_frequency() {
    let spec: SweepSpec = toml::from_str(
        "[compute]\nlinear = true\nhopf = false\nnonlinear = false\nrunning_stability = true\n\
         [settings]\nlinear_scan_step_kmh = 40.0\nlinear_tolerance_kmh = 2.0\n\
         [running_stability]\nspeeds_kmh = [150.0, 450.0]\nlength_m = 1000.0\n\
         [[axis]]\nfield = \"crosswind\"\nvalues = [0.0]\n",
    )
    .unwrap();
    let sweep = Sweep::new(spec, case("straight-no-aero"), None).unwrap();
    let row = sweep.compute(0, Path::new("."));
    assert_eq!(row.error, "", "{row:?}");
    let f0 = row.running_f0_hz.unwrap();
    assert_eq!(Some(f0), row.linear_hz, "{row:?}");
    assert_eq!(row.sum_y_exceeded_kmh, Some(450.0), "{row:?}");
    assert!(row.sum_y_max_ratio.unwrap() > 1.0, "{row:?}");
    assert!(row.frame_max_ratio.unwrap() > 0.0, "{row:?}");
    let csv = railhunt::analysis::sweep::rows_csv(sweep.fields(), true, &[row]);
    let header = csv.lines().next().unwrap();
    assert!(
        header.contains("running_f0_hz,sum_y_exceeded_kmh,sum_y_max_ratio"),
        "{header}"
    );
}

#[test]
fn splitmix64_gives_the_published_sequence() {
    // Reference outputs of splitmix64.c (Vigna) from the seed 0.
    let mut random = SplitMix64::new(0);
    assert_eq!(random.next_u64(), 0xe220_a839_7b1d_cdaf);
    assert_eq!(random.next_u64(), 0x6e78_9e6a_a1b9_65f4);
    assert_eq!(random.next_u64(), 0x06c4_5d18_8009_454f);
    let mut random = SplitMix64::new(7);
    for n in [1, 2, 3, 1000] {
        assert!((0..200).all(|_| random.below(n) < n));
    }
    assert!((0..1000).all(|_| (0.0..1.0).contains(&random.next_f64())));
}

#[test]
fn the_latin_hypercube_is_deterministic_and_stratified() {
    let a = latin_hypercube(50, 3, 2019);
    assert_eq!(a, latin_hypercube(50, 3, 2019));
    assert_ne!(a, latin_hypercube(50, 3, 2020));
    for d in 0..3 {
        let mut strata: Vec<usize> = a.iter().map(|p| (p[d] * 50.0).floor() as usize).collect();
        strata.sort_unstable();
        assert_eq!(strata, (0..50).collect::<Vec<_>>(), "dimension {d}");
    }
    // The pairing of the strata differs between dimensions (not the same permutation).
    let stratum = |p: &Vec<f64>, d: usize| (p[d] * 50.0).floor() as usize;
    assert!(a.iter().any(|p| stratum(p, 0) != stratum(p, 1)));

    let s = sweep(
        r#"
        [[axis]]
        field = "crosswind"
        values = [0.0, 10.0]
        [latin_hypercube]
        seed = 5
        n = 8
        [[latin_hypercube.range]]
        field = "configuration.contact.friction_coefficient"
        low = 0.2
        high = 0.4
        "#,
    )
    .unwrap();
    assert_eq!(s.points().len(), 16);
    let friction: Vec<f64> = s.points()[..8].iter().map(|p| p[1]).collect();
    let mut strata: Vec<usize> = friction
        .iter()
        .map(|&f| ((f - 0.2) / 0.2 * 8.0).floor() as usize)
        .collect();
    strata.sort_unstable();
    assert_eq!(strata, (0..8).collect::<Vec<_>>());
    // Each grid point gets the same design.
    let second: Vec<f64> = s.points()[8..].iter().map(|p| p[1]).collect();
    assert_eq!(friction, second);
}

const CHEAP: &str = r#"
[base]
case = "crosswind-centrifugal-10.7"
[compute]
linear = true
hopf = false
nonlinear = false
[settings]
linear_scan_step_kmh = 50
linear_tolerance_kmh = 5
[[axis]]
field = "crosswind"
values = [-10.0, 0.0, 10.0]
"#;

fn railhunt(args: &[&str]) -> (bool, String, String) {
    let output = Command::new(env!("CARGO_BIN_EXE_railhunt"))
        .args(args)
        .output()
        .unwrap();
    (
        output.status.success(),
        String::from_utf8_lossy(&output.stdout).into_owned(),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap()
}

#[test]
fn a_resumed_sweep_computes_only_the_missing_points_and_writes_the_same_csv() {
    let dir = std::env::temp_dir().join(format!("railhunt-sweep-test-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let spec = dir.join("spec.toml");
    std::fs::write(&spec, CHEAP).unwrap();
    let spec = spec.to_str().unwrap();
    let full = dir.join("full");
    let (ok, _, err) = railhunt(&["sweep", spec, "--out", full.to_str().unwrap()]);
    assert!(ok, "{err}");
    assert!(err.contains("3 points computed"), "{err}");
    let csv = read(&full.join("sweep.csv"));
    assert_eq!(csv.lines().count(), 4, "{csv}");
    assert!(
        csv.starts_with("point,crosswind,status,linear_kmh"),
        "{csv}"
    );
    assert!(full.join("sweep.png").is_file() && full.join("sweep.json").is_file());
    let rows: Vec<String> = read(&full.join("sweep-points.jsonl"))
        .lines()
        .map(String::from)
        .collect();
    assert_eq!(rows.len(), 3);

    // An interrupted run: the row of point 1 only, then half a line.
    let resumed = dir.join("resumed");
    std::fs::create_dir_all(&resumed).unwrap();
    let one = rows.iter().find(|r| r.contains("\"point\":1,")).unwrap();
    std::fs::write(
        resumed.join("sweep-points.jsonl"),
        format!("{one}\n{}", &rows[0][..20]),
    )
    .unwrap();
    let (ok, plan, err) = railhunt(&["sweep", spec, "--out", resumed.to_str().unwrap(), "--plan"]);
    assert!(ok, "{err}");
    assert!(plan.contains("\"missing\":[0,2]"), "{plan}");
    let (ok, _, err) = railhunt(&["sweep", spec, "--out", resumed.to_str().unwrap()]);
    assert!(ok, "{err}");
    assert!(
        err.contains("2 points computed") && err.contains("1 from the checkpoint"),
        "{err}"
    );
    assert_eq!(read(&resumed.join("sweep.csv")), csv);
    // The cut line is gone: one row per point.
    assert_eq!(read(&resumed.join("sweep-points.jsonl")).lines().count(), 3);
    // A third run computes nothing.
    let (ok, _, err) = railhunt(&["sweep", spec, "--out", resumed.to_str().unwrap()]);
    assert!(ok && err.contains("0 points computed"), "{err}");

    // One point on its own (the worker interface) gives the checkpoint's row.
    let (ok, line, err) = railhunt(&["sweep", spec, "--point", "2"]);
    assert!(ok, "{err}");
    let strip = |row: &str| {
        let mut value: serde_json::Value = serde_json::from_str(row).unwrap();
        value.as_object_mut().unwrap().remove("seconds");
        value
    };
    let two = rows.iter().find(|r| r.contains("\"point\":2,")).unwrap();
    assert_eq!(strip(line.trim()), strip(two));

    // --collect refuses an incomplete checkpoint; another spec's folder is refused.
    let partial = dir.join("partial");
    std::fs::create_dir_all(&partial).unwrap();
    std::fs::write(partial.join("sweep-points.jsonl"), format!("{one}\n")).unwrap();
    let (ok, _, err) = railhunt(&[
        "sweep",
        spec,
        "--out",
        partial.to_str().unwrap(),
        "--collect",
    ]);
    assert!(
        !ok && err.contains("2 of 3 points") && err.contains("0, 2"),
        "{err}"
    );
    let other = dir.join("other.toml");
    std::fs::write(&other, CHEAP.replace("[-10.0, 0.0, 10.0]", "[-10.0, 0.0]")).unwrap();
    let (ok, _, err) = railhunt(&[
        "sweep",
        other.to_str().unwrap(),
        "--out",
        full.to_str().unwrap(),
    ]);
    assert!(!ok && err.contains("another sweep"), "{err}");
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn the_example_specifications_are_valid() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/sweeps");
    for (name, points) in [
        ("crosswind-radius.toml", 42),
        ("bench-24.toml", 24),
        ("damper-tolerance-lhs.toml", 32),
        ("running-stability-yaw-damper.toml", 4),
    ] {
        let path = root.join(name);
        let (ok, plan, err) = railhunt(&["sweep", path.to_str().unwrap(), "--plan"]);
        assert!(ok, "{name}: {err}");
        assert!(
            plan.contains(&format!("\"points\":{points},")),
            "{name}: {plan}"
        );
    }
}

#[test]
fn a_bad_spec_or_output_folder_is_reported_before_anything_is_computed_or_written() {
    let dir = std::env::temp_dir().join(format!("railhunt-sweep-early-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let spec = dir.join("spec.toml");
    std::fs::write(&spec, CHEAP).unwrap();
    let blocker = dir.join("a-file");
    std::fs::write(&blocker, "not a folder").unwrap();
    let out = blocker.join("out");
    let (ok, _, err) = railhunt(&[
        "sweep",
        spec.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        !ok && err.contains("cannot create the output folder"),
        "{err}"
    );
    assert!(!err.contains("points computed"), "{err}");

    let bad = dir.join("bad.toml");
    std::fs::write(
        &bad,
        CHEAP.replace("\"crosswind\"", "\"configuration.track.radios\""),
    )
    .unwrap();
    let out = dir.join("never");
    let (ok, _, err) = railhunt(&[
        "sweep",
        bad.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        !ok && err.contains("radios") && err.contains("radius"),
        "{err}"
    );
    assert!(
        err.contains("bad.toml"),
        "the message names the file: {err}"
    );
    assert!(!out.exists());
    let _ = std::fs::remove_dir_all(&dir);
}

#[test]
fn checkpoint_rows_of_a_random_design_are_read_back_as_its_points() {
    let s = sweep(
        r#"
        [latin_hypercube]
        seed = 11
        n = 40
        [[latin_hypercube.range]]
        field = "configuration.vehicle.secondary.yaw_damper.damping"
        low = 2.312e5
        high = 3.468e5
        [[latin_hypercube.range]]
        field = "pair.wheelset_geometry.flange_back_spacing"
        low = 1.351
        high = 1.355
        "#,
    )
    .unwrap();
    let text: String = (0..s.points().len())
        .map(|k| {
            let row = PointRow::blank(s.hash().to_string(), k, s.points()[k].clone());
            row.to_json_line() + "\n"
        })
        .collect();
    let rows = read_checkpoint(&s, &text).unwrap();
    assert!(rows.iter().all(Option::is_some));
    // A value that is really different is refused.
    let changed = text.replacen("\"values\":[", "\"values\":[1.0e6,", 1);
    assert!(read_checkpoint(&s, &changed).is_err());
}
