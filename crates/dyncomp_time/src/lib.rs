//! Time scales (UTC, TAI, TT, UT1) and Julian dates for dyncomp.
