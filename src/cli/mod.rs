//! The `railhunt` command line: argument definitions and the commands, which call the library
//! and write CSV, tables and PNG plots. The binary `src/bin/railhunt.rs` only calls [`main`].

mod bench;
mod contact;
mod csv;
mod output;
mod pairing;
mod running_stability;
mod sensitivity;
mod simulate;
mod stability;
mod sweep;

use clap::{Parser, Subcommand};
use std::process::ExitCode;

pub use bench::{limit_cycle, limit_cycle_model, micrometre_rails, BenchArgs};
pub use contact::{ConicityArgs, ContactArgs, PairArgs};
use output::check_output_dir;
pub use output::{Format, OutputArgs};
pub use pairing::{PairOption, PairingArgs};
pub use running_stability::RunningStabilityArgs;
pub use sensitivity::SensitivityArgs;
pub use simulate::SimulateArgs;
pub use stability::{BifurcationArgs, CaseArgs, CriticalSpeedArgs, SpeedCaseArgs};
pub use sweep::SweepArgs;

/// Nonlinear hunting stability of a high-speed railway vehicle on a curved track under steady
/// aerodynamic load (Wu, Zeng, Lai & Yu, Vehicle System Dynamics 2019).
#[derive(Debug, Parser)]
#[command(name = "railhunt", version, about, long_about = None)]
pub struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Debug, Subcommand)]
enum Command {
    /// Tabulate the wheel–rail contact geometry of a wheelset: CSV and PNG plots of Δr(y),
    /// contact angles, wheelset roll and contact positions, and the contact jumps.
    Contact(ContactArgs),
    /// Equivalent conicity tan γe by EN 15302 Annex B for amplitudes 1.0 to 7.5 mm.
    Conicity(ConicityArgs),
    /// Simulate the vehicle in time from a parameter file with a speed profile and crosswind:
    /// CSV of all states, normal and lateral wheel–rail forces and Q/P, PNG time histories and
    /// phase planes.
    Simulate(SimulateArgs),
    /// Run the project's main job: everything the model computes so far for the default
    /// vehicle and profile pair, written to --out (contact table and plots, conicity, the
    /// critical speeds and bifurcation diagrams of the nine paper cases).
    Study(OutputArgs),
    /// Hopf, nonlinear and linear critical speeds by path following (paper §2.4); prints
    /// `case,hopf_kmh,nonlinear_critical_kmh,linear_critical_kmh` (empty field: none in the
    /// range 100–900 km/h) and writes the bifurcation data.
    CriticalSpeed(CriticalSpeedArgs),
    /// Bifurcation diagrams (half peak-to-peak lateral displacement against speed, both
    /// branches, every wheelset and frame; overlays as Figs. 6 and 8): CSV and PNG.
    Bifurcation(BifurcationArgs),
    /// Time histories and phase planes (y–ẏ, ψ–ψ̇) of wheelsets and frames in the limit cycle at
    /// one speed (as Figs. 7, 9, 10): CSV and PNG.
    LimitCycle(SpeedCaseArgs),
    /// FFT of a wheelset's lateral motion in the limit cycle (1 kHz, Hann window): the
    /// fundamental and its harmonics as a table, CSV and PNG (§5).
    Spectrum(SpeedCaseArgs),
    /// Critical speeds (linear, v_h, v_n) and equivalent conicity over wheel–rail profile
    /// pairs, straight track and the paper's curve: CSV, table and a PNG plot of v_n and v_h
    /// against tan γe at 3 mm with the conicity limit for --limit-speed.
    Pairing(PairingArgs),
    /// Sensitivity of the critical speeds (linear for every case, v_h and v_n for no-aero and
    /// straight-no-aero) to each value the paper does not give, varied over a plausible range:
    /// CSV, table and tornado diagrams (PNG).
    Sensitivity(SensitivityArgs),
    /// Stability maps: the critical speeds over a grid or a Latin hypercube of any fields of a
    /// case or pair file (SPEC.toml, docs/sweep.md), checkpointed in --out: CSV, PNG and JSON.
    Sweep(SweepArgs),
    /// EN 14363 running stability: a case over irregular track (a named spectrum or a
    /// measured file) at a list of speeds, ΣY and the bogie-frame acceleration band-pass
    /// filtered about the hunting frequency, sliding rms against the limits: CSV, table and a
    /// PNG of the ratios with v_h and v_n.
    RunningStability(RunningStabilityArgs),
    /// Measure the speed of the building blocks (release build; figures, not assertions).
    Bench(BenchArgs),
}

/// `railhunt study`: the main job.
fn study(output: &OutputArgs) -> Result<(), String> {
    check_output_dir(&output.out)?;
    let contact_args = <ContactArgs as clap::FromArgMatches>::from_arg_matches(
        &<ContactArgs as clap::Args>::augment_args(clap::Command::new("contact"))
            .get_matches_from(["contact", "--out", &output.out.to_string_lossy()]),
    )
    .map_err(|e| e.to_string())?;
    contact::run_contact(&contact_args)?;
    let conicity = contact::conicity_table(&contact_args.pair)?;
    let path = output.out.join("conicity.csv");
    conicity.write_csv(&path)?;
    eprintln!("railhunt study: wrote {}", path.display());
    print!("{}", conicity.to_aligned(4));
    let table = stability::study_critical_speeds(&output.out)?;
    eprintln!(
        "railhunt study: wrote critical-speeds.csv and the bifurcation diagrams in {}",
        output.out.display()
    );
    print!("{table}");
    Ok(())
}

/// Parses the arguments, runs the command and turns an error into a message on standard error
/// and a non-zero exit status.
pub fn main() -> ExitCode {
    // A value such as `--gauge -1435` is a value (checked against its range), not an option.
    let command = <Cli as clap::CommandFactory>::command()
        .mut_subcommands(|subcommand| subcommand.allow_negative_numbers(true));
    let cli = match <Cli as clap::FromArgMatches>::from_arg_matches(&command.get_matches()) {
        Ok(cli) => cli,
        Err(error) => error.exit(),
    };
    let result = match cli.command {
        Command::Contact(args) => contact::run_contact(&args),
        Command::Conicity(args) => contact::run_conicity(&args),
        Command::Simulate(args) => simulate::run(&args),
        Command::Study(args) => study(&args),
        Command::Bench(args) => bench::run(&args),
        Command::Pairing(args) => pairing::run(&args),
        Command::Sensitivity(args) => sensitivity::run(&args),
        Command::Sweep(args) => sweep::run(&args),
        Command::RunningStability(args) => running_stability::run(&args),
        Command::CriticalSpeed(args) => stability::run_critical_speed(&args),
        Command::Bifurcation(args) => stability::run_bifurcation(&args),
        Command::LimitCycle(args) => stability::run_limit_cycle(&args),
        Command::Spectrum(args) => stability::run_spectrum(&args),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("railhunt: {message}");
            ExitCode::FAILURE
        }
    }
}
