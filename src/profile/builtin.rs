//! Profiles shipped with railhunt, embedded from `resources/` at compile time (so they work
//! from any directory) and parsed when called.
//!
//! * S1002 wheel (UIC 510-2 / EN 13715) and UIC60 (60E1) rail canted 1:40: the Manchester
//!   contact benchmark profiles `MBench_S1002_v3.prw` / `MBench_UIC60_v3.prr` as shipped with
//!   the open-source CONTACT program (Apache-2.0, see `resources/profiles/`).
//! * LMA wheel (TB/T 449), the wheel of the paper's LMA/UIC60 pair: the analytic section table
//!   `lma_analytic_sections.txt` (arcs and lines, see `resources/profiles/LMA-SOURCE.md`),
//!   evaluated exactly ([`crate::profile::analytic`]).
//! * EN 15302 Annex D reference wheels R-UIC519-A/B/H/I and rail S-UIC519-A
//!   (MIT, see `resources/en15302/`).
//!
//! The functions return `Result` so that callers propagate errors instead of unwrapping; the
//! embedded files are known to parse (checked by the unit tests of this module).

use super::{
    parse_analytic_sections, parse_simpack, parse_yz_table_mm, Profile, ProfileError, ProfileKind,
};

const S1002_PRW: &str = include_str!("../../resources/profiles/MBench_S1002_v3.prw");
const LMA_SECTIONS: &str = include_str!("../../resources/profiles/lma_analytic_sections.txt");
const UIC60_PRR: &str = include_str!("../../resources/profiles/MBench_UIC60_v3.prr");
const R_UIC519_A: &str = include_str!("../../resources/en15302/RUIC519A.dat");
const R_UIC519_B: &str = include_str!("../../resources/en15302/RUIC519B.dat");
const R_UIC519_H: &str = include_str!("../../resources/en15302/RUIC519H.dat");
const R_UIC519_I: &str = include_str!("../../resources/en15302/RUIC519I.dat");
const S_UIC519_A: &str = include_str!("../../resources/en15302/SUIC519A.dat");

/// Gives a parsed builtin profile its standard label and kind.
fn labelled(mut profile: Profile, label: &str, kind: ProfileKind) -> Profile {
    profile.name = label.to_string();
    profile.kind = Some(kind);
    profile
}

/// The S1002 wheel profile (UIC 510-2 / EN 13715), named `"S1002"`.
///
/// From `MBench_S1002_v3.prw` (399 points, y from -69.6 to +60 mm after the file's
/// `mirror.y = 1`). `y` is the S1002 coordinate S from the tape circle (y = 0), positive
/// towards the outer face, the flange at negative `y` (tip at y = -55 mm, 28 mm below the
/// tape circle, `z` upward).
pub fn s1002_wheel() -> Result<Profile, ProfileError> {
    let profile = parse_simpack(S1002_PRW, "resources/profiles/MBench_S1002_v3.prw")?;
    Ok(labelled(profile, "S1002", ProfileKind::Wheel))
}

/// The LMA wheel profile (TB/T 449), named `"LMA"`, from its ten analytic sections
/// (`lma_analytic_sections.txt`): arcs of R 25, 12, 15, 14, 90, 450 mm and lines of 70°, 1:40,
/// 1:15 and 45°, `y` from -70 mm (flange back) to +65 mm, in the S1002 frame: tape circle at
/// y = 0, flange at negative `y` (tip at y = -54 mm, 28 mm below the tape circle, `z` upward).
/// [`Profile::analytic`] gives the sections for exact evaluation.
pub fn lma_wheel() -> Result<Profile, ProfileError> {
    let profile =
        parse_analytic_sections(LMA_SECTIONS, "resources/profiles/lma_analytic_sections.txt")?;
    Ok(labelled(profile, "LMA", ProfileKind::Wheel))
}

/// The UIC60 (60E1) rail profile, already canted 1:40 in the file, named `"UIC60 1:40"`.
///
/// From `MBench_UIC60_v3.prr` (495 points, y from -43.7 to +30.6 mm in the benchmark's own
/// lateral origin, top of rail at z = 0, `z` upward). The head is the R300/R80/R13 arcs of
/// 60E1 (EN 13674-1), 72 mm wide; the cant tilts the crown so that its highest point lies at
/// y = -0.18 mm.
pub fn uic60_rail_1in40() -> Result<Profile, ProfileError> {
    let profile = parse_simpack(UIC60_PRR, "resources/profiles/MBench_UIC60_v3.prr")?;
    Ok(labelled(profile, "UIC60 1:40", ProfileKind::Rail))
}

/// The four reference wheel profiles of EN 15302 Annex D.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum En15302Wheel {
    /// R-UIC519-A (`RUIC519A.dat`).
    A,
    /// R-UIC519-B (`RUIC519B.dat`).
    B,
    /// R-UIC519-H (`RUIC519H.dat`).
    H,
    /// R-UIC519-I (`RUIC519I.dat`).
    I,
}

impl En15302Wheel {
    /// All four reference wheels, in the order of EN 15302 Annex E cases E1-E4.
    pub const ALL: [En15302Wheel; 4] = [
        En15302Wheel::A,
        En15302Wheel::B,
        En15302Wheel::H,
        En15302Wheel::I,
    ];

    /// The wheel for its letter `A`, `B`, `H` or `I` (either case).
    pub fn from_letter(letter: char) -> Result<En15302Wheel, ProfileError> {
        match letter.to_ascii_uppercase() {
            'A' => Ok(En15302Wheel::A),
            'B' => Ok(En15302Wheel::B),
            'H' => Ok(En15302Wheel::H),
            'I' => Ok(En15302Wheel::I),
            _ => Err(ProfileError::new(
                "EN 15302 Annex D",
                None,
                format!(
                    "there is no reference wheel '{}'; allowed letters: A, B, H, I",
                    letter.escape_debug()
                ),
            )),
        }
    }

    /// The standard's name, e.g. `"R-UIC519-A"`.
    pub fn label(self) -> &'static str {
        match self {
            En15302Wheel::A => "R-UIC519-A",
            En15302Wheel::B => "R-UIC519-B",
            En15302Wheel::H => "R-UIC519-H",
            En15302Wheel::I => "R-UIC519-I",
        }
    }
}

/// An EN 15302 Annex D reference wheel profile, named by [`En15302Wheel::label`].
///
/// 1001 points, y from -70 to +65 mm, in the S1002-like frame: tape circle at y = 0, flange at
/// negative `y` (tip at y = -55 mm, z = -28 mm), `z` upward.
pub fn en15302_wheel(wheel: En15302Wheel) -> Result<Profile, ProfileError> {
    let (text, file) = match wheel {
        En15302Wheel::A => (R_UIC519_A, "RUIC519A.dat"),
        En15302Wheel::B => (R_UIC519_B, "RUIC519B.dat"),
        En15302Wheel::H => (R_UIC519_H, "RUIC519H.dat"),
        En15302Wheel::I => (R_UIC519_I, "RUIC519I.dat"),
    };
    let profile = parse_yz_table_mm(text, &format!("resources/en15302/{file}"))?;
    Ok(labelled(profile, wheel.label(), ProfileKind::Wheel))
}

/// The EN 15302 Annex D reference rail profile S-UIC519-A, named `"S-UIC519-A"`.
///
/// 1001 points, y from -32.5 to +39 mm, `z` upward with the head top near z = 0.
pub fn en15302_rail_s_uic519a() -> Result<Profile, ProfileError> {
    let profile = parse_yz_table_mm(S_UIC519_A, "resources/en15302/SUIC519A.dat")?;
    Ok(labelled(profile, "S-UIC519-A", ProfileKind::Rail))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_builtin_parses() {
        let s1002 = s1002_wheel().unwrap();
        assert_eq!(s1002.name(), "S1002");
        assert_eq!(s1002.kind(), Some(ProfileKind::Wheel));
        assert_eq!(s1002.y().len(), 399);
        let lma = lma_wheel().unwrap();
        assert_eq!(lma.name(), "LMA");
        assert_eq!(lma.kind(), Some(ProfileKind::Wheel));
        assert_eq!(lma.analytic().unwrap().sections().len(), 10);
        let uic60 = uic60_rail_1in40().unwrap();
        assert_eq!(uic60.kind(), Some(ProfileKind::Rail));
        assert_eq!(uic60.y().len(), 495);
        for wheel in En15302Wheel::ALL {
            let profile = en15302_wheel(wheel).unwrap();
            assert_eq!(profile.name(), wheel.label());
            assert_eq!(profile.y().len(), 1001);
        }
        let rail = en15302_rail_s_uic519a().unwrap();
        assert_eq!(rail.kind(), Some(ProfileKind::Rail));
        assert_eq!(rail.y().len(), 1001);
    }

    #[test]
    fn letters_map_to_wheels() {
        assert_eq!(En15302Wheel::from_letter('h').unwrap(), En15302Wheel::H);
        let err = En15302Wheel::from_letter('C').unwrap_err();
        assert!(err.to_string().contains("allowed letters: A, B, H, I"));
    }
}
