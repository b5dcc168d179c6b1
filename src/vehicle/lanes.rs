//! Four `f64` lanes in one AVX register: the arithmetic of the wheelsets' normal-force
//! iterations run side by side (`wheelset::solve_all`), one wheelset per lane.
//!
//! Every operation here is the IEEE operation the scalar code performs, lane by lane (add,
//! subtract, multiply, divide, square root, negation and absolute value by the sign bit, and
//! selections by ordered comparisons), so that each lane's result is the scalar code's bit for
//! bit. The functions need AVX2 and FMA (`#[target_feature]`): they can only be called from
//! code compiled for them, which `VehicleModel` enters only where the processor has both.

use std::arch::x86_64::{
    __m256d, _mm256_add_pd, _mm256_and_pd, _mm256_andnot_pd, _mm256_blendv_pd, _mm256_castsi256_pd,
    _mm256_cmp_pd, _mm256_div_pd, _mm256_max_pd, _mm256_min_pd, _mm256_movemask_pd, _mm256_mul_pd,
    _mm256_or_pd, _mm256_set1_pd, _mm256_setr_epi64x, _mm256_setr_pd, _mm256_sqrt_pd,
    _mm256_sub_pd, _mm256_xor_pd, _CMP_EQ_OQ, _CMP_GE_OQ, _CMP_GT_OQ, _CMP_LE_OQ, _CMP_LT_OQ,
    _CMP_UNORD_Q,
};

/// Number of lanes.
pub(crate) const LANES: usize = 4;

/// Four `f64` values.
#[derive(Debug, Clone, Copy)]
pub(crate) struct F64x4(__m256d);

/// A lane-wise condition (all bits set where it holds), from the comparisons of [`F64x4`].
#[derive(Debug, Clone, Copy)]
pub(crate) struct Mask(__m256d);

impl F64x4 {
    /// The lanes `values`.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn new(values: [f64; LANES]) -> Self {
        Self(_mm256_setr_pd(values[0], values[1], values[2], values[3]))
    }

    /// `value` in every lane.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn splat(value: f64) -> Self {
        Self(_mm256_set1_pd(value))
    }

    /// The lanes as an array.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn to_array(self) -> [f64; LANES] {
        // SAFETY: `__m256d` is four `f64` in lane order, with no invalid bit patterns.
        unsafe { std::mem::transmute::<__m256d, [f64; LANES]>(self.0) }
    }

    /// `self + other`.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn add(self, other: Self) -> Self {
        Self(_mm256_add_pd(self.0, other.0))
    }

    /// `self − other`.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn sub(self, other: Self) -> Self {
        Self(_mm256_sub_pd(self.0, other.0))
    }

    /// `self · other`.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn mul(self, other: Self) -> Self {
        Self(_mm256_mul_pd(self.0, other.0))
    }

    /// `self / other`.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn div(self, other: Self) -> Self {
        Self(_mm256_div_pd(self.0, other.0))
    }

    /// `√self` (correctly rounded, as `f64::sqrt`).
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn sqrt(self) -> Self {
        Self(_mm256_sqrt_pd(self.0))
    }

    /// `−self` (the sign bit flipped, as the scalar negation).
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn neg(self) -> Self {
        Self(_mm256_xor_pd(self.0, _mm256_set1_pd(-0.0)))
    }

    /// `|self|` (the sign bit cleared, as `f64::abs`).
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn abs(self) -> Self {
        Self(_mm256_andnot_pd(_mm256_set1_pd(-0.0), self.0))
    }

    /// `self.min(bound)` lane by lane, as `f64::min` for a `bound` that is not NaN: a NaN lane
    /// gives `bound` (the instruction returns its second operand where either is NaN).
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn min_with(self, bound: f64) -> Self {
        Self(_mm256_min_pd(self.0, _mm256_set1_pd(bound)))
    }

    /// `self.max(other)` lane by lane, as `f64::max` for values that are not zeros of opposite
    /// signs: where one of the two is NaN, the other.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn max_as_f64(self, other: Self) -> Self {
        // The instruction gives its second operand where either is NaN.
        other
            .is_nan()
            .select(self, Self(_mm256_max_pd(self.0, other.0)))
    }

    /// `self.min(other)` lane by lane, as `f64::min` for values that are not zeros of opposite
    /// signs: where one of the two is NaN, the other.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn min_as_f64(self, other: Self) -> Self {
        other
            .is_nan()
            .select(self, Self(_mm256_min_pd(self.0, other.0)))
    }

    /// `self < other` (false where either is NaN).
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn less(self, other: Self) -> Mask {
        Mask(_mm256_cmp_pd::<_CMP_LT_OQ>(self.0, other.0))
    }

    /// `f64::is_nan` lane by lane.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn is_nan(self) -> Mask {
        Mask(_mm256_cmp_pd::<_CMP_UNORD_Q>(self.0, self.0))
    }

    /// `f64::is_finite` lane by lane.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn is_finite(self) -> Mask {
        self.abs().less(Self::splat(f64::INFINITY))
    }

    /// `self > other` (false where either is NaN).
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn greater(self, other: Self) -> Mask {
        Mask(_mm256_cmp_pd::<_CMP_GT_OQ>(self.0, other.0))
    }

    /// `self ≤ other` (false where either is NaN).
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn at_most(self, other: Self) -> Mask {
        Mask(_mm256_cmp_pd::<_CMP_LE_OQ>(self.0, other.0))
    }

    /// `self == other` (false where either is NaN).
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn equal(self, other: Self) -> Mask {
        Mask(_mm256_cmp_pd::<_CMP_EQ_OQ>(self.0, other.0))
    }

    /// `f64::is_normal` lane by lane: finite, not zero and not subnormal.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn is_normal(self) -> Mask {
        let magnitude = self.abs().0;
        Mask(_mm256_and_pd(
            _mm256_cmp_pd::<_CMP_GE_OQ>(magnitude, _mm256_set1_pd(f64::MIN_POSITIVE)),
            _mm256_cmp_pd::<_CMP_LT_OQ>(magnitude, _mm256_set1_pd(f64::INFINITY)),
        ))
    }
}

impl Mask {
    /// The conditions `holds`, one per lane.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn from_array(holds: [bool; LANES]) -> Self {
        let bits = holds.map(|h| -i64::from(h));
        Self(_mm256_castsi256_pd(_mm256_setr_epi64x(
            bits[0], bits[1], bits[2], bits[3],
        )))
    }

    /// The condition of each lane.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn to_array(self) -> [bool; LANES] {
        let bits = _mm256_movemask_pd(self.0);
        [0, 1, 2, 3].map(|lane| bits & (1 << lane) != 0)
    }

    /// Whether it holds in any lane.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn any(self) -> bool {
        _mm256_movemask_pd(self.0) != 0
    }

    /// Where `self` holds `when_true`, elsewhere `when_false`.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn select(self, when_true: F64x4, when_false: F64x4) -> F64x4 {
        F64x4(_mm256_blendv_pd(when_false.0, when_true.0, self.0))
    }

    /// Where both hold.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn and(self, other: Self) -> Self {
        Self(_mm256_and_pd(self.0, other.0))
    }

    /// Where either holds.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn or(self, other: Self) -> Self {
        Self(_mm256_or_pd(self.0, other.0))
    }

    /// Where `self` holds and `other` does not.
    #[inline]
    #[target_feature(enable = "avx2,fma")]
    pub(crate) fn and_not(self, other: Self) -> Self {
        Self(_mm256_andnot_pd(other.0, self.0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vehicle::instruction_set::InstructionSet;

    /// Values that meet every edge of the operations: signed zeros, subnormals, the limits of
    /// the normal range, infinities and NaN.
    const EDGES: [f64; 12] = [
        0.0,
        -0.0,
        1e-310,
        -2.2e-308,
        f64::MIN_POSITIVE,
        1.0,
        -3.0,
        3.0,
        1e300,
        f64::INFINITY,
        f64::NEG_INFINITY,
        f64::NAN,
    ];

    #[target_feature(enable = "avx2,fma")]
    fn check_against_scalar() {
        let bits = |x: [f64; LANES]| x.map(f64::to_bits);
        for (i, &a) in EDGES.iter().enumerate() {
            let others = [0, 1, 2, 3].map(|k| EDGES[(i + 3 * k + 1) % EDGES.len()]);
            let x = F64x4::new([a; LANES]);
            let y = F64x4::new(others);
            let scalar = |f: fn(f64, f64) -> f64| others.map(|b| f(a, b));
            assert_eq!(bits(x.add(y).to_array()), bits(scalar(|a, b| a + b)));
            assert_eq!(bits(x.sub(y).to_array()), bits(scalar(|a, b| a - b)));
            assert_eq!(bits(x.mul(y).to_array()), bits(scalar(|a, b| a * b)));
            assert_eq!(bits(x.div(y).to_array()), bits(scalar(|a, b| a / b)));
            let (sqrt, neg, abs) = (y.sqrt(), y.neg(), y.abs());
            assert_eq!(bits(sqrt.to_array()), bits(others.map(f64::sqrt)));
            assert_eq!(bits(neg.to_array()), bits(others.map(|b| -b)));
            assert_eq!(bits(abs.to_array()), bits(others.map(f64::abs)));
            assert_eq!(
                bits(y.min_with(1e3).to_array()),
                bits(others.map(|b| b.min(1e3)))
            );
            // f64::max and f64::min, where neither pair is zeros of opposite signs.
            if !(a == 0.0 && others.contains(&0.0)) {
                assert_eq!(
                    bits(x.max_as_f64(y).to_array()),
                    bits(others.map(|b| a.max(b)))
                );
                assert_eq!(
                    bits(x.min_as_f64(y).to_array()),
                    bits(others.map(|b| a.min(b)))
                );
                assert_eq!(
                    bits(y.max_as_f64(x).to_array()),
                    bits(others.map(|b| b.max(a)))
                );
            }
            let pick = |mask: Mask| mask.select(F64x4::splat(1.0), F64x4::splat(2.0)).to_array();
            let expect = |f: fn(f64, f64) -> bool| others.map(|b| if f(a, b) { 1.0 } else { 2.0 });
            assert_eq!(pick(x.greater(y)), expect(|a, b| a > b));
            assert_eq!(pick(x.at_most(y)), expect(|a, b| a <= b));
            assert_eq!(pick(x.equal(y)), expect(|a, b| a == b));
            assert_eq!(pick(x.less(y)), expect(|a, b| a < b));
            assert_eq!(y.is_nan().to_array(), others.map(f64::is_nan));
            assert_eq!(y.is_finite().to_array(), others.map(f64::is_finite));
            let holds = others.map(|b| b > 0.5);
            let mask = Mask::from_array(holds);
            assert_eq!(mask.to_array(), holds);
            assert_eq!(mask.any(), holds.contains(&true));
            let less = x.less(y).to_array();
            let either: [bool; LANES] = std::array::from_fn(|l| holds[l] || less[l]);
            let only: [bool; LANES] = std::array::from_fn(|l| holds[l] && !less[l]);
            assert_eq!(mask.or(x.less(y)).to_array(), either);
            assert_eq!(mask.and_not(x.less(y)).to_array(), only);
            let normal = others.map(|b| if b.is_normal() { 1.0 } else { 2.0 });
            assert_eq!(pick(y.is_normal()), normal);
            let both = x.greater(y).and(y.is_normal());
            assert_eq!(
                pick(both),
                others.map(|b| if a > b && b.is_normal() { 1.0 } else { 2.0 })
            );
        }
    }

    /// Each lane operation is the scalar operation bit for bit, at every edge value.
    #[test]
    fn the_lane_operations_are_the_scalar_ones_bit_for_bit() {
        if let InstructionSet::Avx2Fma(_) = InstructionSet::detect() {
            // SAFETY: the processor has AVX2 and FMA (the proof above).
            unsafe { check_against_scalar() }
        }
    }
}
