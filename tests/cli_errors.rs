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
