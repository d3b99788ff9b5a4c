//! `curving`: quasi-static steady-state curving of whole trains.
//!
//! A vehicle is data ([`spec`], [`Vehicle`]; built-ins in [`builtin`]); a [`Track`] gives the
//! curve and rails; [`solve`] finds the steady state in the curve-following frame by
//! Newton–Raphson with continuation from tangent track. Wheel/rail contact enters through
//! the [`wheelrail::WheelRailContact`] boundary (geometry, normal law, creep law pluggable).
//!
//! Errors are [`contact::Error`], shared by the whole chain.

pub mod branch;
pub mod builtin;
pub mod cone;
pub mod diagnose;
pub mod laws;
pub mod model;
pub mod newton;
pub mod patches;
pub mod pose;
pub mod profile_geometry;
pub mod secant;
pub mod solve;
pub mod spec;
pub mod strips;
pub mod track;
pub mod vehicle;
pub mod wheelrail;

pub use contact::{Error, Result};
pub use solve::{
    ContactModel, CreepModel, GeometryModel, GeometryProvider, Solution, SolveOptions, WarmStart,
    solve, solve_from,
};
pub use track::{Direction, Track};
pub use vehicle::Vehicle;
