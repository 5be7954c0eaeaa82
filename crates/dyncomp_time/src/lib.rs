//! Time scales (UTC, TAI, TT, UT1) and Julian dates for dyncomp.
//!
//! SIM_dyncomp runs with *constant* offsets (SCENARIOS.md sec. 2): TAI - UTC = 32 s,
//! UT1 - TAI = -32.469 s, TT - TAI = 32.184 s. Simulation time `t_s` is TAI-uniform
//! seconds since the epoch. Julian dates are kept in two parts ([`JulianDate`]) so that
//! the sub-microsecond resolution the Earth-orientation models need is not lost in a
//! single double near 2.45e6 days (whose resolution is 4.7e-10 d = 40 us).

use thiserror::Error;

/// Seconds per day.
pub const SEC_PER_DAY: f64 = 86400.0;
/// Julian date of J2000.0 (2000-01-01 12:00 TT).
pub const JD_J2000: f64 = 2451545.0;
/// Days per Julian century.
pub const DAYS_PER_CENTURY: f64 = 36525.0;
/// Offset of NASA's truncated Julian date: TJD = JD - 2440000.5 (JEOD, MET).
pub const TJD_OFFSET: f64 = 2440000.5;

/// Errors of the time crate.
#[derive(Debug, Error, PartialEq)]
pub enum TimeError {
    #[error(
        "invalid calendar date {year:04}-{month:02}-{day:02}: month must be 1..12 and day 1..31"
    )]
    InvalidDate { year: i32, month: i32, day: i32 },
    #[error(
        "invalid time of day {hour:02}:{minute:02}:{sec}: hour must be 0..23, minute 0..59, \
         seconds in [0, 61)"
    )]
    InvalidTimeOfDay { hour: i32, minute: i32, sec: f64 },
    #[error("time offset {name} = {value} is not finite")]
    NonFiniteOffset { name: &'static str, value: f64 },
}

/// A two-part Julian date: the instant is `day + frac` days. `day` carries the large,
/// integer-ish part (a calendar-day boundary, x.5), `frac` the small remainder.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JulianDate {
    pub day: f64,
    pub frac: f64,
}

impl JulianDate {
    /// A two-part date from its parts.
    pub fn new(day: f64, frac: f64) -> Self {
        Self { day, frac }
    }

    /// The Julian date as one double (loses ~1e-10 d; use the parts where precision matters).
    pub fn jd(&self) -> f64 {
        self.day + self.frac
    }

    /// This date shifted by `dt_s` seconds (added to the small part).
    pub fn add_seconds(&self, dt_s: f64) -> Self {
        Self {
            day: self.day,
            frac: self.frac + dt_s / SEC_PER_DAY,
        }
    }

    /// Days since J2000.0 (JD 2451545.0), formed without cancellation: (day - J2000) + frac.
    pub fn days_since_j2000(&self) -> f64 {
        (self.day - JD_J2000) + self.frac
    }

    /// Julian centuries since J2000.0.
    pub fn centuries_since_j2000(&self) -> f64 {
        self.days_since_j2000() / DAYS_PER_CENTURY
    }

    /// Truncated Julian date JD - 2440000.5 in one double (JEOD/MET convention).
    pub fn tjd(&self) -> f64 {
        (self.day - TJD_OFFSET) + self.frac
    }
}

/// Julian date at 0h of a proleptic-Gregorian calendar day (integer arithmetic; Fliegel &
/// Van Flandern 1968, Comm. ACM 11, 657), as JD = JDN - 0.5.
fn jd_at_0h(year: i32, month: i32, day: i32) -> f64 {
    let (y, m, d) = (year as i64, month as i64, day as i64);
    let a = (m - 14) / 12; // -1 for Jan/Feb, 0 otherwise (truncating division)
    let jdn = (1461 * (y + 4800 + a)) / 4 + (367 * (m - 2 - 12 * a)) / 12
        - (3 * ((y + 4900 + a) / 100)) / 4
        + d
        - 32075;
    jdn as f64 - 0.5
}

/// Two-part Julian date of a proleptic-Gregorian calendar date and time of day
/// (Fliegel & Van Flandern 1968 day number); `day` = JD at 0h, `frac` = time of day.
/// No range checks (out-of-range fields roll over arithmetically); see [`try_jd_from_calendar`].
pub fn jd_from_calendar(
    year: i32,
    month: i32,
    day: i32,
    hour: i32,
    minute: i32,
    sec: f64,
) -> JulianDate {
    let frac = (hour as f64 * 3600.0 + minute as f64 * 60.0 + sec) / SEC_PER_DAY;
    JulianDate::new(jd_at_0h(year, month, day), frac)
}

/// [`jd_from_calendar`] with range checks on every field.
pub fn try_jd_from_calendar(
    year: i32,
    month: i32,
    day: i32,
    hour: i32,
    minute: i32,
    sec: f64,
) -> Result<JulianDate, TimeError> {
    if !(1..=12).contains(&month) || !(1..=31).contains(&day) {
        return Err(TimeError::InvalidDate { year, month, day });
    }
    if !(0..=23).contains(&hour) || !(0..=59).contains(&minute) || !(0.0..61.0).contains(&sec) {
        return Err(TimeError::InvalidTimeOfDay { hour, minute, sec });
    }
    Ok(jd_from_calendar(year, month, day, hour, minute, sec))
}

/// The run's time scales: fixed offsets from a UTC calendar epoch (SCENARIOS.md sec. 2).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TimeModel {
    /// UTC Julian date of t = 0.
    pub epoch_utc: JulianDate,
    /// TAI - UTC [s].
    pub tai_minus_utc_s: f64,
    /// UT1 - TAI [s].
    pub ut1_minus_tai_s: f64,
    /// TT - TAI [s].
    pub tt_minus_tai_s: f64,
}

impl TimeModel {
    /// From the contract's TimeConfig numbers: epoch [Y, M, D, h, m] + seconds (UTC) and offsets.
    /// No checks; see [`TimeModel::try_new`].
    pub fn new(
        epoch_utc_ymdhm: [i32; 5],
        epoch_utc_sec: f64,
        tai_minus_utc_s: f64,
        ut1_minus_tai_s: f64,
        tt_minus_tai_s: f64,
    ) -> Self {
        let [y, mo, d, h, mi] = epoch_utc_ymdhm;
        Self {
            epoch_utc: jd_from_calendar(y, mo, d, h, mi, epoch_utc_sec),
            tai_minus_utc_s,
            ut1_minus_tai_s,
            tt_minus_tai_s,
        }
    }

    /// [`TimeModel::new`] with the calendar fields and offsets validated.
    pub fn try_new(
        epoch_utc_ymdhm: [i32; 5],
        epoch_utc_sec: f64,
        tai_minus_utc_s: f64,
        ut1_minus_tai_s: f64,
        tt_minus_tai_s: f64,
    ) -> Result<Self, TimeError> {
        for (name, value) in [
            ("tai_minus_utc_s", tai_minus_utc_s),
            ("ut1_minus_tai_s", ut1_minus_tai_s),
            ("tt_minus_tai_s", tt_minus_tai_s),
            ("epoch_utc_sec", epoch_utc_sec),
        ] {
            if !value.is_finite() {
                return Err(TimeError::NonFiniteOffset { name, value });
            }
        }
        let [y, mo, d, h, mi] = epoch_utc_ymdhm;
        try_jd_from_calendar(y, mo, d, h, mi, epoch_utc_sec)?;
        Ok(Self::new(
            epoch_utc_ymdhm,
            epoch_utc_sec,
            tai_minus_utc_s,
            ut1_minus_tai_s,
            tt_minus_tai_s,
        ))
    }

    /// SIM_dyncomp's configuration: 2007-11-20 00:00:00 UTC, TAI-UTC 32 s, UT1-TAI -32.469 s,
    /// TT-TAI 32.184 s (SCENARIOS.md sec. 2).
    pub fn sim_dyncomp() -> Self {
        Self {
            epoch_utc: JulianDate::new(2454424.5, 0.0),
            tai_minus_utc_s: 32.0,
            ut1_minus_tai_s: -32.469,
            tt_minus_tai_s: 32.184,
        }
    }

    /// UTC Julian date at simulation time `t_s` (constant TAI - UTC: no leap second in a run).
    pub fn jd_utc(&self, t_s: f64) -> JulianDate {
        self.epoch_utc.add_seconds(t_s)
    }

    /// TAI Julian date at `t_s`.
    pub fn jd_tai(&self, t_s: f64) -> JulianDate {
        self.epoch_utc.add_seconds(t_s + self.tai_minus_utc_s)
    }

    /// TT Julian date at `t_s` (TT = TAI + 32.184 s).
    pub fn jd_tt(&self, t_s: f64) -> JulianDate {
        self.epoch_utc
            .add_seconds(t_s + (self.tai_minus_utc_s + self.tt_minus_tai_s))
    }

    /// UT1 Julian date at `t_s` (UT1 = TAI + (UT1 - TAI)).
    pub fn jd_ut1(&self, t_s: f64) -> JulianDate {
        self.epoch_utc
            .add_seconds(t_s + (self.tai_minus_utc_s + self.ut1_minus_tai_s))
    }

    /// Truncated Julian date of UTC, JD - 2440000.5 (what MET takes).
    pub fn tjt_utc(&self, t_s: f64) -> f64 {
        self.jd_utc(t_s).tjd()
    }

    /// Julian centuries of TT since J2000.0: (JD_TT - 2451545) / 36525.
    pub fn centuries_tt(&self, t_s: f64) -> f64 {
        self.jd_tt(t_s).centuries_since_j2000()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn calendar_known_dates() {
        // J2000.0 = 2000-01-01 12:00 -> JD 2451545.0 (IAU definition).
        let j = jd_from_calendar(2000, 1, 1, 12, 0, 0.0);
        println!("J2000 jd = {}", j.jd());
        assert_eq!(j.jd(), 2451545.0);
        // TJD epoch 1968-05-24 00:00 -> JD 2440000.5 (NASA truncated JD definition).
        let e = jd_from_calendar(1968, 5, 24, 0, 0, 0.0);
        assert_eq!(e.jd(), 2440000.5);
        // MJD epoch 1858-11-17 0h -> JD 2400000.5.
        assert_eq!(jd_from_calendar(1858, 11, 17, 0, 0, 0.0).jd(), 2400000.5);
        // Proleptic Gregorian: 1582-10-15 = JD 2299160.5 (first Gregorian day).
        assert_eq!(jd_from_calendar(1582, 10, 15, 0, 0, 0.0).jd(), 2299160.5);
        // Leap-year handling: 2000-03-01 is 60 days after 2000-01-01.
        let d = jd_from_calendar(2000, 3, 1, 0, 0, 0.0).day
            - jd_from_calendar(2000, 1, 1, 0, 0, 0.0).day;
        assert_eq!(d, 60.0);
        let d = jd_from_calendar(1900, 3, 1, 0, 0, 0.0).day
            - jd_from_calendar(1900, 1, 1, 0, 0, 0.0).day;
        assert_eq!(d, 59.0);
        assert!(try_jd_from_calendar(2007, 13, 1, 0, 0, 0.0).is_err());
        assert!(TimeModel::try_new([2007, 11, 20, 0, 0], 0.0, f64::NAN, 0.0, 0.0).is_err());
    }

    #[test]
    fn sim_dyncomp_start_values() {
        // SCENARIOS.md sec. 2 table (computed there from the offsets, 9 decimals).
        let tm = TimeModel::try_new([2007, 11, 20, 0, 0], 0.0, 32.0, -32.469, 32.184).unwrap();
        assert_eq!(tm, TimeModel::sim_dyncomp());
        let cases = [
            (tm.jd_utc(0.0).tjd(), 14424.000000000),
            (tm.jd_tai(0.0).tjd(), 14424.000370370),
            (tm.jd_tt(0.0).tjd(), 14424.000742870),
            (tm.jd_ut1(0.0).tjd(), 14423.999994572),
        ];
        for (got, want) in cases {
            println!(
                "tjd {got:.12} want {want:.9} err {:.2e}",
                (got - want).abs()
            );
            assert!((got - want).abs() < 5.1e-10);
        }
        let tc = tm.centuries_tt(0.0);
        println!(
            "T_TT(0) = {tc:.12} (spec 0.0788364338), err {:.2e}",
            (tc - 0.0788364338).abs()
        );
        assert!((tc - 0.0788364338).abs() < 1e-10);
        assert!((tm.tjt_utc(0.0) - 14424.0).abs() < 1e-12);
        let dt = (tm.jd_tt(3600.0).frac - tm.jd_tt(0.0).frac) * SEC_PER_DAY;
        println!("one hour in TT frac: {dt} s");
        assert!((dt - 3600.0).abs() < 1e-9);
    }
}
