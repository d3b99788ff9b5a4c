//! A cancellation token shared between a long computation (time-domain integration, FE
//! eigen-solves) and whoever may stop it (the Python binding on Ctrl-C).
//!
//! The computation polls [`Interrupt::is_set`] at a bounded interval (one output sample, one
//! harmonic) and stops with [`Interrupt::error`]; it also counts finished units of work
//! ([`Interrupt::done`]) so a caller on another thread can report progress. A default token
//! is never set, so code that cannot be interrupted passes `Interrupt::default()`.

use std::fmt;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

#[derive(Default)]
struct Shared {
    stop: AtomicBool,
    done: AtomicU64,
}

/// Clones share one flag. Not part of a computation's identity: every token compares equal,
/// so option structs that hold one keep their `PartialEq`.
#[derive(Clone, Default)]
pub struct Interrupt(Arc<Shared>);

impl Interrupt {
    /// Ask the computation to stop at its next check.
    pub fn set(&self) {
        self.0.stop.store(true, Ordering::Relaxed);
    }

    pub fn is_set(&self) -> bool {
        self.0.stop.load(Ordering::Relaxed)
    }

    /// `Err` (an input error named `interrupted`, which the binding turns into Python's
    /// `KeyboardInterrupt`) once the token is set.
    pub fn check(&self, what: &str) -> crate::Result<()> {
        if self.is_set() {
            Err(Self::error(what))
        } else {
            Ok(())
        }
    }

    pub fn error(what: &str) -> crate::Error {
        crate::Error::input("interrupted", format!("{what} stopped on request"))
    }

    /// One more unit of work finished (a harmonic, a stretch of simulated time).
    pub fn tick(&self) {
        self.0.done.fetch_add(1, Ordering::Relaxed);
    }

    /// Units of work finished so far.
    pub fn done(&self) -> u64 {
        self.0.done.load(Ordering::Relaxed)
    }
}

impl PartialEq for Interrupt {
    fn eq(&self, _: &Self) -> bool {
        true
    }
}

impl fmt::Debug for Interrupt {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "Interrupt(set: {}, done: {})", self.is_set(), self.done())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn clones_share_the_flag_and_the_count() {
        let a = Interrupt::default();
        let b = a.clone();
        assert!(a.check("x").is_ok());
        b.tick();
        b.set();
        assert!(a.is_set());
        assert_eq!(a.done(), 1);
        assert!(a.check("x").is_err());
    }
}
