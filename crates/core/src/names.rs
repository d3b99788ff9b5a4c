//! The names of every enum that crosses a boundary (case files, CSV files, Python), written
//! once: `as_str` for output, [`Named::parse`] / `FromStr` for input, `NAMES` for messages.

use crate::error::{Error, Result};

/// An enum with one fixed name per variant.
pub trait Named: Sized + Copy + 'static {
    /// Every variant, in declaration order.
    const ALL: &'static [Self];
    /// The argument name used when `FromStr` reports an error.
    const WHAT: &'static str;

    fn as_str(self) -> &'static str;

    /// The variant called `value`; the error names the argument `arg` and lists the choices.
    fn parse(arg: &str, value: &str) -> Result<Self> {
        Self::ALL
            .iter()
            .copied()
            .find(|v| v.as_str() == value)
            .ok_or_else(|| {
                let names: Vec<_> = Self::ALL
                    .iter()
                    .map(|v| format!("{:?}", v.as_str()))
                    .collect();
                Error::input(
                    arg,
                    format!("must be one of {}, got {value:?}", names.join(", ")),
                )
            })
    }

    /// All names, in declaration order.
    fn names() -> Vec<&'static str> {
        Self::ALL.iter().map(|v| v.as_str()).collect()
    }
}

/// Implements [`Named`] and `FromStr` for a field-less enum: `named!(Ty, "arg", A => "a", ...)`.
#[macro_export]
macro_rules! named {
    ($ty:ty, $what:literal, $($variant:ident => $name:literal),+ $(,)?) => {
        impl $crate::names::Named for $ty {
            const ALL: &'static [Self] = &[$(<$ty>::$variant),+];
            const WHAT: &'static str = $what;
            fn as_str(self) -> &'static str {
                match self {
                    $(<$ty>::$variant => $name),+
                }
            }
        }
        impl std::str::FromStr for $ty {
            type Err = $crate::error::Error;
            fn from_str(s: &str) -> $crate::error::Result<Self> {
                <Self as $crate::names::Named>::parse(<Self as $crate::names::Named>::WHAT, s)
            }
        }
    };
}

/// Left (track `+y`) or right wheel / rail.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Side {
    Left,
    Right,
}

named!(Side, "side", Left => "left", Right => "right");

impl Side {
    pub const BOTH: [Side; 2] = [Side::Left, Side::Right];

    /// `+1` for the left side, `-1` for the right: track `y` = sign × field-positive offset.
    #[inline]
    pub fn sign(self) -> f64 {
        match self {
            Side::Left => 1.0,
            Side::Right => -1.0,
        }
    }

    #[inline]
    pub fn index(self) -> usize {
        self as usize
    }

    /// Same as [`Named::as_str`].
    pub fn name(self) -> &'static str {
        self.as_str()
    }
}

/// One of the four contact directions `[x, y, z, spin]` of the squeal model, in DOF order.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Direction {
    Longitudinal,
    Lateral,
    Normal,
    Spin,
}

named!(Direction, "directions",
    Longitudinal => "longitudinal", Lateral => "lateral", Normal => "normal", Spin => "spin");

/// The directions the paper's squeal model couples (lateral, normal, spin: docs/stability.md,
/// "Coupled directions"); the default for user cases is all four.
pub const PAPER_DIRECTIONS: [Direction; 3] =
    [Direction::Lateral, Direction::Normal, Direction::Spin];

/// The rule for the modal damping of a wheel built from a modal table (`stability::tread`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum DampingRule {
    /// The ratios stored in the table.
    Table,
    /// The paper's rule (ζ = 1e-4 for n ≥ 2, a stated low value below).
    Paper,
    /// One ratio per mode, given by the user.
    PerMode,
}

named!(DampingRule, "damping", Table => "table", Paper => "paper", PerMode => "per_mode");

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_errors_name_the_argument() {
        for d in Direction::ALL {
            assert_eq!(d.as_str().parse::<Direction>().unwrap(), *d);
        }
        assert_eq!("right".parse::<Side>().unwrap(), Side::Right);
        let e = Side::parse("squeal.wheel_side", "middle")
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("squeal.wheel_side") && e.contains("\"left\""),
            "{e}"
        );
        assert_eq!(DampingRule::names(), ["table", "paper", "per_mode"]);
    }
}
