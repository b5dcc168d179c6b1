//! Kalker's non-dimensional linear creep coefficients C11, C22, C23, C33 of an elliptic contact
//! (paper Eq. (4); Kalker, *Three-dimensional elastic bodies in rolling contact*, 1990,
//! Table E.3), from `resources/contact-tables/kalker_cij.csv` (embedded).
//!
//! **Interpolation in a/b.** Monotone piecewise-cubic Hermite interpolation (Fritsch & Carlson,
//! SIAM J. Numer. Anal. 17, 1980, with the weighted-harmonic-mean slopes of Fritsch & Butland,
//! 1984) of ln C_ij against ln(a/b). In logarithms the coefficients are nearly straight lines
//! (near the ends of the table they behave like powers of a/b: C23 ∝ (b/a)^{-1.1} at a/b ≈ 10,
//! C33 ∝ (a/b)^{-0.9} at a/b ≈ 0.1), and ln(a/b) treats the two branches of the table
//! (g = a/b and g = b/a) symmetrically with a continuous slope at a/b = 1. Checked on the table
//! itself by dropping every other node: this scheme reproduces the dropped nodes to 0.2–0.8 %
//! (1.7 % for the 2-digit C33 at ν = 0.5), against 1–5 % for the same cubic in C_ij and 15–46 %
//! for linear interpolation in g; on the full table the errors are several times smaller still.
//! Being monotone on every interval, the interpolant reproduces the nodes exactly, never
//! overshoots and always lies between the neighbouring table values.
//!
//! **Outside the table** (a/b < 0.1 or a/b > 10) the coefficients are held at the end values
//! (no extrapolation). The Hertz module clamps conformal contacts so that a/b ≥ 0.1 is kept on
//! the wide-patch side; a/b > 10 occurs only for very narrow contacts on a sharp gauge corner.
//!
//! **Interpolation in ν.** Quadratic Lagrange interpolation of ln C_ij through the three columns
//! ν = 0, 0.25, 0.5. Kalker's coefficients depend smoothly and non-linearly on ν; in the thin-strip
//! limit C11 → π²/(4(1 − ν)) (Kalker 1967), for which this rule errs by 0.3 % at ν = 0.3
//! (linear interpolation between 0.25 and 0.5: 2.7 %; quadratic in C itself: 0.8 %). The columns
//! are reproduced exactly.

use super::material::ContactError;

const TABLE_NAME: &str = "kalker_cij.csv";
const TABLE_TEXT: &str = include_str!("../../resources/contact-tables/kalker_cij.csv");

/// Number of a/b rows in the table.
const ROWS: usize = 19;

/// Poisson's ratios of the table columns.
const POISSON_NODES: [f64; 3] = [0.0, 0.25, 0.5];

/// Smallest a/b of the table; below it the coefficients are held constant.
pub const MIN_ASPECT_RATIO: f64 = 0.1;

/// Largest a/b of the table; above it the coefficients are held constant.
pub const MAX_ASPECT_RATIO: f64 = 10.0;

/// Kalker's non-dimensional coefficients at one a/b and ν.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KalkerCoefficients {
    /// C11 (longitudinal).
    pub c11: f64,
    /// C22 (lateral).
    pub c22: f64,
    /// C23 = −C32 (lateral–spin coupling).
    pub c23: f64,
    /// C33 (spin).
    pub c33: f64,
}

/// Kalker's table interpolated once for a given Poisson's ratio, ready for lookups in a/b.
#[derive(Debug, Clone, PartialEq)]
pub struct KalkerTable {
    poisson_ratio: f64,
    /// ln(a/b) of the rows, strictly increasing.
    log_aspect: [f64; ROWS],
    /// ln C_ij at the rows, for C11, C22, C23, C33.
    log_values: [[f64; ROWS]; 4],
    /// d ln C_ij / d ln(a/b) at the rows (monotone Hermite slopes).
    slopes: [[f64; ROWS]; 4],
}

impl KalkerTable {
    /// Reads the embedded table and interpolates it to Poisson's ratio `poisson_ratio`.
    ///
    /// Fails unless 0 ≤ ν < 0.5 (the range of [`super::material::ContactMaterial`]).
    pub fn for_poisson(poisson_ratio: f64) -> Result<Self, ContactError> {
        if !(0.0..0.5).contains(&poisson_ratio) {
            return Err(ContactError::InvalidParameter {
                name: "poisson_ratio",
                value: poisson_ratio,
                allowed: "must lie in [0, 0.5) for the Kalker table (steel: 0.3)".into(),
            });
        }
        let raw = parse_table(TABLE_TEXT)?;
        let weights = lagrange_weights(poisson_ratio);
        let mut log_values = [[0.0; ROWS]; 4];
        for (coefficient, column) in log_values.iter_mut().enumerate() {
            for (row, value) in column.iter_mut().enumerate() {
                let nodes = &raw.values[row][coefficient];
                *value = weights
                    .iter()
                    .zip(nodes)
                    .map(|(w, c)| w * c.ln())
                    .sum::<f64>();
            }
        }
        let mut slopes = [[0.0; ROWS]; 4];
        for (slope, values) in slopes.iter_mut().zip(&log_values) {
            *slope = monotone_slopes(&raw.log_aspect, values);
        }
        Ok(Self {
            poisson_ratio,
            log_aspect: raw.log_aspect,
            log_values,
            slopes,
        })
    }

    /// The Poisson's ratio this table was prepared for.
    pub fn poisson_ratio(&self) -> f64 {
        self.poisson_ratio
    }

    /// C11, C22, C23, C33 at the semi-axis ratio `aspect_ratio` = a/b (a in the rolling
    /// direction).
    ///
    /// a/b is clamped to [[`MIN_ASPECT_RATIO`], [`MAX_ASPECT_RATIO`]]; a non-positive or NaN
    /// ratio is treated as the lower end.
    pub fn coefficients(&self, aspect_ratio: f64) -> KalkerCoefficients {
        let first = self.log_aspect[0];
        let last = self.log_aspect[ROWS - 1];
        let x = if aspect_ratio > 0.0 {
            aspect_ratio.ln().max(first).min(last)
        } else {
            first
        };
        let i = self
            .log_aspect
            .partition_point(|&node| node <= x)
            .clamp(1, ROWS - 1)
            - 1;
        let h = self.log_aspect[i + 1] - self.log_aspect[i];
        let t = (x - self.log_aspect[i]) / h;
        let one_minus = 1.0 - t;
        let h00 = (1.0 + 2.0 * t) * one_minus * one_minus;
        let h10 = t * one_minus * one_minus * h;
        let h01 = t * t * (3.0 - 2.0 * t);
        let h11 = -t * t * one_minus * h;
        let eval = |k: usize| {
            let y = &self.log_values[k];
            let d = &self.slopes[k];
            (h00 * y[i] + h10 * d[i] + h01 * y[i + 1] + h11 * d[i + 1]).exp()
        };
        KalkerCoefficients {
            c11: eval(0),
            c22: eval(1),
            c23: eval(2),
            c33: eval(3),
        }
    }
}

/// The table as read: ln(a/b) of each row and C_ij[row][coefficient][ν column].
struct RawTable {
    log_aspect: [f64; ROWS],
    values: [[[f64; 3]; 4]; ROWS],
}

fn corrupt(line: usize, reason: impl Into<String>) -> ContactError {
    ContactError::CorruptTable {
        table: TABLE_NAME,
        line,
        reason: reason.into(),
    }
}

/// Parses `ratio_kind,g,a_over_b,C11_nu0,C11_nu025,C11_nu05,C22_…,C23_…,C33_…` rows; lines
/// starting with `#` are comments. The exact a/b is g (kind `a/b`) or 1/g (kind `b/a`).
fn parse_table(text: &str) -> Result<RawTable, ContactError> {
    let mut table = RawTable {
        log_aspect: [0.0; ROWS],
        values: [[[0.0; 3]; 4]; ROWS],
    };
    let mut row = 0;
    for (index, line) in text.lines().enumerate() {
        let line_number = index + 1;
        let line = line.trim();
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        if row == ROWS {
            return Err(corrupt(line_number, format!("more than {ROWS} data rows")));
        }
        let fields: Vec<&str> = line.split(',').map(str::trim).collect();
        if fields.len() != 15 {
            return Err(corrupt(
                line_number,
                format!("expected 15 fields, found {}", fields.len()),
            ));
        }
        let number = |k: usize| -> Result<f64, ContactError> {
            let value: f64 = fields[k]
                .parse()
                .map_err(|_| corrupt(line_number, format!("field {} is not a number", k + 1)))?;
            if value.is_finite() && value > 0.0 {
                Ok(value)
            } else {
                Err(corrupt(
                    line_number,
                    format!("field {} must be positive", k + 1),
                ))
            }
        };
        let g = number(1)?;
        let aspect = match fields[0] {
            "a/b" => g,
            "b/a" => 1.0 / g,
            other => {
                return Err(corrupt(
                    line_number,
                    format!("ratio kind {other:?} is neither \"a/b\" nor \"b/a\""),
                ))
            }
        };
        table.log_aspect[row] = aspect.ln();
        if row > 0 && table.log_aspect[row] <= table.log_aspect[row - 1] {
            return Err(corrupt(line_number, "a/b must increase from row to row"));
        }
        for coefficient in 0..4 {
            for column in 0..3 {
                table.values[row][coefficient][column] = number(3 + 3 * coefficient + column)?;
            }
        }
        row += 1;
    }
    if row != ROWS {
        return Err(corrupt(
            0,
            format!("expected {ROWS} data rows, found {row}"),
        ));
    }
    Ok(table)
}

/// Quadratic Lagrange weights at ν through [`POISSON_NODES`].
fn lagrange_weights(nu: f64) -> [f64; 3] {
    let [x0, x1, x2] = POISSON_NODES;
    [
        (nu - x1) * (nu - x2) / ((x0 - x1) * (x0 - x2)),
        (nu - x0) * (nu - x2) / ((x1 - x0) * (x1 - x2)),
        (nu - x0) * (nu - x1) / ((x2 - x0) * (x2 - x1)),
    ]
}

/// Monotone cubic Hermite slopes (Fritsch–Carlson conditions, Fritsch–Butland interior means,
/// shape-preserving three-point end slopes).
fn monotone_slopes(x: &[f64; ROWS], y: &[f64; ROWS]) -> [f64; ROWS] {
    let mut h = [0.0; ROWS - 1];
    let mut delta = [0.0; ROWS - 1];
    for k in 0..ROWS - 1 {
        h[k] = x[k + 1] - x[k];
        delta[k] = (y[k + 1] - y[k]) / h[k];
    }
    let mut slopes = [0.0; ROWS];
    for k in 1..ROWS - 1 {
        if delta[k - 1] * delta[k] > 0.0 {
            let w1 = 2.0 * h[k] + h[k - 1];
            let w2 = h[k] + 2.0 * h[k - 1];
            slopes[k] = (w1 + w2) / (w1 / delta[k - 1] + w2 / delta[k]);
        }
    }
    let end_slope = |h0: f64, h1: f64, d0: f64, d1: f64| {
        let s = ((2.0 * h0 + h1) * d0 - h0 * d1) / (h0 + h1);
        if s * d0 <= 0.0 {
            0.0
        } else if d0 * d1 < 0.0 && s.abs() > 3.0 * d0.abs() {
            3.0 * d0
        } else {
            s
        }
    };
    slopes[0] = end_slope(h[0], h[1], delta[0], delta[1]);
    slopes[ROWS - 1] = end_slope(h[ROWS - 2], h[ROWS - 3], delta[ROWS - 2], delta[ROWS - 3]);
    slopes
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn embedded_table_parses_and_spans_one_tenth_to_ten() {
        let raw = parse_table(TABLE_TEXT).expect("embedded table");
        assert!((raw.log_aspect[0].exp() - MIN_ASPECT_RATIO).abs() < 1e-14);
        assert!((raw.log_aspect[ROWS - 1].exp() - MAX_ASPECT_RATIO).abs() < 1e-12);
        assert_eq!(raw.log_aspect[9], 0.0);
    }

    #[test]
    fn lagrange_weights_sum_to_one_and_are_cardinal() {
        for &nu in &[0.0, 0.1, 0.3, 0.45] {
            let w = lagrange_weights(nu);
            assert!((w.iter().sum::<f64>() - 1.0).abs() < 1e-15);
        }
        assert_eq!(lagrange_weights(0.25), [0.0, 1.0, 0.0]);
        assert_eq!(lagrange_weights(0.0), [1.0, 0.0, 0.0]);
    }

    #[test]
    fn monotone_slopes_keep_the_sign_of_the_data() {
        let table = KalkerTable::for_poisson(0.3).expect("table");
        for k in 0..4 {
            for i in 0..ROWS - 1 {
                let d = table.log_values[k][i + 1] - table.log_values[k][i];
                assert!(table.slopes[k][i] * d >= 0.0 && table.slopes[k][i + 1] * d >= 0.0);
            }
        }
    }

    #[test]
    fn malformed_tables_are_rejected() {
        assert!(parse_table("a/b,0.1,0.1,1,2\n").is_err());
        assert!(parse_table("").is_err());
        let bad_kind = TABLE_TEXT.replacen("a/b,0.1,", "x/y,0.1,", 1);
        assert!(parse_table(&bad_kind).is_err());
    }
}
