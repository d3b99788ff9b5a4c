//! Built-in vehicles, embedded TOML files documented in place (sources and assumptions).

use crate::vehicle::Vehicle;
use contact::{Error, Result};

const FILES: &[(&str, &str)] = &[
    ("x60", include_str!("vehicles/x60.toml")),
    ("manchester-v1", include_str!("vehicles/manchester-v1.toml")),
    ("wheelset", include_str!("vehicles/wheelset.toml")),
    ("bogie", include_str!("vehicles/bogie.toml")),
];

/// Names of the built-in vehicles.
pub fn names() -> Vec<&'static str> {
    FILES.iter().map(|(n, _)| *n).collect()
}

/// The TOML text of a built-in vehicle.
pub fn text(name: &str) -> Result<&'static str> {
    FILES
        .iter()
        .find(|(n, _)| *n == name)
        .map(|(_, t)| *t)
        .ok_or_else(|| {
            Error::input(
                "name",
                format!(
                    "unknown built-in vehicle {name:?} (known: {})",
                    names().join(", ")
                ),
            )
        })
}

/// Parse a built-in vehicle.
pub fn vehicle(name: &str) -> Result<Vehicle> {
    Vehicle::from_toml_str(text(name)?, &format!("builtin:{name}"))
}
