//! `railhunt simulate` streams its samples to disk: its peak memory does not grow with the
//! duration of the run (issue 13). One test in its own binary, so that no other test's child
//! process shares the measurement.

#![cfg(target_os = "linux")]

use std::process::Command;

/// Peak resident memory (KiB) of one `railhunt simulate` run, from the kernel's accounting of
/// that child (wait4), and the number of CSV data rows it wrote.
// The child is reaped by wait4 (which also gives its rusage), not by Child::wait.
#[allow(clippy::zombie_processes)]
fn peak_kib(duration: &str, interval: &str, out: &std::path::Path) -> (i64, usize) {
    let child = Command::new(env!("CARGO_BIN_EXE_railhunt"))
        .args(["simulate", "--no-quasi-static", "--duration", duration])
        .args([
            "--output-interval",
            interval,
            "--out",
            out.to_str().unwrap(),
        ])
        .stderr(std::process::Stdio::null())
        .spawn()
        .expect("the binary runs");
    let mut status = 0;
    // SAFETY: rusage is plain old data; wait4 fills it for the child it reaps.
    let mut usage: libc::rusage = unsafe { std::mem::zeroed() };
    let pid = unsafe { libc::wait4(child.id() as libc::pid_t, &mut status, 0, &mut usage) };
    assert_eq!(pid, child.id() as libc::pid_t);
    assert!(
        libc::WIFEXITED(status) && libc::WEXITSTATUS(status) == 0,
        "status {status}"
    );
    let csv = std::fs::read_to_string(out.join("simulation.csv")).unwrap();
    (usage.ru_maxrss, csv.lines().count() - 1)
}

#[test]
fn the_peak_memory_of_simulate_does_not_grow_with_the_duration() {
    let out = std::env::temp_dir().join(format!("railhunt-streaming-{}", std::process::id()));
    let (short, short_rows) = peak_kib("1", "0.0005", &out);
    let (long, long_rows) = peak_kib("40", "0.0005", &out);
    std::fs::remove_dir_all(&out).unwrap();
    assert_eq!((short_rows, long_rows), (2001, 80001));
    // Holding the 80 000 samples (~2 kB each with their forces) would add over 150 MB; the
    // figures keep at most 10 000 states (~4 MB).
    assert!(
        long <= short + 16 * 1024,
        "peak {long} KiB for 40 s against {short} KiB for 1 s"
    );
    assert!(long < 256 * 1024, "peak {long} KiB");
    eprintln!("peak resident memory: {short} KiB (1 s), {long} KiB (40 s)");
}
