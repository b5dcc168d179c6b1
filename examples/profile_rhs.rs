//! Profiling harness of the right-hand side (docs/performance.md, "Where the time goes").
//!
//! ```text
//! cargo build --release --example profile_rhs
//! target/release/examples/profile_rhs state /tmp/cycle.json        # the bench's limit-cycle state
//! valgrind --tool=callgrind target/release/examples/profile_rhs rhs /tmp/cycle.json 2000
//! valgrind --tool=callgrind target/release/examples/profile_rhs rhs-irregular /tmp/cycle.json 2000
//! valgrind --tool=callgrind target/release/examples/profile_rhs cycle /tmp/cycle.json 500
//! perf record -g target/release/examples/profile_rhs rhs /tmp/cycle.json 2000000
//! ```
//!
//! `state` runs the default model onto the limit cycle on which `railhunt bench` measures
//! `rhs_ns` (30 s simulated) and writes the state as JSON (exact: every number round-trips).
//! `rhs` reads it and evaluates the right-hand side COUNT times there, so that the profile of
//! the RHS is not mixed with the set-up; the instruction count per call is repeatable.
//! `rhs-irregular` does the same on rails that move by micrometres (`railhunt bench`'s
//! `rhs_irregular_ns`), so that the cost of the irregularity can be counted.
//! `cycle` integrates COUNT steps of RK4 at 1 ms (4·COUNT right-hand sides) from the state
//! along the limit cycle, so that the count averages over the states of the cycle (the
//! normal-force iterations and the lifted wheels vary along it), not one state's.

use std::hint::black_box;
use std::process::ExitCode;
use std::sync::Arc;

use railhunt::simulation::{Integrator, Simulation};
use railhunt::vehicle::state::{State, STATE_COUNT};

/// Largest number of evaluations accepted.
const MAX_COUNT: u64 = 100_000_000;

fn run(arguments: &[String]) -> Result<(), String> {
    let usage = "usage: profile_rhs state FILE | profile_rhs rhs|rhs-irregular|cycle FILE COUNT";
    match arguments {
        [mode, file] if mode == "state" => {
            let (_, _, state) = railhunt::cli::limit_cycle()?;
            let text = serde_json::to_string(&state.to_vec()).map_err(|e| e.to_string())?;
            std::fs::write(file, text).map_err(|e| format!("cannot write {file}: {e}"))
        }
        [mode, file, count] if ["rhs", "rhs-irregular", "cycle"].contains(&mode.as_str()) => {
            let count: u64 = count
                .parse()
                .ok()
                .filter(|c| (1..=MAX_COUNT).contains(c))
                .ok_or(format!("COUNT must be an integer from 1 to {MAX_COUNT}"))?;
            let text =
                std::fs::read_to_string(file).map_err(|e| format!("cannot read {file}: {e}"))?;
            let values: Vec<f64> = serde_json::from_str(&text).map_err(|e| e.to_string())?;
            let state: State = values
                .try_into()
                .map_err(|_| format!("{file} must hold {STATE_COUNT} numbers"))?;
            let (model, inputs) = railhunt::cli::limit_cycle_model()?;
            let model = if mode == "rhs-irregular" {
                railhunt::cli::micrometre_rails(&model)?
            } else {
                model.as_ref().clone()
            };
            let model = Arc::new(model);
            if mode == "cycle" {
                let step = 1e-3;
                let mut simulation =
                    Simulation::new(model, Integrator::Rk4 { step }, state, 0.0, inputs)
                        .map_err(|e| e.to_string())?;
                return simulation
                    .advance_to(count as f64 * step, |_, x| {
                        black_box(x);
                    })
                    .map_err(|e| e.to_string());
            }
            let mut derivative = [0.0; STATE_COUNT];
            for _ in 0..count {
                model
                    .derivatives(0.0, black_box(&state), &inputs, &mut derivative)
                    .map_err(|e| e.to_string())?;
                black_box(&derivative);
            }
            Ok(())
        }
        _ => Err(usage.to_string()),
    }
}

fn main() -> ExitCode {
    let arguments: Vec<String> = std::env::args().skip(1).collect();
    match run(&arguments) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            eprintln!("profile_rhs: {message}");
            ExitCode::FAILURE
        }
    }
}
