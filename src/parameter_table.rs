//! The declaration of a numeric parameter, written once: its path in the parameter file, its
//! unit (one [`Unit`] with the FMI and the display spelling), the range it must lie in with the
//! reason, a description, and how it is read and written. Its default is not part of it: the
//! defaults live in `Configuration::default` and are read through the accessor.
//!
//! Tables of [`Real`] rows are declared with the `real!` macro beside the records they describe (the
//! vehicle in `vehicle::parameters`, the contact material in `contact::material`, the curve in
//! `track`, …). From the rows come the validation of each record ([`first_out_of_range`],
//! [`check_record`]), the FMU's parameter variables (their `unit`, `min`, `max`,
//! `description`, start value; `fmu::parameters` lists each table with the way to its record,
//! a [`Within`]) and the generated tables of `docs/parameters.md` ([`markdown_table`]).

use std::fmt;

/// A unit of a parameter. FMI 2.0 unit names are plain ASCII (`kg.m2`); the documentation and
/// the error messages use the display spelling (`kg·m²`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Unit {
    /// Dimensionless (a ratio, a slope, a coefficient).
    One,
    /// Metre.
    Metre,
    /// Radian (an angle).
    Radian,
    /// Second.
    Second,
    /// Metre per second.
    MetrePerSecond,
    /// Metre per second squared.
    MetrePerSecondSquared,
    /// Kilogram.
    Kilogram,
    /// Kilogram metre squared (a moment of inertia).
    KilogramMetreSquared,
    /// Kilogram per cubic metre (a density).
    KilogramPerCubicMetre,
    /// Square metre.
    SquareMetre,
    /// Newton.
    Newton,
    /// Newton per metre (a stiffness).
    NewtonPerMetre,
    /// Newton second per metre (a damping coefficient).
    NewtonSecondPerMetre,
    /// Pascal (a modulus of elasticity).
    Pascal,
}

impl Unit {
    /// The unit's name in `modelDescription.xml`.
    pub const fn fmi(self) -> &'static str {
        match self {
            Unit::One => "1",
            Unit::Metre => "m",
            Unit::Radian => "rad",
            Unit::Second => "s",
            Unit::MetrePerSecond => "m/s",
            Unit::MetrePerSecondSquared => "m/s2",
            Unit::Kilogram => "kg",
            Unit::KilogramMetreSquared => "kg.m2",
            Unit::KilogramPerCubicMetre => "kg/m3",
            Unit::SquareMetre => "m2",
            Unit::Newton => "N",
            Unit::NewtonPerMetre => "N/m",
            Unit::NewtonSecondPerMetre => "N.s/m",
            Unit::Pascal => "Pa",
        }
    }

    /// The unit as the documentation and the error messages write it.
    pub const fn display(self) -> &'static str {
        match self {
            Unit::One => "1",
            Unit::Metre => "m",
            Unit::Radian => "rad",
            Unit::Second => "s",
            Unit::MetrePerSecond => "m/s",
            Unit::MetrePerSecondSquared => "m/s²",
            Unit::Kilogram => "kg",
            Unit::KilogramMetreSquared => "kg·m²",
            Unit::KilogramPerCubicMetre => "kg/m³",
            Unit::SquareMetre => "m²",
            Unit::Newton => "N",
            Unit::NewtonPerMetre => "N/m",
            Unit::NewtonSecondPerMetre => "N·s/m",
            Unit::Pascal => "Pa",
        }
    }

    /// The smallest value the FMU declares (as `min`) for a quantity of this unit that must be
    /// strictly positive. FMI's `min` is inclusive (FMI 2.0.4 §2.2.7), so `min="0"` would
    /// declare a value the model refuses (a zero mass or inertia makes the mass matrix
    /// singular, a zero stiffness leaves a body unrestrained, a zero series damping divides the
    /// series-point equation by zero, a zero length or load degenerates the geometry or the
    /// contact). The floor is orders of magnitude below any railway vehicle's value and the
    /// model still accepts and initializes with it (a test sweeps every declared bound through
    /// fmi2SetReal and initialization).
    pub const fn positive_floor(self) -> f64 {
        match self {
            Unit::Kilogram | Unit::Newton | Unit::NewtonPerMetre | Unit::NewtonSecondPerMetre => {
                1.0
            }
            Unit::KilogramMetreSquared | Unit::SquareMetre | Unit::One => 0.01,
            Unit::Metre => 0.001,
            Unit::Pascal => 1e9,
            Unit::MetrePerSecondSquared | Unit::KilogramPerCubicMetre => 0.1,
            Unit::Radian | Unit::Second | Unit::MetrePerSecond => 1e-6,
        }
    }
}

impl fmt::Display for Unit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.display())
    }
}

/// One end of a range.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Bound {
    /// No limit on this side.
    Unbounded,
    /// The value may equal the bound.
    Inclusive(f64),
    /// The value must differ from the bound (lie strictly inside).
    Exclusive(f64),
}

/// The values a parameter may take, with the reason. NaN and ±∞ are always outside.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Range {
    /// Lower end.
    pub lower: Bound,
    /// Upper end.
    pub upper: Bound,
    /// Why the range is what it is.
    pub reason: &'static str,
}

impl Range {
    /// Finite and > 0.
    pub const fn positive(reason: &'static str) -> Self {
        Self {
            lower: Bound::Exclusive(0.0),
            upper: Bound::Unbounded,
            reason,
        }
    }

    /// Finite and ≥ 0.
    pub const fn non_negative(reason: &'static str) -> Self {
        Self::at_least(0.0, reason)
    }

    /// Finite and ≥ `low`.
    pub const fn at_least(low: f64, reason: &'static str) -> Self {
        Self {
            lower: Bound::Inclusive(low),
            upper: Bound::Unbounded,
            reason,
        }
    }

    /// Finite, of either sign.
    pub const fn finite(reason: &'static str) -> Self {
        Self {
            lower: Bound::Unbounded,
            upper: Bound::Unbounded,
            reason,
        }
    }

    /// Finite and from `low` to `high`, both included.
    pub const fn between(low: f64, high: f64, reason: &'static str) -> Self {
        Self {
            lower: Bound::Inclusive(low),
            upper: Bound::Inclusive(high),
            reason,
        }
    }

    /// Finite, > 0 and ≤ `high`.
    pub const fn positive_up_to(high: f64, reason: &'static str) -> Self {
        Self {
            lower: Bound::Exclusive(0.0),
            upper: Bound::Inclusive(high),
            reason,
        }
    }

    /// Whether `value` lies in the range.
    pub fn admits(&self, value: f64) -> bool {
        let above = match self.lower {
            Bound::Unbounded => true,
            Bound::Inclusive(low) => value >= low,
            Bound::Exclusive(low) => value > low,
        };
        let below = match self.upper {
            Bound::Unbounded => true,
            Bound::Inclusive(high) => value <= high,
            Bound::Exclusive(high) => value < high,
        };
        value.is_finite() && above && below
    }

    /// The FMI `min` of a parameter of `unit` in this range: the inclusive bound itself, or
    /// above an exclusive bound the unit's [`Unit::positive_floor`].
    pub fn fmi_min(&self, unit: Unit) -> Option<f64> {
        match self.lower {
            Bound::Unbounded => None,
            Bound::Inclusive(low) => Some(low),
            Bound::Exclusive(low) => Some(low + unit.positive_floor()),
        }
    }

    /// The FMI `max` of a parameter of `unit` in this range (see [`Range::fmi_min`]).
    pub fn fmi_max(&self, unit: Unit) -> Option<f64> {
        match self.upper {
            Bound::Unbounded => None,
            Bound::Inclusive(high) => Some(high),
            Bound::Exclusive(high) => Some(high - unit.positive_floor()),
        }
    }
}

/// A number as the messages and the tables print it: plainly from 0.001 to 10⁷ (and 0), in
/// scientific notation outside (`1e-6`, not `0.000001`; `1e-12`, not twenty-eight digits).
pub fn number(value: f64) -> String {
    let magnitude = value.abs();
    if magnitude.is_finite() && magnitude != 0.0 && !(1e-3..1e7).contains(&magnitude) {
        format!("{value:e}")
    } else {
        format!("{value}")
    }
}

impl fmt::Display for Range {
    /// `finite and > 0`, `finite and >= 0`, `finite (either sign)`, `finite, >= -0.2 and <= 0.2`.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let lower = match self.lower {
            Bound::Unbounded => None,
            Bound::Inclusive(low) => Some(format!(">= {}", number(low))),
            Bound::Exclusive(low) => Some(format!("> {}", number(low))),
        };
        let upper = match self.upper {
            Bound::Unbounded => None,
            Bound::Inclusive(high) => Some(format!("<= {}", number(high))),
            Bound::Exclusive(high) => Some(format!("< {}", number(high))),
        };
        match (lower, upper) {
            (None, None) => f.write_str("finite (either sign)"),
            (Some(side), None) | (None, Some(side)) => write!(f, "finite and {side}"),
            (Some(low), Some(high)) => write!(f, "finite, {low} and {high}"),
        }
    }
}

/// The declaration of a Real parameter stored in a record of type `T`.
#[derive(Debug)]
pub struct Real<T: 'static> {
    /// The FMU variable's name, e.g. `vehicle.wheelset.roll_inertia`, which is also the path
    /// in the parameter file, except where a parameter file nests a record deeper than the
    /// FMU's flat names (`aero.parameters.air_density`, `integrator.tolerances.max_step`, the
    /// curve of a transition under `track.curve`): the field's name is the same there.
    pub path: &'static str,
    /// Unit.
    pub unit: Unit,
    /// Allowed values.
    pub range: Range,
    /// Symbol and meaning.
    pub description: &'static str,
    /// Reads the value.
    pub get: fn(&T) -> f64,
    /// Writes the value.
    pub set: fn(&mut T, f64),
}

/// A declaration of a table for the record `$owner`: the path, the [`Unit`] variant, the
/// [`Range`], the description, and the field that holds the value (a `.`-separated path into
/// the record).
macro_rules! real {
    ($owner:ty, $path:literal, $unit:ident, $range:expr, $description:literal, $($field:ident).+) => {
        $crate::parameter_table::Real::<$owner> {
            path: $path,
            unit: $crate::parameter_table::Unit::$unit,
            range: $range,
            description: $description,
            get: |record| record.$($field).+,
            set: |record, value| record.$($field).+ = value,
        }
    };
}
pub(crate) use real;

/// The first row of `rows` whose value in `record` lies outside its range, with the value.
pub fn first_out_of_range<T>(
    rows: &'static [Real<T>],
    record: &T,
) -> Option<(&'static Real<T>, f64)> {
    rows.iter()
        .map(|row| (row, (row.get)(record)))
        .find(|(row, value)| !row.range.admits(*value))
}

impl<T> Real<T> {
    /// The field's name in its record: the last segment of the path (`air_density` of
    /// `aero.air_density`). A record of the run's other parts can sit at different depths of a
    /// parameter file and of the FMU's names, so its own validation names the field.
    pub fn field(&self) -> &'static str {
        self.path.rsplit('.').next().unwrap_or(self.path)
    }

    /// What is allowed, with the unit and the reason: `finite and > 0 Pa (a modulus of
    /// elasticity)`.
    pub fn allowed(&self) -> String {
        match self.unit {
            Unit::One => format!("{} ({})", self.range, self.range.reason),
            unit => format!("{} {unit} ({})", self.range, self.range.reason),
        }
    }
}

/// Checks `record` against its `rows`; the message of the first value outside its range names
/// the field ([`Real::field`]), the value, what is allowed and why.
pub fn check_record<T>(rows: &'static [Real<T>], record: &T) -> Result<(), String> {
    match first_out_of_range(rows, record) {
        None => Ok(()),
        Some((row, value)) => Err(out_of_range_message(
            row.field(),
            value,
            row.unit,
            &row.range,
        )),
    }
}

/// The rows of a record of type `T` that is a part of `P` (the vehicle, the contact material,
/// the curve, … of the FMU's parameters), with the way to the part.
pub struct Within<P: 'static, T: 'static> {
    /// The record's rows.
    pub rows: &'static [Real<T>],
    /// The part in `P`.
    pub part: fn(&P) -> &T,
    /// The part in `P`, to write.
    pub part_mut: fn(&mut P) -> &mut T,
}

/// A table of Real rows read and written in a `P`, whatever record they are declared on.
pub trait RealRows<P> {
    /// Row `k`.
    fn row(&self, k: usize) -> Declaration;
    /// The value of row `k` in `parameters`.
    fn get(&self, k: usize, parameters: &P) -> f64;
    /// Writes the value of row `k` in `parameters`.
    fn set(&self, k: usize, parameters: &mut P, value: f64);
}

/// What a row declares, apart from how its value is read and written.
#[derive(Debug, Clone, Copy)]
pub struct Declaration {
    /// Path, the FMU variable's name.
    pub path: &'static str,
    /// Unit.
    pub unit: Unit,
    /// Allowed values.
    pub range: Range,
    /// Symbol and meaning.
    pub description: &'static str,
}

impl<P, T> RealRows<P> for Within<P, T> {
    fn row(&self, k: usize) -> Declaration {
        let row = &self.rows[k];
        Declaration {
            path: row.path,
            unit: row.unit,
            range: row.range,
            description: row.description,
        }
    }

    fn get(&self, k: usize, parameters: &P) -> f64 {
        (self.rows[k].get)((self.part)(parameters))
    }

    fn set(&self, k: usize, parameters: &mut P, value: f64) {
        (self.rows[k].set)((self.part_mut)(parameters), value)
    }
}

/// A table of rows of `P` and its length (known when the table is declared, so that the FMU's
/// variable list is a constant).
pub struct Section<P: 'static> {
    /// Number of rows.
    pub len: usize,
    /// The rows.
    pub rows: &'static dyn RealRows<P>,
}

impl<P> Section<P> {
    /// The section of `within`'s rows.
    pub const fn new<T>(within: &'static Within<P, T>) -> Self {
        Self {
            len: within.rows.len(),
            rows: within,
        }
    }
}

/// A value outside its declared range: the message names the path, the value, the unit, what is
/// allowed and why.
pub fn out_of_range_message(path: &str, value: f64, unit: Unit, range: &Range) -> String {
    let unit = match unit {
        Unit::One => String::new(),
        unit => format!(" {unit}"),
    };
    format!(
        "`{path}` = {}{unit} is not allowed: it must be {range} ({})",
        number(value),
        range.reason
    )
}

/// One row of a generated parameter table.
#[derive(Debug, Clone, PartialEq)]
pub struct TableRow {
    /// Path in the parameter file.
    pub path: &'static str,
    /// Default value.
    pub default: f64,
    /// Unit.
    pub unit: Unit,
    /// Allowed values.
    pub range: Range,
    /// Symbol and meaning.
    pub description: &'static str,
}

/// `rows` as a Markdown table: path, default, unit, allowed values, description.
pub fn markdown_table(rows: impl IntoIterator<Item = TableRow>) -> String {
    let mut out =
        String::from("| path | default | unit | allowed | description |\n|---|---|---|---|---|\n");
    for row in rows {
        out.push_str(&format!(
            "| `{}` | {} | {} | {} ({}) | {} |\n",
            row.path,
            row.default,
            row.unit,
            row.range,
            row.range.reason,
            row.description.replace('|', "\\|")
        ));
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_admit_exactly_their_values() {
        let positive = Range::positive("");
        let non_negative = Range::non_negative("");
        let finite = Range::finite("");
        let closed = Range::between(-1.0, 1.0, "");
        for value in [f64::NAN, f64::INFINITY, f64::NEG_INFINITY] {
            for range in [positive, non_negative, finite, closed] {
                assert!(!range.admits(value), "{range} admits {value}");
            }
        }
        assert!(!positive.admits(0.0));
        assert!(positive.admits(f64::MIN_POSITIVE));
        assert!(non_negative.admits(0.0));
        assert!(!non_negative.admits(-f64::MIN_POSITIVE));
        assert!(finite.admits(-1.0e300));
        assert!(closed.admits(1.0) && closed.admits(-1.0));
        assert!(!closed.admits(1.0 + f64::EPSILON));
    }

    #[test]
    fn fmi_limits_lie_inside_the_range() {
        for unit in [Unit::Kilogram, Unit::Metre, Unit::Pascal, Unit::One] {
            let positive = Range::positive("");
            let min = positive.fmi_min(unit).unwrap();
            assert!(positive.admits(min), "{unit}: {min}");
            assert_eq!(positive.fmi_max(unit), None);
        }
        assert_eq!(Range::between(-0.2, 0.2, "").fmi_min(Unit::One), Some(-0.2));
    }

    #[test]
    fn ranges_read_as_the_error_messages_say() {
        assert_eq!(Range::positive("").to_string(), "finite and > 0");
        assert_eq!(Range::non_negative("").to_string(), "finite and >= 0");
        assert_eq!(Range::finite("").to_string(), "finite (either sign)");
        assert_eq!(
            Range::between(-0.01, 0.01, "").to_string(),
            "finite, >= -0.01 and <= 0.01"
        );
        assert_eq!(
            Range::between(1e-6, 1e7, "").to_string(),
            "finite, >= 1e-6 and <= 1e7"
        );
        assert_eq!(number(-1e-12), "-1e-12");
        assert_eq!(number(0.0), "0");
    }
}
