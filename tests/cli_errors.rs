//! What a user sees when a command is given something it cannot do: one line on stderr that
//! says what was wrong and what is allowed, a failing exit status, and no output files.

use std::path::PathBuf;
use std::process::Command;

fn railhunt(args: &[&str]) -> (bool, String) {
    let output = Command::new(env!("CARGO_BIN_EXE_railhunt"))
        .args(args)
        .output()
        .expect("the binary runs");
    (
        output.status.success(),
        String::from_utf8_lossy(&output.stderr).into_owned(),
    )
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("railhunt-cli-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    dir
}

#[test]
fn a_speed_out_of_range_names_the_allowed_range() {
    let out = scratch("speed");
    for speed in ["-5", "0", "5000", "NaN"] {
        let (ok, stderr) = railhunt(&[
            "limit-cycle",
            "--case",
            "no-aero",
            "--speed",
            speed,
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(!ok, "--speed {speed} accepted");
        assert!(
            stderr.contains("must be above 0 and at most 1000 km/h"),
            "--speed {speed}: {stderr}"
        );
    }
    assert!(!out.exists(), "nothing is written");
}

#[test]
fn an_unknown_case_or_pair_lists_the_known_ones() {
    let (ok, stderr) = railhunt(&["critical-speed", "--case", "no-such-case"]);
    assert!(!ok && stderr.contains("unknown case 'no-such-case'") && stderr.contains("no-aero"));
    let (ok, stderr) = railhunt(&[
        "critical-speed",
        "--case",
        "no-aero",
        "--pair",
        "R-UIC519-X",
    ]);
    assert!(
        !ok && stderr.contains("unknown pair 'R-UIC519-X'") && stderr.contains("S1002-UIC60-1in40")
    );
}

#[test]
fn a_missing_or_malformed_case_file_is_named() {
    let (ok, stderr) = railhunt(&["pairing", "--pairs", "/nonexistent/pairs.toml"]);
    assert!(
        !ok && stderr.contains("cannot read /nonexistent/pairs.toml"),
        "{stderr}"
    );
    let dir = scratch("cases");
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("cases.toml");
    std::fs::write(&file, "colour = 1\n").unwrap();
    let (ok, stderr) = railhunt(&["critical-speed", "--cases", file.to_str().unwrap()]);
    assert!(
        !ok && stderr.contains("cases.toml") && stderr.contains("unknown field `colour`"),
        "{stderr}"
    );
}

#[test]
fn a_speed_without_a_limit_cycle_is_said_so_with_the_speeds_that_have_one() {
    // No-aero on the paper's curve is stable at 150 km/h and hunts from its Hopf speed
    // (196 km/h with the default pair) on.
    let out = scratch("rest");
    let (ok, stderr) = railhunt(&[
        "spectrum",
        "--case",
        "no-aero",
        "--speed",
        "150",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!ok, "a spectrum of a motion at rest was written");
    assert!(
        stderr.contains("no limit cycle at 150 km/h")
            && stderr.contains("the path following finds oscillations at"),
        "{stderr}"
    );
    assert!(!out.exists(), "nothing is written");
}

#[test]
fn a_negative_value_is_a_range_error_not_an_unknown_argument() {
    let out = scratch("negative");
    let (ok, stderr) = railhunt(&[
        "contact",
        "--gauge",
        "-1435",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!ok);
    assert!(
        stderr.contains("--gauge") && stderr.contains("-1435") && !stderr.contains("unexpected"),
        "{stderr}"
    );
}

#[test]
fn a_contact_table_step_or_a_run_beyond_the_limits_is_refused_before_any_work() {
    let out = scratch("limits");
    let out = out.to_str().unwrap();
    let (ok, stderr) = railhunt(&["contact", "--step", "1e-9", "--out", out]);
    assert!(
        !ok && stderr.contains("contact table") && stderr.contains("`step` = "),
        "{stderr}"
    );
    let (ok, stderr) = railhunt(&["contact", "--range", "1e9", "--out", out]);
    assert!(!ok && stderr.contains("`half_width`"), "{stderr}");
    let (ok, stderr) = railhunt(&[
        "simulate",
        "--duration",
        "3600",
        "--output-interval",
        "1e-5",
        "--out",
        out,
    ]);
    assert!(
        !ok && stderr.contains("360000001 samples") && stderr.contains("limit is 3600001"),
        "{stderr}"
    );
    let dir = scratch("limits-config");
    std::fs::create_dir_all(&dir).unwrap();
    let config = dir.join("fine.toml");
    std::fs::write(&config, "[contact_table]\nstep = 1e-12\n").unwrap();
    let (ok, stderr) = railhunt(&[
        "simulate",
        "--config",
        config.to_str().unwrap(),
        "--out",
        out,
    ]);
    assert!(
        !ok && stderr.contains("contact table") && stderr.contains("`step` = "),
        "{stderr}"
    );
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_configuration_that_is_not_a_regular_file_is_refused_before_it_is_opened() {
    let out = scratch("fifo");
    let (ok, stderr) = railhunt(&[
        "simulate",
        "--config",
        "/dev/zero",
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!ok && stderr.contains("not a regular file"), "{stderr}");
    let (ok, stderr) = railhunt(&["critical-speed", "--case", "all", "--cases", "/dev/zero"]);
    assert!(!ok && stderr.contains("not a regular file"), "{stderr}");
}

#[test]
fn an_output_folder_that_cannot_be_created_is_reported_before_the_computation() {
    let dir = scratch("unwritable");
    std::fs::create_dir_all(&dir).unwrap();
    let blocker = dir.join("a-file");
    std::fs::write(&blocker, "not a folder").unwrap();
    let out = blocker.join("out");
    let out = out.to_str().unwrap();
    for args in [
        vec!["critical-speed", "--case", "all", "--out", out],
        vec!["bifurcation", "--case", "all", "--out", out],
        vec![
            "limit-cycle",
            "--case",
            "no-aero",
            "--speed",
            "480",
            "--out",
            out,
        ],
        vec!["pairing", "--out", out],
        vec!["sensitivity", "--out", out],
        vec!["simulate", "--out", out],
    ] {
        let (ok, stderr) = railhunt(&args);
        assert!(!ok, "{args:?}");
        assert!(
            stderr.contains("cannot create the output folder")
                && !stderr.contains("pairs on")
                && !stderr.contains("variants in"),
            "{args:?}: {stderr}"
        );
    }
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn a_wheel_given_as_a_rail_or_a_profile_upside_down_is_named_as_such() {
    let root = env!("CARGO_MANIFEST_DIR");
    let out = scratch("roles");
    let out = out.to_str().unwrap();
    let wheel_file = format!("{root}/resources/profiles/MBench_S1002_v3.prw");
    let (ok, stderr) = railhunt(&["contact", "--rail", &wheel_file, "--out", out]);
    assert!(!ok && stderr.contains("is a wheel profile"), "{stderr}");
    let rail_table = format!("{root}/resources/en15302/SUIC519A.dat");
    let (ok, stderr) = railhunt(&["contact", "--wheel-left", &rail_table, "--out", out]);
    assert!(
        !ok && stderr.contains("as a rail head") && stderr.contains("upside down"),
        "{stderr}"
    );
}

#[test]
fn the_config_help_and_the_loader_agree_on_the_optional_fields() {
    let output = Command::new(env!("CARGO_BIN_EXE_railhunt"))
        .args(["help", "simulate"])
        .output()
        .unwrap();
    let help = String::from_utf8_lossy(&output.stdout).replace('\n', " ");
    assert!(help.contains("needs radius and superelevation"), "{help}");
    let dir = scratch("optional");
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("out");
    let run = |text: &str| {
        let config = dir.join("c.toml");
        std::fs::write(&config, text).unwrap();
        railhunt(&[
            "simulate",
            "--config",
            config.to_str().unwrap(),
            "--duration",
            "0.002",
            "--out",
            out.to_str().unwrap(),
        ])
    };
    // Said to be optional: accepted.
    for text in [
        "[integrator]\nmethod = \"rk4\"\n",
        "[integrator]\nmethod = \"dormand-prince\"\n",
        "[track]\nkind = \"straight\"\n",
    ] {
        let (ok, stderr) = run(text);
        assert!(ok, "{text}: {stderr}");
    }
    // Said to be needed: refused, naming the field.
    let (ok, stderr) = run("[track]\nkind = \"circular\"\n");
    assert!(!ok && stderr.contains("radius"), "{stderr}");
    std::fs::remove_dir_all(&dir).unwrap();
}

#[test]
fn running_stability_refuses_bad_speeds_tracks_and_cases_before_any_run() {
    let out = scratch("running");
    let dir = out.to_str().unwrap();
    for (args, expected) in [
        (vec!["--speeds", "200,fast"], "`fast` is not a number"),
        (vec!["--speeds", "2000"], "must lie in 10–900 km/h"),
        (vec!["--length", "50"], "must lie in 200–100000 m"),
        (vec!["--frequency", "0"], "must lie in 0.2–20 Hz"),
        (vec!["--case", "all"], "running-stability runs one"),
        (vec!["--spectrum", "german-medium"], "german-low"),
    ] {
        let mut full = vec!["running-stability", "--out", dir];
        full.extend(&args);
        let (ok, stderr) = railhunt(&full);
        assert!(!ok, "{args:?} accepted");
        assert!(stderr.contains(expected), "{args:?}: {stderr}");
    }
    assert!(!out.exists(), "nothing is written");
}
