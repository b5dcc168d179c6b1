//! Which instructions the right-hand side runs with: the target's baseline, or AVX2 and FMA
//! where the processor has them (detected at run time, so that the portable build runs on any
//! x86-64 processor and is fast on current ones).

/// The instructions the right-hand side is compiled for, chosen when the model is built from
/// what the processor offers. Both give the same results bit for bit: they execute the same
/// IEEE operations in the same order (the compiler never fuses `a·b + c` on its own, and
/// `f64::mul_add` is exactly rounded either way). With AVX2 the four wheelsets' normal-force
/// iterations run in the lanes of one register (`crate::vehicle::lanes`), each lane doing what
/// the scalar code does for its wheelset; elsewhere the wider, three-operand encoding only
/// makes the same operations cheaper.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum InstructionSet {
    /// The target's baseline (SSE2 on x86-64).
    Baseline,
    /// x86-64 with AVX2 and FMA, with the proof that the processor has them.
    #[cfg(target_arch = "x86_64")]
    Avx2Fma(Avx2FmaPresent),
}

/// Proof that the processor has AVX2 and FMA: only [`InstructionSet::detect`] makes one (the
/// field is private), so code holding an [`InstructionSet::Avx2Fma`] may run the functions
/// compiled for them.
#[cfg(target_arch = "x86_64")]
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Avx2FmaPresent(());

impl InstructionSet {
    /// Its name in reports (`railhunt bench`).
    pub fn name(self) -> &'static str {
        match self {
            Self::Baseline => "baseline",
            #[cfg(target_arch = "x86_64")]
            Self::Avx2Fma(_) => "avx2+fma",
        }
    }

    /// The best set this processor runs.
    pub fn detect() -> Self {
        #[cfg(target_arch = "x86_64")]
        if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma")
        {
            return Self::Avx2Fma(Avx2FmaPresent(()));
        }
        Self::Baseline
    }
}
