//! Integration tests of fuzzymap-calibrate (one binary).

mod calibration;
