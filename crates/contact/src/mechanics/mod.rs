//! Normal and tangential contact mechanics (Hertz, Kalker, SHE, FASTSIM, Polach,
//! friction laws, saturation creepage) and their linearisation for the squeal model.

pub mod linear;

pub use linear::LinearContact;
