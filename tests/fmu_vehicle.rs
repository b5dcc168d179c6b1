//! The RailVehicle FMU through its exported C functions (`railhunt::fmu::fmi2…`), driven the
//! way a master drives it: the kept `modelDescription.xml`, variables document and README table are current,
//! the table covers every state and every numeric parameter, a run through the C interface
//! equals the same `Simulation` advanced directly bit for bit, FMU states continue bit for bit,
//! physical failures are fmi2Discard, and misuse is an error that leaves the instance usable.

use std::collections::HashMap;
use std::ffi::{c_char, CString};
use std::path::{Path, PathBuf};
use std::ptr;
use std::sync::{Arc, OnceLock};

use railhunt::analysis::equilibrium::quasi_static_state;
use railhunt::configuration::Configuration;
use railhunt::fmi::abi::{
    Fmi2Boolean, Fmi2Component, Fmi2FmuState, Fmi2Status, Fmi2String, FMI2_CO_SIMULATION,
    FMI2_FALSE, FMI2_LAST_SUCCESSFUL_TIME, FMI2_TERMINATED, FMI2_TRUE,
};
use railhunt::fmi::master::{self, MasterLog};
use railhunt::fmi::model::{Causality, StartValue, Variability, Variable};
use railhunt::fmi::model_description::generate;
use railhunt::fmu::parameters::{FmuParameters, IntegratorMethod, REAL_PARAMETERS};
use railhunt::fmu::{
    self as fmu, interface_table, variables_document, with_interface_table, VehicleFmu,
    MODEL_DESCRIPTION_PATH, README_PATH, VARIABLES_DOCUMENT_PATH,
};
use railhunt::simulation::Simulation;
use railhunt::vehicle::model::Inputs;
use railhunt::vehicle::state::{index, State, STATE_COUNT, STATE_TABLE};

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

/// The repository's `resources/`, laid out as the FMU's.
fn resources() -> PathBuf {
    root().join("resources")
}

fn table() -> &'static [Variable] {
    static TABLE: OnceLock<Vec<Variable>> = OnceLock::new();
    TABLE.get_or_init(|| generate::<VehicleFmu>().unwrap().table.variables().to_vec())
}

fn vr(name: &str) -> u32 {
    static REFERENCES: OnceLock<HashMap<String, u32>> = OnceLock::new();
    let references = REFERENCES.get_or_init(|| {
        table()
            .iter()
            .map(|variable| (variable.name.to_string(), variable.value_reference))
            .collect()
    });
    *references
        .get(name)
        .unwrap_or_else(|| panic!("no variable {name}"))
}

fn c(text: &str) -> CString {
    CString::new(text).unwrap()
}

fn file_uri(path: &Path) -> String {
    master::file_uri(path).unwrap()
}

struct Fmu {
    component: Fmi2Component,
    log: Box<MasterLog>,
    time: f64,
}

fn instantiate(location: Option<&str>, guid: &str) -> (Fmi2Component, Box<MasterLog>) {
    let log = MasterLog::new();
    let functions = log.callbacks();
    let (name, guid) = (c("vehicle"), c(guid));
    let location = location.map(c);
    // SAFETY: valid strings and callbacks; the log outlives the instance.
    let component = unsafe {
        fmu::fmi2Instantiate(
            name.as_ptr(),
            FMI2_CO_SIMULATION,
            guid.as_ptr(),
            location.as_ref().map_or(ptr::null(), |l| l.as_ptr()),
            &functions,
            FMI2_FALSE,
            FMI2_FALSE,
        )
    };
    (component, log)
}

impl Fmu {
    fn new() -> Self {
        let guid = generate::<VehicleFmu>().unwrap().guid;
        let (component, log) = instantiate(Some(&file_uri(&resources())), &guid);
        assert!(!component.is_null(), "{:?}", log.records());
        Self {
            component,
            log,
            time: 0.0,
        }
    }

    fn last_message(&self) -> String {
        self.log.last_message()
    }

    fn set_reals(&self, names: &[&str], values: &[f64]) -> Fmi2Status {
        let vrs: Vec<u32> = names.iter().map(|name| vr(name)).collect();
        // SAFETY: arrays of equal length.
        unsafe { fmu::fmi2SetReal(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr()) }
    }

    fn set_real(&self, name: &str, value: f64) {
        assert_eq!(
            self.set_reals(&[name], &[value]),
            Fmi2Status::Ok,
            "{}",
            self.last_message()
        );
    }

    fn set_integer(&self, name: &str, value: i32) {
        let reference = vr(name);
        // SAFETY: one element.
        let status = unsafe { fmu::fmi2SetInteger(self.component, &reference, 1, &value) };
        assert_eq!(status, Fmi2Status::Ok, "{}", self.last_message());
    }

    fn set_boolean(&self, name: &str, value: bool) {
        let reference = vr(name);
        let value: Fmi2Boolean = if value { FMI2_TRUE } else { FMI2_FALSE };
        // SAFETY: one element.
        let status = unsafe { fmu::fmi2SetBoolean(self.component, &reference, 1, &value) };
        assert_eq!(status, Fmi2Status::Ok, "{}", self.last_message());
    }

    fn set_string(&self, name: &str, value: &str) {
        let reference = vr(name);
        let text = c(value);
        let pointer = text.as_ptr();
        // SAFETY: one element.
        let status = unsafe { fmu::fmi2SetString(self.component, &reference, 1, &pointer) };
        assert_eq!(status, Fmi2Status::Ok, "{}", self.last_message());
    }

    fn get_reals(&self, vrs: &[u32]) -> (Fmi2Status, Vec<f64>) {
        let mut values = vec![f64::NAN; vrs.len()];
        // SAFETY: arrays of equal length.
        let status = unsafe {
            fmu::fmi2GetReal(self.component, vrs.as_ptr(), vrs.len(), values.as_mut_ptr())
        };
        (status, values)
    }

    fn real(&self, name: &str) -> f64 {
        let (status, values) = self.get_reals(&[vr(name)]);
        assert_eq!(status, Fmi2Status::Ok, "{}", self.last_message());
        values[0]
    }

    /// All 53 states, by their STATE_TABLE names.
    fn states(&self) -> State {
        let vrs: Vec<u32> = STATE_TABLE.iter().map(|info| vr(info.name)).collect();
        let (status, values) = self.get_reals(&vrs);
        assert_eq!(status, Fmi2Status::Ok, "{}", self.last_message());
        let mut state = [0.0; STATE_COUNT];
        state.copy_from_slice(&values);
        state
    }

    fn initialize(&mut self) -> Fmi2Status {
        // SAFETY: a live component.
        unsafe {
            assert_eq!(
                fmu::fmi2SetupExperiment(self.component, FMI2_FALSE, 0.0, 0.0, FMI2_FALSE, 0.0),
                Fmi2Status::Ok
            );
            assert_eq!(
                fmu::fmi2EnterInitializationMode(self.component),
                Fmi2Status::Ok
            );
            fmu::fmi2ExitInitializationMode(self.component)
        }
    }

    fn initialized(mut self) -> Self {
        let status = self.initialize();
        assert_eq!(status, Fmi2Status::Ok, "{}", self.last_message());
        self
    }

    fn step_status(&self, tc: f64, h: f64) -> Fmi2Status {
        // SAFETY: a live component.
        unsafe { fmu::fmi2DoStep(self.component, tc, h, FMI2_FALSE) }
    }

    /// One communication step as a master takes it: inputs, doStep, time += h.
    fn step(&mut self, h: f64, speed: f64, wind: f64) {
        assert_eq!(
            self.set_reals(&["vehicle.v", "wind.v"], &[speed, wind]),
            Fmi2Status::Ok
        );
        let status = self.step_status(self.time, h);
        assert_eq!(status, Fmi2Status::Ok, "{}", self.last_message());
        self.time += h;
    }

    fn get_state(&self) -> Fmi2FmuState {
        let mut state: Fmi2FmuState = ptr::null_mut();
        // SAFETY: a live component.
        let status = unsafe { fmu::fmi2GetFMUstate(self.component, &mut state) };
        assert_eq!(status, Fmi2Status::Ok, "{}", self.last_message());
        state
    }

    fn set_state(&self, state: Fmi2FmuState) -> Fmi2Status {
        // SAFETY: a live component and state.
        unsafe { fmu::fmi2SetFMUstate(self.component, state) }
    }

    fn free_state(&self, mut state: Fmi2FmuState) {
        // SAFETY: a live component and state.
        let status = unsafe { fmu::fmi2FreeFMUstate(self.component, &mut state) };
        assert_eq!(status, Fmi2Status::Ok);
    }

    fn serialize(&self, state: Fmi2FmuState) -> Vec<u8> {
        let mut size = 0;
        // SAFETY: a live component and state; the buffer has the announced size.
        unsafe {
            assert_eq!(
                fmu::fmi2SerializedFMUstateSize(self.component, state, &mut size),
                Fmi2Status::Ok
            );
            let mut bytes = vec![0u8; size];
            assert_eq!(
                fmu::fmi2SerializeFMUstate(
                    self.component,
                    state,
                    bytes.as_mut_ptr().cast::<c_char>(),
                    size
                ),
                Fmi2Status::Ok
            );
            bytes
        }
    }

    fn deserialize(&self, bytes: &[u8]) -> (Fmi2Status, Fmi2FmuState) {
        let mut state: Fmi2FmuState = ptr::null_mut();
        // SAFETY: a live component; the buffer has `len` bytes.
        let status = unsafe {
            fmu::fmi2DeSerializeFMUstate(
                self.component,
                bytes.as_ptr().cast::<c_char>(),
                bytes.len(),
                &mut state,
            )
        };
        (status, state)
    }
}

impl Drop for Fmu {
    fn drop(&mut self) {
        // SAFETY: the component is live until here.
        unsafe { fmu::fmi2FreeInstance(self.component) };
    }
}

/// The scenario of the comparisons: a speed ramp from 240 to 300 km/h and a crosswind gust
/// (1 − cos, 12 m/s peak) in the middle, sampled at the communication points.
fn scenario(time: f64, duration: f64) -> (f64, f64) {
    let fraction = (time / duration).clamp(0.0, 1.0);
    let speed = (240.0 + 60.0 * fraction) / 3.6;
    let gust = if (0.25..0.75).contains(&fraction) {
        6.0 * (1.0 - (2.0 * std::f64::consts::PI * (fraction - 0.25) / 0.5).cos())
    } else {
        0.0
    };
    (speed, gust)
}

/// The same run natively: the FMU's configuration built by `Configuration::build_model`,
/// started as the FMU documents, advanced to the same communication points with the same held
/// inputs. Returns the states after every step.
fn native_run(parameters: &FmuParameters, h: f64, steps: usize) -> Vec<State> {
    let configuration: Configuration = parameters.configuration();
    let model = Arc::new(configuration.build_model(&resources()).unwrap());
    let (speed, wind) = scenario(0.0, h * steps as f64);
    let inputs = Inputs {
        speed,
        speed_rate: 0.0,
        crosswind: wind,
        rails: Default::default(),
    };
    let mut state = if parameters.start_from_quasi_static {
        quasi_static_state(&model, &inputs, 0.0, &[0.0; STATE_COUNT]).unwrap()
    } else {
        [0.0; STATE_COUNT]
    };
    configuration.disturbance.apply(&mut state);
    let mut simulation =
        Simulation::new(model, configuration.integrator, state, 0.0, inputs).unwrap();
    let mut time = 0.0;
    let mut states = vec![*simulation.state()];
    for _ in 0..steps {
        let (speed, crosswind) = scenario(time, h * steps as f64);
        simulation.set_inputs(Inputs {
            speed,
            speed_rate: 0.0,
            crosswind,
            rails: Default::default(),
        });
        simulation.advance_to(time + h, |_, _| {}).unwrap();
        time += h;
        states.push(*simulation.state());
    }
    states
}

fn fmu_run(configure: impl Fn(&Fmu), h: f64, steps: usize) -> Vec<State> {
    let instance = Fmu::new();
    configure(&instance);
    let (speed, wind) = scenario(0.0, h * steps as f64);
    instance.set_real("vehicle.v", speed);
    instance.set_real("wind.v", wind);
    let mut instance = instance.initialized();
    let mut states = vec![instance.states()];
    for _ in 0..steps {
        let (speed, wind) = scenario(instance.time, h * steps as f64);
        instance.step(h, speed, wind);
        states.push(instance.states());
    }
    states
}

fn assert_bits_equal(fmu: &[State], native: &[State]) {
    assert_eq!(fmu.len(), native.len());
    for (step, (a, b)) in fmu.iter().zip(native).enumerate() {
        for k in 0..STATE_COUNT {
            assert_eq!(
                a[k].to_bits(),
                b[k].to_bits(),
                "step {step}, {}: FMU {} native {}",
                STATE_TABLE[k].name,
                a[k],
                b[k]
            );
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The generated files and the table
// ---------------------------------------------------------------------------------------------

const UPDATE: &str = "run `cargo run --release -p fmu-build -- --update-model-description`";

#[test]
fn the_kept_model_description_is_the_generated_one() {
    let kept = std::fs::read_to_string(root().join(MODEL_DESCRIPTION_PATH)).unwrap_or_default();
    let generated = generate::<VehicleFmu>().unwrap().xml;
    assert!(
        kept == generated,
        "{MODEL_DESCRIPTION_PATH} is stale: {UPDATE}"
    );
}

#[test]
fn the_kept_variables_document_is_the_generated_one() {
    let kept = std::fs::read_to_string(root().join(VARIABLES_DOCUMENT_PATH)).unwrap_or_default();
    assert!(
        kept == variables_document().unwrap(),
        "{VARIABLES_DOCUMENT_PATH} is stale: {UPDATE}"
    );
}

#[test]
fn the_readme_shows_the_generated_table_of_inputs_and_outputs() {
    let readme = std::fs::read_to_string(root().join(README_PATH)).unwrap_or_default();
    let expected = with_interface_table(&readme);
    assert!(
        expected.as_deref() == Ok(readme.as_str()),
        "the interface table in {README_PATH} is stale: {UPDATE}"
    );
    let table = interface_table().unwrap();
    assert!(readme.contains(&table));
    for name in [
        "| vehicle.v | input |",
        "| wind.v | input |",
        "| wheelset[4].psi_dot | output |",
    ] {
        assert!(table.contains(name), "{name} missing from the README table");
    }
    assert!(!table.contains("| parameter |") && !table.contains("| local |"));
}

#[test]
fn every_state_is_a_variable_once_and_the_outputs_are_the_wheelset_coordinates() {
    let variables = table();
    for info in &STATE_TABLE {
        let rows: Vec<&Variable> = variables.iter().filter(|v| v.name == info.name).collect();
        assert_eq!(rows.len(), 1, "{}", info.name);
        assert_eq!(rows[0].unit.as_deref(), Some(info.unit), "{}", info.name);
    }
    let outputs: Vec<&str> = variables
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| v.name.as_ref())
        .collect();
    let mut expected = Vec::new();
    for wheelset in 1..=4 {
        for coordinate in ["y", "psi", "y_dot", "psi_dot", "sum_of_guiding_forces"] {
            expected.push(format!("wheelset[{wheelset}].{coordinate}"));
        }
    }
    for wheelset in 1..=4 {
        for side in ["left", "right"] {
            for component in ["force_x", "force_y", "force_z"] {
                expected.push(format!("track.wheelset[{wheelset}].{side}.{component}"));
            }
        }
    }
    assert_eq!(outputs, expected);
    let inputs: Vec<&str> = variables
        .iter()
        .filter(|v| v.causality == Causality::Input)
        .map(|v| v.name.as_ref())
        .collect();
    let mut expected_inputs = vec!["vehicle.v".to_string(), "wind.v".to_string()];
    for wheelset in 1..=4 {
        for side in ["left", "right"] {
            for quantity in ["y", "z", "y_dot", "z_dot"] {
                expected_inputs.push(format!("track.wheelset[{wheelset}].{side}.{quantity}"));
            }
        }
    }
    assert_eq!(inputs, expected_inputs);
    for wheelset in 1..=4 {
        for side in ["left", "right"] {
            for quantity in [
                "normal_force",
                "lateral_force",
                "vertical_force",
                "derailment_quotient",
                "unloading",
            ] {
                let name = format!("wheelset[{wheelset}].{side}.{quantity}");
                assert!(variables.iter().any(|v| v.name == name), "{name}");
            }
        }
    }
}

/// The numeric leaves of a serialised configuration section, as dotted names.
fn numeric_leaves(prefix: &str, value: &serde_json::Value, out: &mut Vec<(String, f64)>) {
    match value {
        serde_json::Value::Number(number) => {
            out.push((prefix.to_string(), number.as_f64().unwrap()));
        }
        serde_json::Value::Object(fields) => {
            for (name, field) in fields {
                numeric_leaves(&format!("{prefix}.{name}"), field, out);
            }
        }
        _ => {}
    }
}

#[test]
fn every_numeric_parameter_of_the_configuration_is_an_fmu_parameter_with_its_default() {
    let configuration = FmuParameters::default().configuration();
    let json = serde_json::to_value(&configuration).unwrap();
    let mut leaves = Vec::new();
    for section in [
        "vehicle",
        "contact",
        "profiles",
        "wheelset_geometry",
        "contact_table",
        "track",
        "disturbance",
    ] {
        numeric_leaves(section, &json[section], &mut leaves);
    }
    numeric_leaves("aero", &json["aero"]["parameters"], &mut leaves);
    numeric_leaves(
        "integrator",
        &serde_json::json!({ "step": 1e-3 }),
        &mut leaves,
    );
    let variables = table();
    let mut checked = 0;
    for (name, value) in leaves {
        // The table renames the unit suffix of the material constants; the rail profile
        // inclination is taken from the loaded profiles and replaced by the model builder.
        let name = name.replace("_modulus_pa", "_modulus");
        if name == "wheelset_geometry.rail_profile_inclination" {
            continue;
        }
        let row = variables
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("no FMU parameter for {name}"));
        assert_eq!(row.causality, Causality::Parameter, "{name}");
        assert_eq!(row.start, Some(StartValue::Real(value)), "{name}");
        assert!(row.unit.is_some(), "{name} has no unit");
        checked += 1;
    }
    assert!(checked > 60, "only {checked} parameters checked");
    assert!(checked < REAL_PARAMETERS.len());
}

// ---------------------------------------------------------------------------------------------
// Runs
// ---------------------------------------------------------------------------------------------

#[test]
fn a_run_through_the_c_interface_equals_the_simulation_advanced_directly_bit_for_bit() {
    let steps = 300;
    let h = 1e-3;
    let parameters = FmuParameters {
        start_from_quasi_static: false,
        ..FmuParameters::default()
    };
    let native = native_run(&parameters, h, steps);
    let through_fmi = fmu_run(
        |instance| instance.set_boolean("start_from_quasi_static", false),
        h,
        steps,
    );
    assert_bits_equal(&through_fmi, &native);
    let moved = (native[steps][index::WHEELSET_Y[0]] - native[0][index::WHEELSET_Y[0]]).abs();
    assert!(moved > 1e-6, "the scenario moves the wheelsets ({moved} m)");
}

#[test]
fn the_adaptive_integrator_and_a_step_that_is_no_multiple_of_the_rk4_step_agree_too() {
    let mut parameters = FmuParameters {
        start_from_quasi_static: false,
        ..FmuParameters::default()
    };
    parameters.integrator.method = IntegratorMethod::DormandPrince;
    let native = native_run(&parameters, 2.5e-3, 80);
    let through_fmi = fmu_run(
        |instance| {
            instance.set_boolean("start_from_quasi_static", false);
            instance.set_integer("integrator.method", 2);
        },
        2.5e-3,
        80,
    );
    assert_bits_equal(&through_fmi, &native);

    let mut parameters = FmuParameters {
        start_from_quasi_static: false,
        ..FmuParameters::default()
    };
    parameters.integrator.step = 0.4e-3;
    let native = native_run(&parameters, 1e-3, 60);
    let through_fmi = fmu_run(
        |instance| {
            instance.set_boolean("start_from_quasi_static", false);
            instance.set_real("integrator.step", 0.4e-3);
        },
        1e-3,
        60,
    );
    assert_bits_equal(&through_fmi, &native);
}

#[test]
fn the_quasi_static_start_is_an_equilibrium_displaced_outwards_above_the_balance_speed() {
    let instance = Fmu::new();
    instance.set_real("disturbance.wheelset_lateral_displacement", 0.0);
    let mut instance = instance.initialized();
    let start = instance.states();
    for i in 0..4 {
        assert_eq!(start[index::rate(index::WHEELSET_Y[i])], 0.0);
        assert!(
            start[index::WHEELSET_Y[i]] > 0.0,
            "250 km/h is above the balance speed of the paper's curve (about 175 km/h): \
             wheelset {} moves outwards (+y), got {} m",
            i + 1,
            start[index::WHEELSET_Y[i]]
        );
    }
    for _ in 0..200 {
        instance.step(1e-3, 250.0 / 3.6, 0.0);
    }
    let end = instance.states();
    for i in 0..4 {
        let drift = (end[index::WHEELSET_Y[i]] - start[index::WHEELSET_Y[i]]).abs();
        assert!(
            drift < 1e-6,
            "wheelset {} drifts {drift} m from the equilibrium in 0.2 s",
            i + 1
        );
    }
}

#[test]
fn the_wheel_loads_of_the_centred_vehicle_on_straight_track_carry_its_weight() {
    let instance = Fmu::new();
    instance.set_integer("track.kind", 1);
    instance.set_integer("aero.case", 1);
    instance.set_boolean("start_from_quasi_static", false);
    instance.set_real("disturbance.wheelset_lateral_displacement", 0.0);
    let instance = instance.initialized();
    let parameters = FmuParameters::default().vehicle;
    let weight = parameters.total_mass() * parameters.gravity;
    let mut total = 0.0;
    for wheelset in 1..=4 {
        for side in ["left", "right"] {
            let wheel = format!("wheelset[{wheelset}].{side}");
            let p = instance.real(&format!("{wheel}.vertical_force"));
            let q = instance.real(&format!("{wheel}.lateral_force"));
            let quotient = instance.real(&format!("{wheel}.derailment_quotient"));
            assert!((quotient - q / p).abs() <= 1e-12, "{wheel}: Q/P");
            assert!(
                instance.real(&format!("{wheel}.unloading")).abs() < 1e-6,
                "{wheel}: the centred wheel carries its static load"
            );
            total += p;
        }
    }
    assert!(
        (total - weight).abs() < 1e-6 * weight,
        "sum of P = {total} N, weight {weight} N"
    );
    assert_eq!(instance.real("aero.side_force"), 0.0);
}

#[test]
fn the_integrator_is_tunable_between_steps_and_every_other_parameter_is_fixed() {
    for variable in table()
        .iter()
        .filter(|v| v.causality == Causality::Parameter)
    {
        let expected = if variable.name.starts_with("integrator.") {
            Variability::Tunable
        } else {
            Variability::Fixed
        };
        assert_eq!(variable.variability, expected, "{}", variable.name);
    }

    let (h, steps) = (1e-3, 60);
    let (speed, wind) = (300.0 / 3.6, 5.0);
    let inputs = Inputs {
        speed,
        speed_rate: 0.0,
        crosswind: wind,
        rails: Default::default(),
    };
    let parameters = FmuParameters {
        start_from_quasi_static: false,
        ..FmuParameters::default()
    };
    let mut fine = parameters.clone();
    fine.integrator.step = 0.25e-3;
    let configuration = parameters.configuration();
    let model = Arc::new(configuration.build_model(&resources()).unwrap());
    let mut state = [0.0; STATE_COUNT];
    configuration.disturbance.apply(&mut state);
    let mut native = Simulation::new(
        Arc::clone(&model),
        configuration.integrator,
        state,
        0.0,
        inputs,
    )
    .unwrap();
    let mut time = 0.0;
    let advance = |simulation: &mut Simulation, time: &mut f64| {
        simulation.advance_to(*time + h, |_, _| {}).unwrap();
        *time += h;
    };
    for _ in 0..steps {
        advance(&mut native, &mut time);
    }
    let mut unchanged = native.clone();
    let mut retuned = Simulation::new(
        Arc::clone(&model),
        fine.configuration().integrator,
        *native.state(),
        native.time(),
        inputs,
    )
    .unwrap();
    retuned.restore(
        *native.state(),
        native.time(),
        native.controller(),
        native.normal_force_start(),
    );
    let mut unchanged_time = time;
    for _ in 0..steps {
        advance(&mut retuned, &mut time);
        advance(&mut unchanged, &mut unchanged_time);
    }

    let instance = Fmu::new();
    instance.set_boolean("start_from_quasi_static", false);
    instance.set_real("vehicle.v", speed);
    instance.set_real("wind.v", wind);
    let mut instance = instance.initialized();
    for _ in 0..steps {
        instance.step(h, speed, wind);
    }
    assert_eq!(
        instance.set_reals(&["vehicle.wheelset.mass"], &[1500.0]),
        Fmi2Status::Error
    );
    assert!(
        instance
            .last_message()
            .contains("cannot be set in state stepComplete"),
        "{}",
        instance.last_message()
    );
    instance.set_real("integrator.step", 0.25e-3);
    assert_eq!(
        instance.set_reals(&["integrator.step"], &[0.0]),
        Fmi2Status::Error,
        "a zero RK4 step is refused by the declared range of integrator.step"
    );
    assert!(
        instance.last_message().contains("outside the range"),
        "{}",
        instance.last_message()
    );
    assert_eq!(instance.real("integrator.step"), 0.25e-3);
    for _ in 0..steps {
        instance.step(h, speed, wind);
    }
    assert_bits_equal(&[instance.states()], &[*retuned.state()]);
    assert_ne!(
        retuned.state(),
        unchanged.state(),
        "the finer step changed the result, so it was applied"
    );
}

#[test]
fn a_wheelset_leaving_the_contact_table_discards_the_step_and_ends_the_run() {
    let instance = Fmu::new();
    instance.set_integer("track.kind", 1);
    instance.set_boolean("start_from_quasi_static", false);
    instance.set_real("contact_table.half_width", 2e-3);
    instance.set_real("disturbance.wheelset_lateral_displacement", 1.5e-3);
    instance.set_real("disturbance.wheelset_lateral_velocity", 0.5);
    let instance = instance.initialized();
    // SAFETY: a live component; no category array (all categories).
    let logging =
        unsafe { fmu::fmi2SetDebugLogging(instance.component, FMI2_TRUE, 0, ptr::null()) };
    assert_eq!(logging, Fmi2Status::Ok);
    let status = instance.step_status(0.0, 0.05);
    assert_eq!(status, Fmi2Status::Discard, "{}", instance.last_message());
    assert!(
        instance.last_message().contains("left the contact table"),
        "{}",
        instance.last_message()
    );
    let mut reached = f64::NAN;
    let mut terminated: Fmi2Boolean = FMI2_FALSE;
    // SAFETY: a live component, one value each.
    unsafe {
        assert_eq!(
            fmu::fmi2GetRealStatus(instance.component, FMI2_LAST_SUCCESSFUL_TIME, &mut reached),
            Fmi2Status::Ok
        );
        assert_eq!(
            fmu::fmi2GetBooleanStatus(instance.component, FMI2_TERMINATED, &mut terminated),
            Fmi2Status::Ok
        );
    }
    assert!((0.0..0.05).contains(&reached), "reached {reached}");
    assert_eq!(terminated, FMI2_TRUE);
    let state = instance.states();
    assert!(state.iter().all(|value| value.is_finite()));
    assert!(state[index::WHEELSET_Y[0]].abs() <= 2e-3 + 1e-9);
    assert_eq!(instance.step_status(reached, 1e-3), Fmi2Status::Error);
}

// ---------------------------------------------------------------------------------------------
// FMU states
// ---------------------------------------------------------------------------------------------

#[test]
fn restored_and_deserialised_states_continue_bit_for_bit_even_in_another_instance() {
    let h = 1e-3;
    let original = Fmu::new();
    original.set_boolean("start_from_quasi_static", false);
    original.set_real("contact.friction_coefficient", 0.25);
    let mut original = original.initialized();
    for _ in 0..100 {
        original.step(h, 280.0 / 3.6, 3.0);
    }
    let saved = original.get_state();
    let bytes = original.serialize(saved);
    let saved_time = original.time;
    let mut continuation = Vec::new();
    for _ in 0..100 {
        original.step(h, 290.0 / 3.6, -2.0);
        continuation.push(original.states());
    }

    assert_eq!(original.set_state(saved), Fmi2Status::Ok);
    original.time = saved_time;
    for expected in &continuation {
        original.step(h, 290.0 / 3.6, -2.0);
        assert_bits_equal(&[original.states()], &[*expected]);
    }
    original.free_state(saved);

    let other = Fmu::new();
    other.set_boolean("start_from_quasi_static", false);
    let mut other = other.initialized();
    let (status, restored) = other.deserialize(&bytes);
    assert_eq!(status, Fmi2Status::Ok, "{}", other.last_message());
    assert_eq!(other.set_state(restored), Fmi2Status::Ok);
    other.free_state(restored);
    assert_eq!(other.real("contact.friction_coefficient"), 0.25);
    other.time = saved_time;
    for expected in &continuation {
        other.step(h, 290.0 / 3.6, -2.0);
        assert_bits_equal(&[other.states()], &[*expected]);
    }
}

#[test]
fn damaged_serialised_states_are_refused_and_the_instance_goes_on_unchanged() {
    let instance = Fmu::new();
    instance.set_boolean("start_from_quasi_static", false);
    let mut instance = instance.initialized();
    instance.step(1e-3, 70.0, 0.0);
    let state = instance.get_state();
    let bytes = instance.serialize(state);
    instance.free_state(state);
    let before = instance.states();
    let mut corrupted = bytes.clone();
    let last = corrupted.len() - 1;
    corrupted[last] ^= 0x40;
    for damaged in [&bytes[..bytes.len() - 8], &corrupted[..], &[0u8; 16][..]] {
        let (status, restored) = instance.deserialize(damaged);
        assert_eq!(status, Fmi2Status::Error);
        assert!(restored.is_null());
    }
    assert_bits_equal(&[instance.states()], &[before]);
    instance.step(1e-3, 70.0, 0.0);
}

// ---------------------------------------------------------------------------------------------
// Misuse
// ---------------------------------------------------------------------------------------------

#[test]
fn nan_and_out_of_range_inputs_are_refused_and_nothing_changes() {
    let instance = Fmu::new();
    instance.set_boolean("start_from_quasi_static", false);
    let mut instance = instance.initialized();
    for bad in [f64::NAN, f64::INFINITY, 0.0, -10.0, 1e3] {
        assert_eq!(
            instance.set_reals(&["vehicle.v"], &[bad]),
            Fmi2Status::Error,
            "vehicle.v = {bad}"
        );
        assert_eq!(instance.real("vehicle.v"), 250.0 / 3.6);
    }
    assert_eq!(
        instance.set_reals(&["wind.v", "vehicle.v"], &[5.0, f64::NAN]),
        Fmi2Status::Error
    );
    assert_eq!(instance.real("wind.v"), 0.0, "nothing of the call was set");
    instance.step(1e-3, 70.0, 1.0);
    assert!(instance.states().iter().all(|value| value.is_finite()));
}

#[test]
fn calls_out_of_order_bad_references_and_bad_steps_are_errors_and_the_instance_stays_usable() {
    let instance = Fmu::new();
    assert_eq!(instance.step_status(0.0, 1e-3), Fmi2Status::Error);
    instance.set_boolean("start_from_quasi_static", false);
    let mut instance = instance.initialized();
    let (status, _) = instance.get_reals(&[0]);
    assert_eq!(status, Fmi2Status::Error);
    let (status, _) = instance.get_reals(&[u32::MAX]);
    assert_eq!(status, Fmi2Status::Error);
    assert_eq!(
        instance.set_reals(&["wheelset[1].y"], &[0.0]),
        Fmi2Status::Error,
        "an output cannot be set"
    );
    assert_eq!(
        instance.set_reals(&["vehicle.wheelset.mass"], &[1000.0]),
        Fmi2Status::Error,
        "a fixed parameter cannot be set after initialization"
    );
    assert_eq!(instance.step_status(0.0, 0.0), Fmi2Status::Error);
    assert_eq!(instance.step_status(0.0, -1e-3), Fmi2Status::Error);
    assert_eq!(instance.step_status(0.5, 1e-3), Fmi2Status::Error);
    let mut text: Fmi2String = ptr::null();
    let reference = vr("wheelset[1].y");
    // SAFETY: a live component; NULL arrays with a length are refused by the FMU.
    unsafe {
        assert_eq!(
            fmu::fmi2GetString(instance.component, &reference, 1, &mut text),
            Fmi2Status::Error
        );
        assert_eq!(
            fmu::fmi2GetReal(instance.component, ptr::null(), 1, ptr::null_mut()),
            Fmi2Status::Error
        );
        assert_eq!(
            fmu::fmi2DoStep(ptr::null_mut(), 0.0, 1e-3, FMI2_FALSE),
            Fmi2Status::Error
        );
    }
    instance.step(1e-3, 70.0, 0.0);
    assert!(instance.real("wheelset[1].y").is_finite());
}

#[test]
fn instantiation_needs_the_right_guid_and_the_resources_with_the_profiles() {
    let guid = generate::<VehicleFmu>().unwrap().guid;
    let (component, log) = instantiate(None, &guid);
    assert!(component.is_null());
    assert!(log.records()[0].message.contains("fmuResourceLocation"));

    let missing = resources().join("no such directory");
    let (component, log) = instantiate(Some(&file_uri(&missing)), &guid);
    assert!(component.is_null());
    assert!(log.records()[0].message.contains("does not exist"));

    let empty = std::env::temp_dir().join(format!("railhunt fmu empty {}", std::process::id()));
    std::fs::create_dir_all(&empty).unwrap();
    let (component, log) = instantiate(Some(&file_uri(&empty)), &guid);
    let _ = std::fs::remove_dir_all(&empty);
    assert!(component.is_null());
    assert!(log.records()[0]
        .message
        .contains("profiles/lma_analytic_sections.txt"));

    let wrong = "{00000000-0000-8000-8000-000000000000}";
    let (component, log) = instantiate(Some(&file_uri(&resources())), wrong);
    assert!(component.is_null());
    assert!(log.records()[0].message.contains(&guid));
}

#[test]
fn a_profile_that_does_not_exist_fails_the_initialization_with_its_name() {
    let mut instance = Fmu::new();
    instance.set_string("profiles.wheel_left", "profiles/missing wheel.prw");
    assert_eq!(instance.initialize(), Fmi2Status::Error);
    assert!(
        instance.last_message().contains("missing wheel.prw"),
        "{}",
        instance.last_message()
    );
}

#[test]
fn two_instances_in_one_process_are_independent() {
    let h = 1e-3;
    let run_alone = |speed: f64| {
        let instance = Fmu::new();
        instance.set_boolean("start_from_quasi_static", false);
        instance.set_real("vehicle.v", speed);
        let mut instance = instance.initialized();
        (0..50)
            .map(|_| {
                instance.step(h, speed, 0.0);
                instance.states()
            })
            .collect::<Vec<_>>()
    };
    let (slow_alone, fast_alone) = (run_alone(50.0), run_alone(80.0));
    let slow = Fmu::new();
    slow.set_boolean("start_from_quasi_static", false);
    slow.set_real("vehicle.v", 50.0);
    let fast = Fmu::new();
    fast.set_boolean("start_from_quasi_static", false);
    fast.set_real("vehicle.v", 80.0);
    let (mut slow, mut fast) = (slow.initialized(), fast.initialized());
    for k in 0..50 {
        slow.step(h, 50.0, 0.0);
        fast.step(h, 80.0, 0.0);
        assert_bits_equal(&[slow.states()], &[slow_alone[k]]);
        assert_bits_equal(&[fast.states()], &[fast_alone[k]]);
    }
}

// ---------------------------------------------------------------------------------------------
// Hostile input (issue 13): bounded work, honest diagnoses, validated states
// ---------------------------------------------------------------------------------------------

#[test]
fn a_contact_table_too_fine_or_too_wide_is_refused_within_its_declared_range_or_by_its_sample_limit(
) {
    let instance = Fmu::new();
    for (name, value) in [
        ("contact_table.step", 1e-12),
        ("contact_table.half_width", 1e6),
    ] {
        assert_eq!(instance.set_reals(&[name], &[value]), Fmi2Status::Error);
        assert!(
            instance.last_message().contains("outside the range"),
            "{name}: {}",
            instance.last_message()
        );
    }
    // Each value within its range, together more samples than the limit.
    instance.set_real("contact_table.step", 1e-6);
    instance.set_real("contact_table.half_width", 0.05);
    let mut instance = instance;
    assert_eq!(instance.initialize(), Fmi2Status::Error);
    let message = instance.last_message();
    assert!(
        message.contains("50000 samples") && message.contains("limit is 20000"),
        "{message}"
    );
}

#[test]
fn a_communication_step_needing_more_internal_steps_than_the_limit_is_refused() {
    for h in [1e300, 2000.0] {
        let instance = Fmu::new();
        instance.set_boolean("start_from_quasi_static", false);
        let instance = instance.initialized();
        assert_eq!(instance.step_status(0.0, h), Fmi2Status::Error);
        let message = instance.last_message();
        assert!(
            message.contains("integrator steps") && message.contains("limit per advance"),
            "{message}"
        );
    }
}

#[test]
fn a_tiny_integrator_step_or_absurd_tolerances_are_refused_naming_them() {
    let instance = Fmu::new();
    assert_eq!(
        instance.set_reals(&["integrator.step"], &[1e-12]),
        Fmi2Status::Error
    );
    assert!(
        instance.last_message().contains("integrator.step"),
        "{}",
        instance.last_message()
    );
    for (name, value) in [
        ("integrator.relative_tolerance", 1e-300),
        ("integrator.absolute_tolerance", 1e300),
        ("integrator.min_step", 1e-300),
    ] {
        assert_eq!(instance.set_reals(&[name], &[value]), Fmi2Status::Error);
        assert!(
            instance.last_message().contains(name),
            "{}",
            instance.last_message()
        );
    }
}

#[test]
fn an_unstable_rk4_step_is_discarded_as_numerical_instability_with_a_stable_step() {
    let instance = Fmu::new();
    instance.set_boolean("start_from_quasi_static", false);
    instance.set_real("integrator.step", 0.05);
    let instance = instance.initialized();
    assert_eq!(instance.step_status(0.0, 5.0), Fmi2Status::Discard);
    let message = instance.last_message();
    assert!(
        message.contains("numerically unstable")
            && message.contains("would be stable")
            && !message.contains("contact table"),
        "{message}"
    );
}

/// The offset of the only occurrence of `value`'s bytes in `bytes`.
fn unique_offset(bytes: &[u8], value: f64) -> usize {
    let pattern = value.to_bits().to_le_bytes();
    let found: Vec<usize> = bytes
        .windows(8)
        .enumerate()
        .filter(|(_, window)| *window == pattern)
        .map(|(offset, _)| offset)
        .collect();
    assert_eq!(found.len(), 1, "{value} occurs at {found:?}");
    found[0]
}

#[test]
fn a_crafted_state_with_a_nan_speed_and_a_valid_checksum_is_refused() {
    let speed = 77.123_456_789_012_3;
    let instance = Fmu::new();
    instance.set_boolean("start_from_quasi_static", false);
    let mut instance = instance.initialized();
    instance.step(1e-3, speed, 0.0);
    let state = instance.get_state();
    let mut bytes = instance.serialize(state);
    instance.free_state(state);
    // The header is 32 bytes (magic, version, GUID hash, length, CRC-32 at 28), then the payload.
    let offset = unique_offset(&bytes[32..], speed) + 32;
    for (value, what) in [(f64::NAN, "not finite"), (1e9, "outside the range")] {
        bytes[offset..offset + 8].copy_from_slice(&value.to_bits().to_le_bytes());
        let checksum = crc32fast::hash(&bytes[32..]);
        bytes[28..32].copy_from_slice(&checksum.to_le_bytes());
        let (status, restored) = instance.deserialize(&bytes);
        assert_eq!(status, Fmi2Status::Error, "{value}");
        assert!(restored.is_null());
        let message = instance.last_message();
        assert!(
            message.contains("vehicle.v") && message.contains(what),
            "{message}"
        );
    }
    let before = instance.states();
    instance.step(1e-3, speed, 0.0);
    assert!(instance.states().iter().all(|v| v.is_finite()));
    assert_ne!(instance.states(), before, "the instance went on");
}

/// The serialised state ends with where the normal-force iterations start (N^{1/3} of each
/// wheel's load, about 38 for the static 55 kN); a NaN there, under a valid checksum, is
/// refused with what is wrong.
#[test]
fn a_crafted_state_with_a_nan_normal_force_start_is_refused() {
    let instance = Fmu::new();
    instance.set_boolean("start_from_quasi_static", false);
    let mut instance = instance.initialized();
    instance.step(1e-3, 70.0, 0.0);
    let state = instance.get_state();
    let mut bytes = instance.serialize(state);
    instance.free_state(state);
    let offset = bytes.len() - 8;
    let last = f64::from_le_bytes(bytes[offset..].try_into().unwrap());
    assert!((30.0..45.0).contains(&last), "the state ends with {last}");
    bytes[offset..].copy_from_slice(&f64::NAN.to_bits().to_le_bytes());
    let checksum = crc32fast::hash(&bytes[32..]);
    bytes[28..32].copy_from_slice(&checksum.to_le_bytes());
    let (status, restored) = instance.deserialize(&bytes);
    assert_eq!(status, Fmi2Status::Error);
    assert!(restored.is_null());
    let message = instance.last_message();
    assert!(
        message.contains("normal-force iterations") && message.contains("must be finite"),
        "{message}"
    );
    instance.step(1e-3, 70.0, 0.0);
    assert!(instance.states().iter().all(|v| v.is_finite()));
}

#[test]
fn a_file_that_is_not_a_profile_is_named_with_its_line_and_fault_but_not_quoted() {
    let dir = std::env::temp_dir().join(format!("railhunt-fmu-secret-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("secret.prw");
    std::fs::write(
        &path,
        "header.begin\n  version = 1\n  type = 1\nheader.end\nspline.begin\n  point.begin\n    0.0 CONFIDENTIAL-TOKEN-4711\n",
    )
    .unwrap();
    let mut instance = Fmu::new();
    instance.set_string("profiles.wheel_left", path.to_str().unwrap());
    assert_eq!(instance.initialize(), Fmi2Status::Error);
    let message = instance.last_message();
    std::fs::remove_dir_all(&dir).unwrap();
    assert!(
        message.contains("secret.prw:7") && !message.contains("CONFIDENTIAL"),
        "{message}"
    );
}

/// The names of the track inputs of every wheel, in the order of `rails`'s rows.
fn rail_inputs(quantity: &str) -> Vec<String> {
    let mut names = Vec::new();
    for wheelset in 1..=4 {
        for side in ["left", "right"] {
            names.push(format!("track.wheelset[{wheelset}].{side}.{quantity}"));
        }
    }
    names
}

#[test]
fn rails_moved_by_the_inputs_give_the_run_of_the_same_irregularity_in_the_model() {
    // Every rail 2 mm to the left: through the FMU's inputs, and natively as a constant
    // alignment of the model's own irregularity. One mechanism: the runs agree to round-off
    // (the spline of the constant alignment has slopes of rounding size, the inputs none).
    let shift = 2e-3;
    let (h, steps) = (1e-3, 400);
    let instance = Fmu::new();
    instance.set_integer("track.kind", 1);
    for name in rail_inputs("y") {
        instance.set_real(&name, shift);
    }
    instance.set_real("vehicle.v", 250.0 / 3.6);
    let mut instance = instance.initialized();
    let mut through_inputs = vec![instance.states()];
    for _ in 0..steps {
        let status = instance.step_status(instance.time, h);
        assert_eq!(status, Fmi2Status::Ok, "{}", instance.last_message());
        instance.time += h;
        through_inputs.push(instance.states());
    }

    let mut parameters = FmuParameters::default();
    parameters.track.kind = railhunt::fmu::parameters::TrackKind::Straight;
    let configuration = parameters.configuration();
    let distances: Vec<f64> = (0..=220).map(|k| -50.0 + k as f64 * 2.5).collect();
    let alignment = vec![shift; distances.len()];
    let zeros = vec![0.0; distances.len()];
    let irregularity = railhunt::irregularity::Irregularity::from_samples(
        &distances,
        [alignment, zeros.clone(), zeros.clone(), zeros],
    )
    .unwrap();
    let track =
        railhunt::irregularity::along_track::TrackIrregularity::new(irregularity, 0.0).unwrap();
    let model = Arc::new(
        configuration
            .build_model(&resources())
            .unwrap()
            .with_irregularity(track),
    );
    let inputs = Inputs::steady(250.0 / 3.6, 0.0);
    let mut state = quasi_static_state(&model, &inputs, 0.0, &[0.0; STATE_COUNT]).unwrap();
    configuration.disturbance.apply(&mut state);
    let mut simulation =
        Simulation::new(model, configuration.integrator, state, 0.0, inputs).unwrap();
    let mut native = vec![*simulation.state()];
    for k in 1..=steps {
        simulation.advance_to(k as f64 * h, |_, _| {}).unwrap();
        native.push(*simulation.state());
    }
    let mut largest: f64 = 0.0;
    for (a, b) in through_inputs.iter().zip(&native) {
        for k in 0..STATE_COUNT {
            largest = largest.max((a[k] - b[k]).abs());
        }
    }
    assert!(largest < 1e-12, "the two mechanisms differ by {largest:e}");
    // The wheelsets sit on the shifted rails (quasi-static start, 1 mm disturbance).
    let y = through_inputs[0][index::WHEELSET_Y[0]];
    assert!((y - shift - 1e-3).abs() < 1e-4, "wheelset 1 at {y} m");
}

#[test]
fn the_forces_on_the_rails_carry_the_weight_and_balance_the_guiding_forces() {
    let instance = Fmu::new();
    instance.set_integer("track.kind", 1);
    instance.set_integer("aero.case", 1);
    instance.set_real("disturbance.wheelset_lateral_displacement", 3e-3);
    let mut instance = instance.initialized();
    for _ in 0..50 {
        instance.step(1e-3, 250.0 / 3.6, 0.0);
    }
    let parameters = FmuParameters::default().vehicle;
    let weight = parameters.total_mass() * parameters.gravity;
    let mut vertical = 0.0;
    let mut lateral_dynamic: f64 = 0.0;
    for wheelset in 1..=4 {
        let mut lateral = 0.0;
        for side in ["left", "right"] {
            let force = |c: &str| instance.real(&format!("track.wheelset[{wheelset}].{side}.{c}"));
            vertical += force("force_z");
            lateral += force("force_y");
            // The lateral force on the rail is the opposite of Q's outward sign on the right.
            let q = instance.real(&format!("wheelset[{wheelset}].{side}.lateral_force"));
            let sign = if side == "left" { 1.0 } else { -1.0 };
            assert!((force("force_y") - sign * q).abs() < 1e-9 * q.abs().max(1.0));
        }
        let sum = instance.real(&format!("wheelset[{wheelset}].sum_of_guiding_forces"));
        assert!(
            (sum - lateral).abs() < 1e-9 * sum.abs().max(1.0),
            "{sum} against {lateral}"
        );
        lateral_dynamic = lateral_dynamic.max(sum.abs());
    }
    // The wheels press on the rails with the vehicle's weight (the disturbance's vertical
    // accelerations are small: within 1 %).
    assert!(
        (vertical + weight).abs() < 0.01 * weight,
        "the rails carry {vertical} N of a {weight} N vehicle"
    );
    assert!(
        lateral_dynamic > 100.0,
        "the disturbed wheelsets guide: {lateral_dynamic} N"
    );
}

#[test]
fn a_track_input_out_of_range_is_an_error_that_names_it() {
    let instance = Fmu::new();
    let status = instance.set_reals(&["track.wheelset[2].right.y"], &[f64::NAN]);
    assert_eq!(status, Fmi2Status::Error);
    let message = instance.last_message();
    assert!(
        message.contains("track.wheelset[2].right.y") && message.contains("not finite"),
        "{message}"
    );
    let status = instance.set_reals(&["track.wheelset[1].left.z_dot"], &[9.0]);
    assert_eq!(status, Fmi2Status::Error);
    let message = instance.last_message();
    assert!(
        message.contains("track.wheelset[1].left.z_dot") && message.contains('5'),
        "{message}"
    );
    // The instance is still usable and nothing was set.
    instance.set_real("track.wheelset[1].left.z_dot", 0.1);
    let instance = instance.initialized();
    assert_eq!(instance.real("track.wheelset[1].left.z_dot"), 0.1);
    assert_eq!(instance.real("track.wheelset[2].right.y"), 0.0);
}

impl Fmu {
    fn set_derivative(&self, name: &str, value: f64) -> Fmi2Status {
        let reference = vr(name);
        // SAFETY: one element each.
        unsafe { fmu::fmi2SetRealInputDerivatives(self.component, &reference, 1, &1, &value) }
    }
}

/// The speed ramp of the interpolation tests: 250 km/h rising at 2 m/s², on straight track
/// (where dV/dt itself enters no equation, so that held inputs converge to the ramp), the
/// initial disturbance decaying at the changing speed.
const RAMP_START: f64 = 250.0 / 3.6;
const RAMP_RATE: f64 = 2.0;

/// The FMU over 1 s of the ramp in steps of `h`: the speed set at every communication point,
/// with its derivative if `with_derivative`. The states at every 20 ms.
fn fmu_ramp(h: f64, with_derivative: bool) -> Vec<State> {
    let instance = Fmu::new();
    instance.set_integer("track.kind", 1);
    instance.set_real("vehicle.v", RAMP_START);
    let mut instance = instance.initialized();
    let steps = (1.0 / h).round() as usize;
    let every = (0.02 / h).round() as usize;
    let mut states = vec![instance.states()];
    for k in 0..steps {
        let time = k as f64 * h;
        instance.set_real("vehicle.v", RAMP_START + RAMP_RATE * time);
        if with_derivative {
            assert_eq!(
                instance.set_derivative("vehicle.v", RAMP_RATE),
                Fmi2Status::Ok,
                "{}",
                instance.last_message()
            );
        }
        let status = instance.step_status(time, h);
        assert_eq!(status, Fmi2Status::Ok, "{}", instance.last_message());
        instance.time = time + h;
        if (k + 1) % every == 0 {
            states.push(instance.states());
        }
    }
    states
}

/// The same ramp natively: one advance with the speed moving at its rate.
fn native_ramp() -> Vec<State> {
    let mut parameters = FmuParameters::default();
    parameters.track.kind = railhunt::fmu::parameters::TrackKind::Straight;
    let configuration = parameters.configuration();
    let model = Arc::new(configuration.build_model(&resources()).unwrap());
    let inputs = Inputs::steady(RAMP_START, 0.0);
    let mut state = quasi_static_state(&model, &inputs, 0.0, &[0.0; STATE_COUNT]).unwrap();
    configuration.disturbance.apply(&mut state);
    let ramp = Inputs {
        speed_rate: RAMP_RATE,
        ..inputs
    };
    let mut simulation =
        Simulation::new(model, configuration.integrator, state, 0.0, ramp).unwrap();
    simulation.set_input_rates(railhunt::vehicle::model::InputRates {
        speed: RAMP_RATE,
        ..Default::default()
    });
    let mut states = vec![state];
    let mut next = 0.02;
    simulation
        .advance_to(1.0, |t, x| {
            if (t - next).abs() < 1e-9 {
                states.push(*x);
                next += 0.02;
            }
        })
        .unwrap();
    states
}

fn largest_difference(a: &[State], b: &[State]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .flat_map(|(x, y)| x.iter().zip(y).map(|(p, q)| (p - q).abs()))
        .fold(0.0, f64::max)
}

#[test]
fn a_speed_ramp_with_its_derivative_is_the_native_ramp_and_held_inputs_converge_to_it() {
    let native = native_ramp();
    // The distance state grows to 70 m: compare the lateral states, where the ramp acts.
    let lateral = |states: &[State]| -> Vec<State> {
        states
            .iter()
            .map(|x| {
                let mut y = *x;
                y[index::DISTANCE] /= 1e6;
                y
            })
            .collect()
    };
    let native = lateral(&native);
    let interpolated = lateral(&fmu_ramp(0.01, true));
    let difference = largest_difference(&interpolated, &native);
    assert!(
        difference < 1e-9,
        "interpolated ramp against native: {difference:e}"
    );
    let errors: Vec<f64> = [0.02, 0.01, 0.005]
        .iter()
        .map(|&h| largest_difference(&lateral(&fmu_ramp(h, false)), &native))
        .collect();
    // A staircase of the speed is first order in the step: halving it halves the error.
    assert!(errors[0] > 1e3 * difference.max(1e-15), "{errors:?}");
    for pair in errors.windows(2) {
        let ratio = pair[0] / pair[1];
        assert!(
            (1.6..2.5).contains(&ratio),
            "errors {errors:?}: ratio {ratio}"
        );
    }
}

#[test]
fn input_derivatives_are_refused_for_what_is_not_a_continuous_input_or_of_order_two() {
    let instance = Fmu::new();
    assert_eq!(
        instance.set_derivative("wheelset[1].y", 1.0),
        Fmi2Status::Error
    );
    assert!(instance
        .last_message()
        .contains("only continuous Real inputs"));
    let reference = vr("vehicle.v");
    // SAFETY: one element each.
    let status =
        unsafe { fmu::fmi2SetRealInputDerivatives(instance.component, &reference, 1, &2, &1.0) };
    assert_eq!(status, Fmi2Status::Error);
    assert!(instance.last_message().contains("first order"));
    assert_eq!(
        instance.set_derivative("vehicle.v", f64::NAN),
        Fmi2Status::Error
    );
    assert_eq!(
        instance.set_derivative("track.wheelset[3].left.y", 0.2),
        Fmi2Status::Ok
    );
}

#[test]
fn the_irregularity_seed_is_an_integer_parameter_that_refuses_values_outside_its_range() {
    let fmu = Fmu::new();
    fmu.set_integer("irregularity.seed", 7);
    let reference = vr("irregularity.seed");
    // SAFETY: one element.
    let status = unsafe { fmu::fmi2SetInteger(fmu.component, &reference, 1, &-1) };
    assert_eq!(status, Fmi2Status::Error);
    let message = fmu.last_message();
    assert!(
        message.contains("irregularity.seed") && message.contains("-1") && message.contains("0"),
        "{message}"
    );
}

#[test]
fn a_missing_irregularity_file_fails_the_initialization_by_name_and_a_reset_recovers() {
    let mut fmu = Fmu::new();
    fmu.set_string("irregularity.file", "no-such-track.csv");
    assert_eq!(fmu.initialize(), Fmi2Status::Error);
    let message = fmu.last_message();
    assert!(message.contains("no-such-track.csv"), "{message}");
    // SAFETY: a live component.
    assert_eq!(unsafe { fmu::fmi2Reset(fmu.component) }, Fmi2Status::Ok);
    fmu.set_string("irregularity.file", "");
    assert_eq!(fmu.initialize(), Fmi2Status::Ok, "{}", fmu.last_message());
    fmu.step(1e-3, 300.0 / 3.6, 0.0);
    assert!(fmu.real(STATE_TABLE[0].name).is_finite());
}
