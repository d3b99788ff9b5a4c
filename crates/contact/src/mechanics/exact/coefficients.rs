//! Kalker's linear creep coefficients from the exact solver's linear limit (placeholder,
//! filled below).
pub fn exact_creep_coefficients() {}
