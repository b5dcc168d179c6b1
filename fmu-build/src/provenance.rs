//! The date written as `generationDateAndTime` into the packaged `modelDescription.xml`: a
//! property of the sources, not of the moment of packaging, so that the same sources give the
//! same archive byte for byte.
//!
//! In this order: `SOURCE_DATE_EPOCH` (seconds since 1970, the reproducible-builds convention,
//! for a build from a source archive), else the committer date of the checked-out commit
//! (`git log -1 --format=%cI`), else none (the attribute is optional in FMI 2.0 and is then
//! left out, with a note on standard error).

use std::path::Path;
use std::process::Command;

/// The generation date for the sources in `root`, as xs:dateTime, or `None`.
pub fn generation_date(root: &Path) -> Result<Option<String>, String> {
    if let Some(epoch) = std::env::var_os("SOURCE_DATE_EPOCH") {
        let text = epoch.to_string_lossy();
        let seconds: i64 = text.trim().parse().map_err(|_| {
            format!("SOURCE_DATE_EPOCH = '{text}' is not a whole number of seconds since 1970")
        })?;
        return Ok(Some(utc_date_time(seconds)));
    }
    let committed = Command::new("git")
        .args(["log", "-1", "--format=%cI"])
        .current_dir(root)
        .output()
        .ok()
        .filter(|output| output.status.success())
        .map(|output| String::from_utf8_lossy(&output.stdout).trim().to_string())
        .filter(|date| !date.is_empty());
    if committed.is_none() {
        eprintln!(
            "fmu-build: no git commit and no SOURCE_DATE_EPOCH: modelDescription.xml gets no generationDateAndTime"
        );
    }
    Ok(committed)
}

/// `seconds` since 1970-01-01T00:00:00Z as `YYYY-MM-DDThh:mm:ssZ` (proleptic Gregorian
/// calendar; days to civil date after the era/day-of-era decomposition, 400-year eras of
/// 146 097 days starting on 1 March).
fn utc_date_time(seconds: i64) -> String {
    let days = seconds.div_euclid(86_400);
    let second_of_day = seconds.rem_euclid(86_400);
    let shifted = days + 719_468; // days from 0000-03-01 to 1970-01-01
    let era = shifted.div_euclid(146_097);
    let day_of_era = shifted.rem_euclid(146_097);
    let year_of_era =
        (day_of_era - day_of_era / 1_460 + day_of_era / 36_524 - day_of_era / 146_096) / 365;
    let day_of_year = day_of_era - (365 * year_of_era + year_of_era / 4 - year_of_era / 100);
    let month_from_march = (5 * day_of_year + 2) / 153;
    let day = day_of_year - (153 * month_from_march + 2) / 5 + 1;
    let month = if month_from_march < 10 {
        month_from_march + 3
    } else {
        month_from_march - 9
    };
    let year = year_of_era + era * 400 + i64::from(month <= 2);
    format!(
        "{year:04}-{month:02}-{day:02}T{:02}:{:02}:{:02}Z",
        second_of_day / 3_600,
        second_of_day % 3_600 / 60,
        second_of_day % 60
    )
}

#[cfg(test)]
mod tests {
    use super::utc_date_time;

    #[test]
    fn epoch_seconds_become_the_utc_calendar_date() {
        assert_eq!(utc_date_time(0), "1970-01-01T00:00:00Z");
        assert_eq!(utc_date_time(951_782_400), "2000-02-29T00:00:00Z");
        assert_eq!(utc_date_time(1_709_251_199), "2024-02-29T23:59:59Z");
        assert_eq!(utc_date_time(-1), "1969-12-31T23:59:59Z");
        assert_eq!(utc_date_time(4_107_542_400), "2100-03-01T00:00:00Z");
    }
}
