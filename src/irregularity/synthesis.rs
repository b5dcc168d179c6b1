//! A deterministic realisation of a track spectrum: a sum of cosines at equally spaced
//! wavenumbers with the spectrum's amplitudes and random phases (the spectral representation
//! of Shinozuka & Jan, J. Sound Vib. 25 (1972) 111–128), sampled by one inverse FFT.
//!
//! On N samples of spacing Δs the wavenumbers are Ω_k = k·ΔΩ with ΔΩ = 2π/(N·Δs); inside the
//! wavelength band each cosine has the amplitude √(2·S(Ω_k)·ΔΩ), so that its variance S·ΔΩ is
//! the spectrum's share of that wavenumber interval, and outside it none. The phases come from
//! [`SplitMix64`] seeded with the user's seed and the component, and the FFT is the scalar
//! one of `rustfft`: the same seed gives the same track, bit for bit, on any machine and with
//! any number of threads.

use rustfft::num_complex::Complex;
use rustfft::FftPlannerScalar;

use super::spectrum::{Component, TrackSpectrum, WavelengthBand};
use crate::random::SplitMix64;

/// Largest number of samples of one synthetic component (2²², 1 048 km at 0.25 m).
pub const MAX_SAMPLES: usize = 1 << 22;

/// The seed of one component's phases: the user's seed mixed with the component, so that the
/// four components are independent realisations.
fn component_seed(seed: u64, component: Component) -> u64 {
    let index = Component::ALL
        .iter()
        .position(|c| *c == component)
        .unwrap_or(0) as u64;
    SplitMix64::new(seed ^ index.wrapping_mul(0xd1b5_4a32_d192_ed03)).next_u64()
}

/// `samples` values of `component` at spacing `step` (m), starting at distance 0.
pub fn realise(
    spectrum: TrackSpectrum,
    component: Component,
    band: WavelengthBand,
    seed: u64,
    step: f64,
    samples: usize,
) -> Result<Vec<f64>, String> {
    band.validate()?;
    if !(step.is_finite() && step > 0.0 && step <= band.shortest / 4.0) {
        return Err(format!(
            "sample spacing {step} m: it must be positive and at most a quarter of the shortest wavelength ({} m)",
            band.shortest / 4.0
        ));
    }
    if !(2..=MAX_SAMPLES).contains(&samples) {
        return Err(format!(
            "{samples} samples: a synthetic irregularity has 2 to {MAX_SAMPLES} samples"
        ));
    }
    // An even FFT length at least twice the longest wavelength, so that the band's lowest
    // wavenumbers are resolved and the realisation does not repeat within the track.
    let longest_samples = (2.0 * band.longest / step).ceil() as usize;
    let n = samples.max(longest_samples).next_power_of_two();
    let d_omega = 2.0 * std::f64::consts::PI / (n as f64 * step);
    let (low, high) = band.wavenumbers();
    let mut random = SplitMix64::new(component_seed(seed, component));
    let mut buffer = vec![Complex::new(0.0, 0.0); n];
    for (k, slot) in buffer.iter_mut().enumerate().take(n / 2).skip(1) {
        // Draw every phase, in or out of the band, so the phases do not depend on the band.
        let phase = 2.0 * std::f64::consts::PI * random.next_f64();
        let omega = k as f64 * d_omega;
        if omega < low || omega > high {
            continue;
        }
        let amplitude = (2.0 * spectrum.density(component, omega) * d_omega).sqrt();
        *slot = Complex::from_polar(amplitude, phase);
    }
    // x_j = Re Σ_k A_k e^{i(Ω_k s_j + φ_k)} with s_j = j·Δs and Ω_k s_j = 2π k j / n.
    FftPlannerScalar::new()
        .plan_fft_inverse(n)
        .process(&mut buffer);
    Ok(buffer.iter().take(samples).map(|z| z.re).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_same_seed_gives_the_same_track_and_another_seed_another() {
        let make = |seed| {
            realise(
                TrackSpectrum::GermanLowDisturbance,
                Component::Alignment,
                WavelengthBand::default(),
                seed,
                0.25,
                4000,
            )
            .unwrap()
        };
        let a = make(7);
        assert_eq!(a, make(7));
        let b = make(8);
        assert!(a.iter().zip(&b).any(|(x, y)| x != y));
    }

    #[test]
    fn bad_spacing_and_sample_counts_are_refused() {
        let run = |step, samples| {
            realise(
                TrackSpectrum::GermanLowDisturbance,
                Component::Level,
                WavelengthBand::default(),
                1,
                step,
                samples,
            )
        };
        assert!(run(1.0, 100).unwrap_err().contains("quarter"));
        assert!(run(0.25, MAX_SAMPLES + 1).unwrap_err().contains("samples"));
        assert!(run(f64::NAN, 100).is_err());
    }
}
