//! Interpolating cubic splines (not-a-knot end conditions), used for the profile curves and for
//! the tabulated contact functions of the equations of motion (paper §3: "we compute the
//! wheel-rail profile at discrete data points and calculate the contact parameters using spline
//! interpolation").
//!
//! The construction follows the classical tridiagonal formulation for the knot slopes
//! (de Boor, *A Practical Guide to Splines*, 2001, ch. IV); with fewer than four points the
//! not-a-knot condition is undefined and a natural spline (zero end curvature) is used instead.

use std::fmt;

/// Why a spline could not be built.
#[derive(Debug, Clone, PartialEq)]
pub enum SplineError {
    /// Fewer than two knots.
    TooFewPoints(usize),
    /// The abscissae and ordinates have different lengths.
    LengthMismatch { knots: usize, values: usize },
    /// Knot `index` does not lie strictly above knot `index - 1`.
    NotIncreasing { index: usize },
    /// A knot or value is NaN or infinite.
    NotFinite { index: usize },
}

impl fmt::Display for SplineError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SplineError::TooFewPoints(n) => {
                write!(f, "a spline needs at least 2 points, {n} given")
            }
            SplineError::LengthMismatch { knots, values } => {
                write!(f, "{knots} abscissae but {values} values")
            }
            SplineError::NotIncreasing { index } => write!(
                f,
                "abscissa {index} is not strictly greater than abscissa {}",
                index - 1
            ),
            SplineError::NotFinite { index } => write!(f, "point {index} is NaN or infinite"),
        }
    }
}

impl std::error::Error for SplineError {}

/// A C² piecewise cubic through the points `(x_i, y_i)`, stored as polynomial coefficients per
/// interval: on `[x_i, x_{i+1}]`, `s(x) = c0 + c1·t + c2·t² + c3·t³` with `t = x − x_i`.
#[derive(Debug, Clone)]
pub struct CubicSpline {
    knots: Vec<f64>,
    coefficients: Vec<[f64; 4]>,
}

impl CubicSpline {
    /// Builds the interpolating spline; `x` must be strictly increasing and finite.
    pub fn new(x: &[f64], y: &[f64]) -> Result<Self, SplineError> {
        let slopes = knot_slopes(x, y)?;
        let coefficients = (0..x.len() - 1)
            .map(|i| {
                hermite_coefficients(x[i + 1] - x[i], y[i], y[i + 1], slopes[i], slopes[i + 1])
            })
            .collect();
        Ok(CubicSpline {
            knots: x.to_vec(),
            coefficients,
        })
    }

    /// The knots (abscissae) of the spline.
    pub fn knots(&self) -> &[f64] {
        &self.knots
    }

    /// The first and last knot.
    pub fn domain(&self) -> (f64, f64) {
        (self.knots[0], self.knots[self.knots.len() - 1])
    }

    /// The polynomial coefficients of every interval (see the type's documentation).
    pub fn coefficients(&self) -> &[[f64; 4]] {
        &self.coefficients
    }

    /// Index of the interval that holds `x` (clamped to the first or last interval outside).
    pub fn interval(&self, x: f64) -> usize {
        let n = self.coefficients.len();
        match self.knots.partition_point(|&k| k <= x) {
            0 => 0,
            i if i > n => n - 1,
            i => i - 1,
        }
    }

    /// As [`CubicSpline::interval`], walking from the interval `hint` (fast when successive
    /// look-ups move little, as in a sequential scan).
    #[inline]
    pub fn interval_near(&self, hint: usize, x: f64) -> usize {
        let last = self.coefficients.len() - 1;
        let mut i = hint.min(last);
        while i < last && self.knots[i + 1] <= x {
            i += 1;
        }
        while i > 0 && self.knots[i] > x {
            i -= 1;
        }
        i
    }

    /// Value, first and second derivative at `x` (the end polynomials extend outside the knots;
    /// callers that must not extrapolate check [`CubicSpline::domain`] first).
    pub fn evaluate(&self, x: f64) -> [f64; 3] {
        self.evaluate_in(self.interval(x), x)
    }

    /// As [`CubicSpline::evaluate`] on a known interval (for sequential scans).
    pub fn evaluate_in(&self, interval: usize, x: f64) -> [f64; 3] {
        let [c0, c1, c2, c3] = self.coefficients[interval];
        let t = x - self.knots[interval];
        [
            c0 + t * (c1 + t * (c2 + t * c3)),
            c1 + t * (2.0 * c2 + t * 3.0 * c3),
            2.0 * c2 + 6.0 * c3 * t,
        ]
    }

    /// Value at `x`.
    pub fn value(&self, x: f64) -> f64 {
        self.evaluate(x)[0]
    }

    /// Value at `x` on a known interval (for sequential scans).
    #[inline]
    pub fn value_in(&self, interval: usize, x: f64) -> f64 {
        let [c0, c1, c2, c3] = self.coefficients[interval];
        let t = x - self.knots[interval];
        c0 + t * (c1 + t * (c2 + t * c3))
    }
}

/// The cubic `[c0, c1, c2, c3]` (coefficients of `t⁰ … t³`) at offset `t` from its interval's
/// start, by Horner's scheme.
#[inline(always)]
pub fn cubic([c0, c1, c2, c3]: [f64; 4], t: f64) -> f64 {
    c0 + t * (c1 + t * (c2 + t * c3))
}

/// The cubic `[c0, c1, c2, c3]` at offset `t` with its first and second derivatives in `t`:
/// what the right-hand side evaluates of the contact table's and the irregularity's
/// polynomials.
#[inline(always)]
pub fn cubic_with_derivatives(coefficients: [f64; 4], t: f64) -> [f64; 3] {
    let [_, c1, c2, c3] = coefficients;
    [
        cubic(coefficients, t),
        c1 + t * (2.0 * c2 + 3.0 * t * c3),
        2.0 * c2 + 6.0 * t * c3,
    ]
}

/// Coefficients of the cubic Hermite polynomial on an interval of width `h` with end values
/// `y0, y1` and end slopes `m0, m1`.
fn hermite_coefficients(h: f64, y0: f64, y1: f64, m0: f64, m1: f64) -> [f64; 4] {
    let secant = (y1 - y0) / h;
    [
        y0,
        m0,
        (3.0 * secant - 2.0 * m0 - m1) / h,
        (m0 + m1 - 2.0 * secant) / (h * h),
    ]
}

/// The knot slopes of the C² interpolant: the tridiagonal system of continuity of the second
/// derivative at interior knots, closed by not-a-knot conditions (natural ends below 4 points).
fn knot_slopes(x: &[f64], y: &[f64]) -> Result<Vec<f64>, SplineError> {
    let n = x.len();
    if n != y.len() {
        return Err(SplineError::LengthMismatch {
            knots: n,
            values: y.len(),
        });
    }
    if n < 2 {
        return Err(SplineError::TooFewPoints(n));
    }
    for i in 0..n {
        if !x[i].is_finite() || !y[i].is_finite() {
            return Err(SplineError::NotFinite { index: i });
        }
        if i > 0 && x[i] <= x[i - 1] {
            return Err(SplineError::NotIncreasing { index: i });
        }
    }
    if n == 2 {
        let s = (y[1] - y[0]) / (x[1] - x[0]);
        return Ok(vec![s, s]);
    }
    let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
    let d: Vec<f64> = (0..n - 1).map(|i| (y[i + 1] - y[i]) / h[i]).collect();
    // Rows: sub[i]·m[i-1] + diag[i]·m[i] + sup[i]·m[i+1] = rhs[i].
    let mut sub = vec![0.0; n];
    let mut diag = vec![0.0; n];
    let mut sup = vec![0.0; n];
    let mut rhs = vec![0.0; n];
    for i in 1..n - 1 {
        sub[i] = h[i];
        diag[i] = 2.0 * (h[i - 1] + h[i]);
        sup[i] = h[i - 1];
        rhs[i] = 3.0 * (h[i] * d[i - 1] + h[i - 1] * d[i]);
    }
    if n == 3 {
        // Natural ends: s''(x0) = 0 and s''(x_{n-1}) = 0.
        diag[0] = 2.0;
        sup[0] = 1.0;
        rhs[0] = 3.0 * d[0];
        sub[n - 1] = 1.0;
        diag[n - 1] = 2.0;
        rhs[n - 1] = 3.0 * d[n - 2];
    } else {
        // Not-a-knot: the third derivative is continuous at x1 and x_{n-2} (de Boor, ch. IV).
        diag[0] = h[1];
        sup[0] = h[0] + h[1];
        rhs[0] = ((h[0] + 2.0 * sup[0]) * h[1] * d[0] + h[0] * h[0] * d[1]) / sup[0];
        let (a, b) = (h[n - 2], h[n - 3]);
        sub[n - 1] = a + b;
        diag[n - 1] = b;
        rhs[n - 1] = (a * a * d[n - 3] + (2.0 * (a + b) + a) * b * d[n - 2]) / (a + b);
    }
    Ok(solve_tridiagonal(&sub, &diag, &sup, &rhs))
}

/// Thomas algorithm for a diagonally dominant tridiagonal system.
fn solve_tridiagonal(sub: &[f64], diag: &[f64], sup: &[f64], rhs: &[f64]) -> Vec<f64> {
    let n = diag.len();
    let mut c = vec![0.0; n];
    let mut d = vec![0.0; n];
    c[0] = sup[0] / diag[0];
    d[0] = rhs[0] / diag[0];
    for i in 1..n {
        let denominator = diag[i] - sub[i] * c[i - 1];
        c[i] = sup[i] / denominator;
        d[i] = (rhs[i] - sub[i] * d[i - 1]) / denominator;
    }
    let mut m = vec![0.0; n];
    m[n - 1] = d[n - 1];
    for i in (0..n - 1).rev() {
        m[i] = d[i] - c[i] * m[i + 1];
    }
    m
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reproduces_a_cubic_exactly_with_not_a_knot_ends() {
        let x: Vec<f64> = [0.0, 0.3, 0.7, 1.2, 1.6, 2.5].to_vec();
        let f = |t: f64| 1.0 - 2.0 * t + 0.5 * t * t - 0.3 * t * t * t;
        let y: Vec<f64> = x.iter().map(|&t| f(t)).collect();
        let s = CubicSpline::new(&x, &y).unwrap();
        for i in 0..=50 {
            let t = 2.5 * i as f64 / 50.0;
            let [v, d1, d2] = s.evaluate(t);
            assert!((v - f(t)).abs() < 1e-12, "value at {t}");
            assert!(
                (d1 - (-2.0 + t - 0.9 * t * t)).abs() < 1e-11,
                "slope at {t}"
            );
            assert!((d2 - (1.0 - 1.8 * t)).abs() < 1e-10, "curvature at {t}");
        }
    }

    #[test]
    fn converges_to_a_smooth_function_at_fourth_order() {
        let error = |n: usize| {
            let x: Vec<f64> = (0..=n).map(|i| i as f64 / n as f64 * 3.0).collect();
            let y: Vec<f64> = x.iter().map(|t| t.sin()).collect();
            let s = CubicSpline::new(&x, &y).unwrap();
            // The same 64 relative positions in every interval, so that the maximum is
            // sampled alike on both meshes.
            (0..n * 64)
                .map(|i| {
                    let t = 3.0 * (i as f64 + 0.5) / (n * 64) as f64;
                    (s.value(t) - t.sin()).abs()
                })
                .fold(0.0, f64::max)
        };
        // h⁴: halving the step divides the error by 16, approached from above as the end
        // intervals' share of the error (not-a-knot) settles (21.5 at 20 → 40 intervals).
        let ratio = error(80) / error(160);
        assert!(ratio > 14.0 && ratio < 20.0, "error ratio {ratio}");
    }

    #[test]
    fn rejects_bad_knots() {
        assert_eq!(
            CubicSpline::new(&[0.0, 1.0, 1.0], &[0.0; 3]).unwrap_err(),
            SplineError::NotIncreasing { index: 2 }
        );
        assert_eq!(
            CubicSpline::new(&[0.0], &[0.0]).unwrap_err(),
            SplineError::TooFewPoints(1)
        );
        assert!(matches!(
            CubicSpline::new(&[0.0, f64::NAN], &[0.0, 1.0]),
            Err(SplineError::NotFinite { index: 1 })
        ));
    }

    #[test]
    fn walking_interval_search_agrees_with_bisection() {
        let x: Vec<f64> = (0..40).map(|i| (i as f64).powf(1.3)).collect();
        let s = CubicSpline::new(&x, &x).unwrap();
        let mut hint = 0;
        for k in -20..1300 {
            let t = 0.1 * k as f64 - 3.0;
            hint = s.interval_near(hint, t);
            assert_eq!(hint, s.interval(t), "at {t}");
            assert_eq!(s.interval_near(39, t), s.interval(t));
        }
    }

    #[test]
    fn three_points_give_a_natural_spline() {
        let s = CubicSpline::new(&[0.0, 1.0, 2.0], &[0.0, 1.0, 0.0]).unwrap();
        assert!(s.evaluate(0.0)[2].abs() < 1e-12);
        assert!(s.evaluate(2.0)[2].abs() < 1e-12);
        assert!((s.value(1.0) - 1.0).abs() < 1e-14);
    }
}
