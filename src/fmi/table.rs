//! The checked variable table: validation of a model's [`Variable`]s against the rules of
//! FMI 2.0.4 §2.2.7 (allowed causality/variability/initial combinations, when `start` is
//! required or forbidden), the units and enumeration types they use, structured names
//! (§2.2.9) and the `<ModelStructure>` dependencies (§2.2.8); then fast lookup by value
//! reference for the run time.

use std::collections::{HashMap, HashSet};

use super::logging::GENERIC_LOG_CATEGORIES;
use super::model::{
    Causality, CoSimModel, Dependencies, EnumerationType, Initial, StartValue, UnitDefinition,
    Variability, Variable, VariableType,
};
use super::structure::scattered_prefixes;

/// A validated variable table with lookup by value reference.
#[derive(Clone, Debug)]
pub struct VariableTable {
    variables: Vec<Variable>,
    by_value_reference: Vec<(u32, usize)>,
    enumeration_values: HashMap<String, Vec<i32>>,
}

impl VariableTable {
    /// Checks a table together with the units and enumeration types it refers to. The error
    /// lists every problem found, each naming the variable and the rule.
    pub fn new(
        variables: Vec<Variable>,
        units: &[UnitDefinition],
        enumerations: &[EnumerationType],
    ) -> Result<Self, String> {
        let mut problems = Vec::new();
        check_units(units, &mut problems);
        check_enumerations(enumerations, &mut problems);
        let mut names = HashSet::new();
        let mut value_references = HashMap::new();
        let mut independents = 0;
        for variable in &variables {
            let label = format!(
                "variable '{}' (vr {})",
                variable.name, variable.value_reference
            );
            if !names.insert(variable.name.as_ref()) {
                problems.push(format!("{label}: the name is used twice"));
            }
            if let Some(other) =
                value_references.insert(variable.value_reference, variable.name.as_ref())
            {
                problems.push(format!(
                    "{label}: the value reference is also used by '{other}' (aliases are not supported)"
                ));
            }
            if variable.causality == Causality::Independent {
                independents += 1;
            }
            check_variable(variable, &label, units, enumerations, &mut problems);
        }
        if independents > 1 {
            problems.push(format!(
                "{independents} variables have causality independent; at most one is allowed"
            ));
        }
        check_dependencies(&variables, &mut problems);
        for prefix in scattered_prefixes(variables.iter().map(|variable| variable.name.as_ref())) {
            problems.push(format!(
                "the variables named '{prefix}…' are not one consecutive run (FMI 2.0.4 §2.2.9); \
                 order the table with fmi::structure::grouped_by_structure"
            ));
        }
        if !problems.is_empty() {
            return Err(format!(
                "the variable table has {} problem(s): {}",
                problems.len(),
                problems.join("; ")
            ));
        }
        let mut by_value_reference: Vec<(u32, usize)> = variables
            .iter()
            .enumerate()
            .map(|(index, variable)| (variable.value_reference, index))
            .collect();
        by_value_reference.sort_unstable();
        let enumeration_values = enumerations
            .iter()
            .map(|enumeration| {
                (
                    enumeration.name.to_string(),
                    enumeration.items.iter().map(|item| item.value).collect(),
                )
            })
            .collect();
        Ok(Self {
            variables,
            by_value_reference,
            enumeration_values,
        })
    }

    /// The table of model `M`, checked, including its identity and log categories.
    pub fn for_model<M: CoSimModel>() -> Result<Self, String> {
        let mut problems = Vec::new();
        if !is_c_identifier(M::MODEL_IDENTIFIER) {
            problems.push(format!(
                "modelIdentifier '{}' is not a C identifier (letters, digits, '_', not starting with a digit)",
                M::MODEL_IDENTIFIER
            ));
        }
        if M::MODEL_NAME.trim().is_empty() {
            problems.push("modelName is empty".to_string());
        }
        let mut categories = HashSet::new();
        for category in GENERIC_LOG_CATEGORIES.iter().chain(M::log_categories()) {
            if !categories.insert(category.name) {
                problems.push(format!(
                    "log category '{}' is declared twice",
                    category.name
                ));
            }
            if category.name.is_empty() || !category.name.chars().all(|c| c.is_ascii_graphic()) {
                problems.push(format!(
                    "log category '{}' must be non-empty printable ASCII",
                    category.name
                ));
            }
        }
        let experiment = M::default_experiment();
        let times = [
            experiment.start_time,
            experiment.stop_time,
            experiment.tolerance,
            experiment.step_size,
        ];
        if times.iter().flatten().any(|value| !value.is_finite()) {
            problems.push("the default experiment contains a value that is not finite".to_string());
        }
        match Self::new(M::variables(), &M::units(), &M::enumeration_types()) {
            Ok(table) if problems.is_empty() => Ok(table),
            Ok(_) => Err(format!(
                "the model description has problem(s): {}",
                problems.join("; ")
            )),
            Err(table_problems) => {
                problems.push(table_problems);
                Err(format!(
                    "the model description has problem(s): {}",
                    problems.join("; ")
                ))
            }
        }
    }

    /// All variables in table order (`<ModelVariables>` order; index + 1 is the XML index).
    pub fn variables(&self) -> &[Variable] {
        &self.variables
    }

    /// Position of the variable with this value reference in [`variables`](Self::variables).
    /// Value references numbered 1, 2, 3, … (as most FMUs number them) are found by indexing,
    /// in every fmi2Get/fmi2Set of every value; others by a binary search.
    #[inline]
    pub fn position(&self, value_reference: u32) -> Option<usize> {
        let dense = usize::try_from(value_reference)
            .ok()
            .and_then(|vr| vr.checked_sub(1))
            .and_then(|index| self.by_value_reference.get(index))
            .filter(|&&(vr, _)| vr == value_reference);
        match dense {
            Some(&(_, position)) => Some(position),
            None => self
                .by_value_reference
                .binary_search_by_key(&value_reference, |&(vr, _)| vr)
                .ok()
                .map(|found| self.by_value_reference[found].1),
        }
    }

    /// The variable with this value reference.
    pub fn get(&self, value_reference: u32) -> Option<&Variable> {
        self.position(value_reference)
            .map(|position| &self.variables[position])
    }

    /// The item values of an enumeration type.
    pub fn enumeration_values(&self, type_name: &str) -> &[i32] {
        self.enumeration_values
            .get(type_name)
            .map_or(&[], Vec::as_slice)
    }
}

fn is_c_identifier(text: &str) -> bool {
    let mut chars = text.chars();
    matches!(chars.next(), Some(first) if first.is_ascii_alphabetic() || first == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// Text that goes into an XML attribute: no control characters (XML 1.0 forbids most of them
/// and normalises the others away in attribute values).
fn has_control_characters(text: &str) -> bool {
    text.chars().any(char::is_control)
}

/// Structured name after FMI 2.0.4 §2.2.9: `part ('.' part)*`, where a part is an identifier
/// or a quoted name, optionally followed by `[i,j,…]` with unsigned integer subscripts, or
/// `der(name)` / `der(name,order)`.
pub(crate) fn is_structured_name(name: &str) -> bool {
    if let Some(inner) = name
        .strip_prefix("der(")
        .and_then(|rest| rest.strip_suffix(')'))
    {
        let base = match inner.rsplit_once(',') {
            Some((base, order)) if is_unsigned(order) => base,
            _ => inner,
        };
        return is_structured_name(base);
    }
    let mut rest = name;
    loop {
        let Some(after_part) = parse_part(rest) else {
            return false;
        };
        match after_part.strip_prefix('.') {
            Some(next) => rest = next,
            None => return after_part.is_empty(),
        }
    }
}

fn is_unsigned(text: &str) -> bool {
    !text.is_empty() && text.bytes().all(|b| b.is_ascii_digit())
}

fn parse_part(text: &str) -> Option<&str> {
    let after_name = if let Some(quoted) = text.strip_prefix('\'') {
        let mut escaped = false;
        let mut end = None;
        for (offset, c) in quoted.char_indices() {
            match (escaped, c) {
                (true, _) => escaped = false,
                (false, '\\') => escaped = true,
                (false, '\'') => {
                    end = Some(offset);
                    break;
                }
                _ => {}
            }
        }
        let end = end.filter(|&end| end > 0)?;
        &quoted[end + 1..]
    } else {
        let first = text.chars().next()?;
        if !(first.is_ascii_alphabetic() || first == '_') {
            return None;
        }
        let end = text
            .find(|c: char| !(c.is_ascii_alphanumeric() || c == '_'))
            .unwrap_or(text.len());
        &text[end..]
    };
    match after_name.strip_prefix('[') {
        Some(subscripts) => {
            let close = subscripts.find(']')?;
            let all_unsigned = subscripts[..close]
                .split(',')
                .all(|s| is_unsigned(s.trim()));
            all_unsigned.then(|| &subscripts[close + 1..])
        }
        None => Some(after_name),
    }
}

/// Allowed variabilities per causality (FMI 2.0.4 §2.2.7, table of combinations).
fn combination_allowed(causality: Causality, variability: Variability) -> bool {
    use Causality as C;
    use Variability as V;
    match causality {
        C::Parameter | C::CalculatedParameter => matches!(variability, V::Fixed | V::Tunable),
        C::Input => matches!(variability, V::Discrete | V::Continuous),
        C::Output => matches!(variability, V::Constant | V::Discrete | V::Continuous),
        C::Local => true,
        C::Independent => variability == V::Continuous,
    }
}

/// Allowed explicit `initial` values per combination (same table, cases A–G).
fn initial_allowed(causality: Causality, variability: Variability, initial: Initial) -> bool {
    use Causality as C;
    use Initial as I;
    use Variability as V;
    match (causality, variability) {
        (C::Input | C::Independent, _) => false,
        (C::Parameter, _) | (C::Output | C::Local, V::Constant) => initial == I::Exact,
        (C::CalculatedParameter, _) | (C::Local, V::Fixed | V::Tunable) => {
            matches!(initial, I::Approx | I::Calculated)
        }
        _ => true,
    }
}

fn check_variable(
    variable: &Variable,
    label: &str,
    units: &[UnitDefinition],
    enumerations: &[EnumerationType],
    problems: &mut Vec<String>,
) {
    if !is_structured_name(&variable.name) {
        problems.push(format!(
            "{label}: the name does not follow the structured naming convention (e.g. 'vehicle.v', 'wheelset[1].y')"
        ));
    }
    if has_control_characters(&variable.name) || has_control_characters(&variable.description) {
        problems.push(format!(
            "{label}: name or description contains control characters"
        ));
    }
    let (causality, variability) = (variable.causality, variable.variability);
    if !combination_allowed(causality, variability) {
        problems.push(format!(
            "{label}: causality {} with variability {} is not allowed by FMI 2.0",
            causality.as_str(),
            variability.as_str()
        ));
    }
    if variability == Variability::Continuous && variable.variable_type != VariableType::Real {
        problems.push(format!(
            "{label}: only Real variables can be continuous, this one is {}",
            variable.variable_type.as_str()
        ));
    }
    if causality == Causality::Independent && variable.variable_type != VariableType::Real {
        problems.push(format!("{label}: the independent variable must be Real"));
    }
    if let Some(initial) = variable.initial {
        if !initial_allowed(causality, variability, initial) {
            problems.push(format!(
                "{label}: initial={} is not allowed for causality {} and variability {}",
                initial.as_str(),
                causality.as_str(),
                variability.as_str()
            ));
        }
    }
    check_start(variable, label, enumerations, problems);
    check_attributes(variable, label, units, enumerations, problems);
}

fn check_start(
    variable: &Variable,
    label: &str,
    enumerations: &[EnumerationType],
    problems: &mut Vec<String>,
) {
    let initial = variable.effective_initial();
    let required = variable.causality == Causality::Input
        || matches!(initial, Some(Initial::Exact | Initial::Approx));
    let forbidden =
        variable.causality == Causality::Independent || initial == Some(Initial::Calculated);
    match (&variable.start, required, forbidden) {
        (None, true, _) => problems.push(format!(
            "{label}: a start value is required (causality {}, initial {})",
            variable.causality.as_str(),
            initial.map_or("none", Initial::as_str)
        )),
        (Some(_), _, true) => problems.push(format!(
            "{label}: a start value is not allowed (causality {}, initial {})",
            variable.causality.as_str(),
            initial.map_or("none", Initial::as_str)
        )),
        _ => {}
    }
    let Some(start) = &variable.start else { return };
    match (&variable.variable_type, start) {
        (VariableType::Real, StartValue::Real(value)) => {
            if !value.is_finite() {
                problems.push(format!("{label}: the start value {value} is not finite"));
            }
            check_in_range(variable, label, *value, problems);
        }
        (VariableType::Integer, StartValue::Integer(value)) => {
            check_in_range(variable, label, f64::from(*value), problems);
        }
        (VariableType::Enumeration(type_name), StartValue::Integer(value)) => {
            let known = enumerations
                .iter()
                .find(|enumeration| enumeration.name == *type_name)
                .is_none_or(|enumeration| {
                    enumeration.items.iter().any(|item| item.value == *value)
                });
            if !known {
                problems.push(format!(
                    "{label}: the start value {value} is not an item of '{type_name}'"
                ));
            }
            check_in_range(variable, label, f64::from(*value), problems);
        }
        (VariableType::Boolean, StartValue::Boolean(_)) => {}
        (VariableType::String, StartValue::String(text)) => {
            if text.contains('\0') || has_control_characters(text) {
                problems.push(format!(
                    "{label}: the start string contains control characters"
                ));
            }
        }
        (variable_type, _) => problems.push(format!(
            "{label}: the start value does not have the variable's type {}",
            variable_type.as_str()
        )),
    }
}

fn check_in_range(variable: &Variable, label: &str, value: f64, problems: &mut Vec<String>) {
    if let Err(problem) = variable.check_range("the start value", value) {
        problems.push(format!("{label}: {problem}"));
    }
}

fn check_attributes(
    variable: &Variable,
    label: &str,
    units: &[UnitDefinition],
    enumerations: &[EnumerationType],
    problems: &mut Vec<String>,
) {
    let is_real = variable.variable_type == VariableType::Real;
    let has_range = matches!(
        variable.variable_type,
        VariableType::Real | VariableType::Integer | VariableType::Enumeration(_)
    );
    if !is_real
        && (variable.unit.is_some()
            || variable.display_unit.is_some()
            || variable.nominal.is_some())
    {
        problems.push(format!(
            "{label}: unit, displayUnit and nominal are only allowed for Real variables"
        ));
    }
    if !has_range && (variable.min.is_some() || variable.max.is_some()) {
        problems.push(format!(
            "{label}: min and max are only allowed for Real, Integer and Enumeration variables"
        ));
    }
    for (attribute, value) in [
        ("min", variable.min),
        ("max", variable.max),
        ("nominal", variable.nominal),
    ] {
        let Some(value) = value else { continue };
        if !value.is_finite() {
            problems.push(format!("{label}: {attribute} {value} is not finite"));
        } else if !is_real && (value.fract() != 0.0 || value.abs() > f64::from(i32::MAX)) {
            problems.push(format!(
                "{label}: {attribute} {value} is not a 32-bit integer"
            ));
        }
    }
    if let (Some(min), Some(max)) = (variable.min, variable.max) {
        if min > max {
            problems.push(format!("{label}: min {min} is greater than max {max}"));
        }
    }
    if variable.nominal.is_some_and(|nominal| nominal <= 0.0) {
        problems.push(format!("{label}: nominal must be positive"));
    }
    match (&variable.unit, &variable.display_unit) {
        (None, Some(_)) => problems.push(format!("{label}: a displayUnit needs a unit")),
        (Some(unit), display) => match units.iter().find(|definition| definition.name == *unit) {
            None => problems.push(format!(
                "{label}: the unit '{unit}' is not in the unit definitions"
            )),
            Some(definition) => {
                if let Some(display) = display {
                    if !definition
                        .display_units
                        .iter()
                        .any(|candidate| candidate.name == *display)
                    {
                        problems.push(format!(
                            "{label}: '{display}' is not a display unit of '{unit}'"
                        ));
                    }
                }
            }
        },
        (None, None) => {}
    }
    if let VariableType::Enumeration(type_name) = &variable.variable_type {
        if !enumerations
            .iter()
            .any(|enumeration| enumeration.name == *type_name)
        {
            problems.push(format!(
                "{label}: the enumeration type '{type_name}' is not defined"
            ));
        }
    }
}

fn check_units(units: &[UnitDefinition], problems: &mut Vec<String>) {
    let mut names = HashSet::new();
    for unit in units {
        if !names.insert(unit.name.as_ref()) {
            problems.push(format!("unit '{}' is defined twice", unit.name));
        }
        if unit.name.is_empty() || has_control_characters(&unit.name) {
            problems.push(format!(
                "unit '{}' needs a non-empty printable name",
                unit.name
            ));
        }
        if let Some(base) = unit.base_unit {
            if !(base.factor.is_finite() && base.factor != 0.0 && base.offset.is_finite()) {
                problems.push(format!(
                    "unit '{}': base-unit factor must be finite and non-zero, offset finite",
                    unit.name
                ));
            }
        }
        let mut display_names = HashSet::new();
        for display in &unit.display_units {
            if !display_names.insert(display.name.as_ref()) {
                problems.push(format!(
                    "unit '{}': display unit '{}' is defined twice",
                    unit.name, display.name
                ));
            }
            if !(display.factor.is_finite() && display.factor != 0.0 && display.offset.is_finite())
            {
                problems.push(format!(
                    "unit '{}': display unit '{}' needs a finite non-zero factor and a finite offset",
                    unit.name, display.name
                ));
            }
        }
    }
}

fn check_enumerations(enumerations: &[EnumerationType], problems: &mut Vec<String>) {
    let mut names = HashSet::new();
    for enumeration in enumerations {
        if !names.insert(enumeration.name.as_ref()) {
            problems.push(format!(
                "enumeration type '{}' is defined twice",
                enumeration.name
            ));
        }
        if enumeration.items.is_empty() {
            problems.push(format!(
                "enumeration type '{}' has no items",
                enumeration.name
            ));
        }
        let mut item_names = HashSet::new();
        let mut item_values = HashSet::new();
        for item in &enumeration.items {
            if !item_names.insert(item.name.as_ref()) || !item_values.insert(item.value) {
                problems.push(format!(
                    "enumeration type '{}': item '{}' = {} repeats a name or value",
                    enumeration.name, item.name, item.value
                ));
            }
        }
    }
}

/// Dependencies must point at the knowns of FMI 2.0.4 §2.2.8: at communication points the
/// inputs and the independent variable; in initialization mode additionally every variable
/// with `initial = exact`. They may only be given for outputs and initial unknowns.
fn check_dependencies(variables: &[Variable], problems: &mut Vec<String>) {
    let by_value_reference: HashMap<u32, &Variable> = variables
        .iter()
        .map(|variable| (variable.value_reference, variable))
        .collect();
    for variable in variables {
        let label = format!(
            "variable '{}' (vr {})",
            variable.name, variable.value_reference
        );
        if let Dependencies::Only(list) = &variable.output_dependencies {
            if variable.causality != Causality::Output {
                problems.push(format!(
                    "{label}: only outputs can have output dependencies"
                ));
            }
            for vr in list {
                match by_value_reference.get(vr) {
                    Some(known) if matches!(known.causality, Causality::Input | Causality::Independent) => {}
                    Some(known) => problems.push(format!(
                        "{label}: output dependency '{}' is not an input or the independent variable",
                        known.name
                    )),
                    None => problems.push(format!("{label}: output dependency vr {vr} does not exist")),
                }
            }
        }
        if let Dependencies::Only(list) = &variable.initial_dependencies {
            if !variable.is_initial_unknown() {
                problems.push(format!(
                    "{label}: only initial unknowns (outputs with initial approx/calculated, calculated parameters) can have initial dependencies"
                ));
            }
            for vr in list {
                match by_value_reference.get(vr) {
                    Some(known)
                        if matches!(known.causality, Causality::Input | Causality::Independent)
                            || known.effective_initial() == Some(Initial::Exact) => {}
                    Some(known) => problems.push(format!(
                        "{label}: initial dependency '{}' is not an input, the independent variable or a variable with initial exact",
                        known.name
                    )),
                    None => problems.push(format!("{label}: initial dependency vr {vr} does not exist")),
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fmi::model::{BaseUnit, EnumerationItem};

    fn units() -> Vec<UnitDefinition> {
        vec![UnitDefinition::new(
            "m/s",
            BaseUnit {
                m: 1,
                s: -1,
                ..BaseUnit::default()
            },
        )
        .display("km/h", 3.6, 0.0)]
    }

    fn enumerations() -> Vec<EnumerationType> {
        vec![EnumerationType {
            name: "Solver".into(),
            description: "".into(),
            items: vec![
                EnumerationItem {
                    name: "euler".into(),
                    value: 1,
                    description: "".into(),
                },
                EnumerationItem {
                    name: "rk4".into(),
                    value: 2,
                    description: "".into(),
                },
            ],
        }]
    }

    fn check(variables: Vec<Variable>) -> Result<VariableTable, String> {
        VariableTable::new(variables, &units(), &enumerations())
    }

    #[test]
    fn a_correct_table_is_accepted_and_looked_up_by_value_reference() {
        let table = check(vec![
            Variable::real("vehicle.v", 10)
                .input()
                .unit("m/s")
                .display_unit("km/h")
                .start(50.0),
            Variable::real("wheelset[1].y", 3)
                .output()
                .depends_on([])
                .initially_depends_on([10]),
            Variable::enumeration("solver", 7, "Solver")
                .parameter()
                .start(2),
            Variable::real("k", 1)
                .parameter()
                .tunable()
                .start(1.0)
                .min(0.0),
        ])
        .unwrap();
        assert_eq!(table.position(3), Some(1));
        assert_eq!(table.get(7).map(|v| v.name.as_ref()), Some("solver"));
        assert_eq!(table.get(4), None);
        assert_eq!(table.enumeration_values("Solver"), &[1, 2]);
    }

    #[test]
    fn fmi2_combination_rules_are_enforced() {
        let cases: Vec<(Variable, &str)> = vec![
            (
                Variable::real("a", 1).parameter().continuous().start(1.0),
                "causality parameter with variability continuous",
            ),
            (
                Variable::real("a", 1).input().fixed().start(1.0),
                "causality input with variability fixed",
            ),
            (
                Variable::real("a", 1).output().tunable(),
                "causality output with variability tunable",
            ),
            (
                Variable::integer("a", 1).local().continuous(),
                "only Real variables can be continuous",
            ),
            (Variable::real("a", 1).input(), "a start value is required"),
            (
                Variable::real("a", 1).parameter(),
                "a start value is required",
            ),
            (
                Variable::real("a", 1).output().start(1.0),
                "a start value is not allowed",
            ),
            (
                Variable::real("a", 1).independent().start(0.0),
                "a start value is not allowed",
            ),
            (
                Variable::real("a", 1)
                    .input()
                    .initial(Initial::Exact)
                    .start(1.0),
                "initial=exact is not allowed",
            ),
            (
                Variable::real("a", 1)
                    .parameter()
                    .initial(Initial::Approx)
                    .start(1.0),
                "initial=approx is not allowed",
            ),
            (
                Variable::real("a", 1)
                    .calculated_parameter()
                    .initial(Initial::Exact)
                    .start(1.0),
                "initial=exact is not allowed",
            ),
            (
                Variable::real("a", 1).parameter().start(true),
                "does not have the variable's type Real",
            ),
            (
                Variable::real("a", 1).parameter().start(f64::NAN),
                "not finite",
            ),
            (
                Variable::real("a", 1).parameter().start(5.0).max(1.0),
                "outside",
            ),
            (
                Variable::real("a", 1).parameter().start(1.0).unit("N"),
                "'N' is not in the unit definitions",
            ),
            (
                Variable::real("a", 1)
                    .parameter()
                    .start(1.0)
                    .unit("m/s")
                    .display_unit("mph"),
                "not a display unit",
            ),
            (
                Variable::boolean("a", 1)
                    .parameter()
                    .start(true)
                    .unit("m/s"),
                "only allowed for Real",
            ),
            (
                Variable::enumeration("a", 1, "Solver").parameter().start(3),
                "not an item of 'Solver'",
            ),
            (
                Variable::enumeration("a", 1, "Other").parameter().start(1),
                "'Other' is not defined",
            ),
            (
                Variable::real("1a", 1).parameter().start(1.0),
                "structured naming convention",
            ),
            (
                Variable::real("a", 1)
                    .parameter()
                    .start(1.0)
                    .min(2.0)
                    .max(1.0),
                "greater than max",
            ),
            (
                Variable::real("a", 1).local().depends_on([]),
                "only outputs can have output dependencies",
            ),
        ];
        for (variable, expected) in cases {
            let error = check(vec![variable.clone()]).unwrap_err();
            assert!(error.contains(expected), "{variable:?}: {error}");
        }
    }

    #[test]
    fn duplicates_and_wrong_dependencies_are_reported() {
        let error = check(vec![
            Variable::real("x", 1).output(),
            Variable::real("x", 1).output(),
        ])
        .unwrap_err();
        assert!(
            error.contains("name is used twice") && error.contains("also used by 'x'"),
            "{error}"
        );

        let error = check(vec![
            Variable::real("p", 1).parameter().start(1.0),
            Variable::real("y", 2)
                .output()
                .depends_on([1])
                .initially_depends_on([9]),
        ])
        .unwrap_err();
        assert!(
            error.contains("output dependency 'p' is not an input"),
            "{error}"
        );
        assert!(
            error.contains("initial dependency vr 9 does not exist"),
            "{error}"
        );
    }

    #[test]
    fn structured_names_follow_the_fmi_grammar() {
        for good in [
            "v",
            "vehicle.v",
            "wheelset[1].y",
            "a[1,2].b_c",
            "'quoted name'.x",
            "der(x)",
            "der(body.y,2)",
        ] {
            assert!(is_structured_name(good), "{good}");
        }
        for bad in ["", ".v", "v.", "1v", "a[1", "a[x]", "a b", "''", "der()"] {
            assert!(!is_structured_name(bad), "{bad}");
        }
    }
}
