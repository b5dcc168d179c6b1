//! The portable build of the FMU's binary: the railhunt cdylib linked against glibc 2.17 (the
//! manylinux2014 baseline), so that it loads on every x86-64 Linux with glibc 2.17 or newer
//! (RHEL/CentOS 7, 8, 9, Ubuntu 18.04 and newer, Debian 9 and newer, SLES 12 and newer).
//!
//! `cargo zigbuild --target x86_64-unknown-linux-gnu.2.17` compiles with the installed Rust
//! target `x86_64-unknown-linux-gnu` and links with zig, which ships the glibc 2.17 symbol
//! versions, so the library asks for no symbol version newer than `GLIBC_2.17` whatever the
//! build machine's glibc. Both tools come from PyPI (the `ziglang` wheel holds the zig
//! toolchain, the `cargo-zigbuild` wheel the driver) at the versions pinned in
//! `fmu-build/portable-requirements.txt`; they are installed into a virtual environment in
//! `target/zigenv` when it is missing or was made from another version of that file, so a fresh
//! clone needs nothing beyond cargo, Python 3 with `venv` and the package registry.

use std::ffi::OsString;
use std::path::{Path, PathBuf};
use std::process::Command;

/// The Rust target with the glibc version suffix cargo-zigbuild understands.
const TARGET: &str = "x86_64-unknown-linux-gnu.2.17";
/// The target directory's sub-directory of that target (without the glibc suffix).
const TARGET_DIRECTORY: &str = "x86_64-unknown-linux-gnu";
/// The pinned tools, relative to the workspace root.
const REQUIREMENTS: &str = "fmu-build/portable-requirements.txt";

/// Runs `command`; an error naming `what` if it cannot start or fails.
fn run(command: &mut Command, what: &str) -> Result<(), String> {
    let status = command
        .status()
        .map_err(|e| format!("cannot start {what}: {e}"))?;
    if status.success() {
        Ok(())
    } else {
        Err(format!("{what} failed ({status})"))
    }
}

/// The virtual environment with the pinned tools, installed into `target/zigenv` if it is
/// missing or stale; returns its `bin` directory.
fn toolchain(root: &Path, target: &Path) -> Result<PathBuf, String> {
    let requirements_path = root.join(REQUIREMENTS);
    let requirements = std::fs::read(&requirements_path)
        .map_err(|e| format!("cannot read {}: {e}", requirements_path.display()))?;
    let environment = target.join("zigenv");
    let bin = environment.join("bin");
    let stamp = environment.join("requirements.txt");
    let current = bin.join("cargo-zigbuild").is_file()
        && std::fs::read(&stamp).is_ok_and(|installed| installed == requirements);
    if current {
        return Ok(bin);
    }
    eprintln!(
        "fmu-build: installing the portable toolchain ({REQUIREMENTS}) into {}",
        environment.display()
    );
    if environment.exists() {
        std::fs::remove_dir_all(&environment)
            .map_err(|e| format!("cannot remove {}: {e}", environment.display()))?;
    }
    let python = std::env::var_os("PYTHON").unwrap_or_else(|| "python3".into());
    run(
        Command::new(&python)
            .arg("-m")
            .arg("venv")
            .arg(&environment),
        "python3 -m venv (Python 3 with venv is needed for the portable build; or use --native)",
    )?;
    run(
        Command::new(bin.join("pip"))
            .args(["install", "--quiet", "--disable-pip-version-check", "-r"])
            .arg(&requirements_path),
        "pip install of the portable toolchain",
    )?;
    std::fs::write(&stamp, &requirements)
        .map_err(|e| format!("cannot write {}: {e}", stamp.display()))?;
    Ok(bin)
}

/// Builds the cdylib against glibc 2.17; returns the library's path.
pub fn build(root: &Path, target: &Path) -> Result<PathBuf, String> {
    let bin = toolchain(root, target)?;
    // cargo-zigbuild finds zig as `python3 -m ziglang`: the environment's python3 comes first.
    let mut path = OsString::from(bin.as_os_str());
    if let Some(inherited) = std::env::var_os("PATH") {
        path.push(":");
        path.push(inherited);
    }
    run(
        Command::new(bin.join("cargo-zigbuild"))
            .args([
                "build",
                "--release",
                "--lib",
                "-p",
                "railhunt",
                "--target",
                TARGET,
            ])
            .env("PATH", path)
            .current_dir(root),
        "cargo zigbuild of the railhunt cdylib for glibc 2.17",
    )?;
    Ok(target
        .join(TARGET_DIRECTORY)
        .join("release")
        .join("librailhunt.so"))
}
