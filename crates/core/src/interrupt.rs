//! A cancellation token shared between a long computation (time-domain integration, FE
//! eigen-solves) and whoever may stop it (the Python binding on Ctrl-C).
//!
//! The computation polls [`Interrupt::is_set`] at a bounded interval (one output sample, one
//! harmonic) and stops with [`Interrupt::error`]; it also counts finished units of work
//! ([`Interrupt::done`]) so a caller on another thread can report progress. A default token
//! is never set, so code that cannot be interrupted passes `Interrupt::default()`.

use std::fmt;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Condvar, Mutex};
use std::thread::Thread;
use std::time::Duration;

#[derive(Default)]
struct Shared {
    stop: AtomicBool,
    done: AtomicU64,
    /// A gated token: each tick wakes `waker` and waits until it acknowledges (or the token
    /// is set), so whoever watches sees every unit at its end, before the next starts.
    gate: Option<(Thread, Mutex<u64>, Condvar)>,
}

/// Clones share one flag. Not part of a computation's identity: every token compares equal,
/// so option structs that hold one keep their `PartialEq`.
#[derive(Clone, Default)]
pub struct Interrupt(Arc<Shared>);

impl Interrupt {
    /// A token whose ticks wait for [`Interrupt::ack`] from the watcher `waker` (woken at
    /// each tick): a progress hook then runs at a known unit of work, deterministically.
    pub fn gated(waker: Thread) -> Self {
        Self(Arc::new(Shared {
            gate: Some((waker, Mutex::new(0), Condvar::new())),
            ..Shared::default()
        }))
    }

    /// Ask the computation to stop at its next check.
    pub fn set(&self) {
        self.0.stop.store(true, Ordering::Relaxed);
        if let Some((_, m, c)) = &self.0.gate {
            let _guard = m.lock();
            c.notify_all();
        }
    }

    /// The watcher has seen the units up to `done` (wakes the ticks waiting for it).
    pub fn ack(&self, done: u64) {
        if let Some((_, m, c)) = &self.0.gate {
            let mut acked = m.lock().unwrap_or_else(|e| e.into_inner());
            *acked = (*acked).max(done);
            c.notify_all();
        }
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

    /// One more unit of work finished (a harmonic, a stretch of simulated time); a gated
    /// token waits here for the watcher's acknowledgement.
    pub fn tick(&self) {
        let done = self.0.done.fetch_add(1, Ordering::Relaxed) + 1;
        if let Some((waker, m, c)) = &self.0.gate {
            waker.unpark();
            let mut acked = m.lock().unwrap_or_else(|e| e.into_inner());
            while *acked < done && !self.is_set() {
                // the timeout only guards against a watcher that is gone
                acked = c
                    .wait_timeout(acked, Duration::from_millis(200))
                    .unwrap_or_else(|e| e.into_inner())
                    .0;
            }
        }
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
        write!(
            f,
            "Interrupt(set: {}, done: {})",
            self.is_set(),
            self.done()
        )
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

    #[test]
    fn a_gated_tick_waits_for_the_acknowledgement() {
        let t = Interrupt::gated(std::thread::current());
        let w = t.clone();
        let h = std::thread::spawn(move || {
            w.tick();
            w.tick();
        });
        while t.done() < 1 {
            std::thread::park_timeout(Duration::from_millis(10));
        }
        // the worker is held after its first unit until the watcher has seen it
        assert_eq!(t.done(), 1);
        t.ack(1);
        while t.done() < 2 {
            std::thread::park_timeout(Duration::from_millis(10));
        }
        t.ack(2);
        h.join().unwrap();
        assert_eq!(t.done(), 2);
    }
}
