//! The elastic constants of wheel and rail and the error of every contact computation: the leaf
//! of the contact layer, shared by [`super::hertz`] (Hertz's ellipse, Johnson, *Contact
//! Mechanics*, 1985, §4.2), [`super::kalker`] (Kalker's coefficients) and [`super::creep`]
//! (paper Eqs. (4)–(9)), none of which imports another for these types.

use std::fmt;

use serde::{Deserialize, Serialize};

use crate::parameter_table::{first_out_of_range, real, Range, Real};

/// An invalid contact parameter or table, with what was wrong and what is allowed.
#[derive(Debug, Clone, PartialEq)]
pub enum ContactError {
    /// A parameter value outside its allowed range.
    InvalidParameter {
        /// Parameter name as in the parameter structures.
        name: &'static str,
        /// The rejected value.
        value: f64,
        /// The allowed range, in words.
        allowed: String,
    },
    /// An embedded data table could not be read.
    CorruptTable {
        /// Table file name.
        table: &'static str,
        /// 1-based line number in the file (0 when the whole table is affected).
        line: usize,
        /// What is wrong.
        reason: String,
    },
    /// The Kalker table was prepared for another Poisson's ratio than the material's.
    PoissonRatioMismatch {
        /// Poisson's ratio of the material.
        material: f64,
        /// Poisson's ratio the Kalker table was interpolated for.
        table: f64,
    },
}

impl fmt::Display for ContactError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::InvalidParameter {
                name,
                value,
                allowed,
            } => write!(f, "invalid contact parameter {name} = {value}: {allowed}"),
            Self::CorruptTable {
                table,
                line,
                reason,
            } => write!(f, "contact table {table}, line {line}: {reason}"),
            Self::PoissonRatioMismatch { material, table } => write!(
                f,
                "Kalker table was prepared for Poisson's ratio {table} but the material has \
                 {material}: build it with KalkerTable::for_poisson(material.poisson_ratio)"
            ),
        }
    }
}

impl std::error::Error for ContactError {}

/// Elastic constants of wheel and rail (both bodies of the same material, as in the paper).
///
/// The paper does not give values (docs/paper-corrections.md C13). The defaults are the
/// customary values for wheel and rail steel in railway vehicle dynamics (e.g. Garg & Dukkipati,
/// *Dynamics of Railway Vehicle Systems*, 1984, ch. 5; Iwnicki (ed.), *Handbook of Railway Vehicle
/// Dynamics*, 2006): E = 2.1·10¹¹ Pa, ν = 0.3, and the shear modulus of an isotropic solid
/// G = E / (2(1 + ν)) ≈ 8.08·10¹⁰ Pa.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct ContactMaterial {
    /// Young's modulus E, Pa (`young_modulus`, the FMU's name, is read too).
    #[serde(alias = "young_modulus")]
    pub young_modulus_pa: f64,
    /// Poisson's ratio ν (σ in the paper's Eq. (4)).
    pub poisson_ratio: f64,
    /// Shear modulus G, Pa (paper Eq. (4)). Kept separate from E and ν as in the paper; for an
    /// isotropic solid it equals E / (2(1 + ν)). `shear_modulus`, the FMU's name, is read too.
    #[serde(alias = "shear_modulus")]
    pub shear_modulus_pa: f64,
}

impl ContactMaterial {
    /// Wheel and rail steel: E = 2.1·10¹¹ Pa, ν = 0.3, G = E/(2(1 + ν)) (see the type's docs).
    pub fn steel() -> Self {
        let young_modulus_pa = 2.1e11;
        let poisson_ratio = 0.3;
        Self {
            young_modulus_pa,
            poisson_ratio,
            shear_modulus_pa: young_modulus_pa / (2.0 * (1.0 + poisson_ratio)),
        }
    }

    /// Checks every constant against [`MATERIAL_PARAMETERS`].
    pub fn validate(&self) -> Result<(), ContactError> {
        check_rows(MATERIAL_PARAMETERS, self)
    }
}

/// Checks `record` against `rows`, as a [`ContactError::InvalidParameter`] naming the field.
pub(crate) fn check_rows<T>(rows: &'static [Real<T>], record: &T) -> Result<(), ContactError> {
    match first_out_of_range(rows, record) {
        None => Ok(()),
        Some((row, value)) => Err(ContactError::InvalidParameter {
            name: row.field(),
            value,
            allowed: row.allowed(),
        }),
    }
}

/// A modulus of elasticity (Young's or shear).
pub const MODULUS: Range = Range::positive("a modulus of elasticity (steel: E 2.1e11, G 8.08e10)");

/// Poisson's ratio, up to just below 0.5.
pub const POISSON_RATIO: Range = Range::between(
    0.0,
    0.4999,
    "below 0.5, the incompressible limit, where Kalker's coefficients and G = E/(2(1 + ν)) are \
     no longer those of an elastic solid (steel 0.3)",
);

/// The declaration of the elastic constants (the FMU's `contact.material.*`).
pub const MATERIAL_PARAMETERS: &[Real<ContactMaterial>] = &[
    real!(
        ContactMaterial,
        "contact.material.young_modulus",
        Pascal,
        MODULUS,
        "E: Young's modulus of wheel and rail",
        young_modulus_pa
    ),
    real!(
        ContactMaterial,
        "contact.material.poisson_ratio",
        One,
        POISSON_RATIO,
        "nu: Poisson's ratio of wheel and rail (below 0.5)",
        poisson_ratio
    ),
    real!(
        ContactMaterial,
        "contact.material.shear_modulus",
        Pascal,
        MODULUS,
        "G: shear modulus of wheel and rail (Eq. (4))",
        shear_modulus_pa
    ),
];

impl Default for ContactMaterial {
    /// [`ContactMaterial::steel`].
    fn default() -> Self {
        Self::steel()
    }
}
