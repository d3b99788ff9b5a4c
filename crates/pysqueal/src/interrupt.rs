//! Ctrl-C for long native calls: the work runs with the GIL released while Python's signals
//! are checked at a bounded interval, and a hook (`progress`, for a progress bar or a test)
//! sees each finished unit of work. Whatever the hook or the signal check raises (e.g.
//! `KeyboardInterrupt`) stops the work at its next check and is raised from the call.

use crate::error::{BindError, BindResult, guarded};
use pyo3::prelude::*;
use squeal_core::Interrupt;
use std::time::{Duration, Instant};

/// Wall-clock interval between two checks of Python's signals (the 1 s of Ctrl-C, with room).
pub const POLL: Duration = Duration::from_millis(50);

/// Run `f` on a worker thread (it polls `token` and ticks it per unit of work) while this
/// thread checks the signals every [`POLL`] and calls `hook(done)` when `token.done()` grows.
/// For work that runs on other threads (rayon), where the signal check cannot be inline.
/// `token` should be [`Interrupt::gated`] on this thread when there is a hook: each unit then
/// waits for the hook, which so runs at a known unit of work.
pub fn watched<T, F>(
    py: Python<'_>,
    token: &Interrupt,
    hook: Option<&Py<PyAny>>,
    f: F,
) -> PyResult<T>
where
    T: Send,
    F: FnOnce() -> BindResult<T> + Send,
{
    let main = std::thread::current();
    std::thread::scope(|s| {
        let worker = s.spawn(move || {
            let r = guarded(f);
            main.unpark();
            r
        });
        let mut failure: Option<PyErr> = None;
        let mut seen = 0;
        while !worker.is_finished() {
            py.detach(|| std::thread::park_timeout(POLL));
            if failure.is_some() {
                continue; // stopping: wait for the worker's next check
            }
            let mut check = py.check_signals();
            let done = token.done();
            if check.is_ok() && done > seen {
                seen = done;
                if let Some(h) = hook {
                    check = h.call1(py, (done,)).map(|_| ());
                }
            }
            if let Err(e) = check {
                token.set();
                failure = Some(e);
            } else {
                token.ack(done);
            }
        }
        let r = worker
            .join()
            .unwrap_or_else(|_| Err(BindError::Panic("worker thread".into())));
        if failure.is_none() && r.is_ok() && token.done() > seen {
            // the last units finished between two polls: the bar reaches its end
            if let Some(h) = hook {
                failure = h.call1(py, (token.done(),)).err();
            }
        }
        match failure {
            Some(e) => Err(e),
            None => r.map_err(PyErr::from),
        }
    })
}

/// The token of a watched call: gated on this thread when a hook will watch it.
pub fn token(hooked: bool) -> Interrupt {
    if hooked {
        Interrupt::gated(std::thread::current())
    } else {
        Interrupt::default()
    }
}

/// A monitor for work that runs on this thread with the GIL released: called at a bounded
/// interval of work with the progress `x`, it checks the signals every [`POLL`] and calls
/// `hook(x)` at each of `milestones` evenly spaced values of `x` up to `end`.
pub struct Inline<'a> {
    hook: Option<&'a Py<PyAny>>,
    last: Instant,
    next: f64,
    step: f64,
    pub failure: Option<PyErr>,
}

impl<'a> Inline<'a> {
    pub fn new(hook: Option<&'a Py<PyAny>>, end: f64, milestones: u32) -> Self {
        let step = end / f64::from(milestones.max(1));
        Self {
            hook,
            last: Instant::now(),
            next: step,
            step,
            failure: None,
        }
    }

    /// `false` to stop (the error is kept in `failure`).
    pub fn check(&mut self, x: f64) -> bool {
        let milestone = self.hook.is_some() && x >= self.next * (1.0 - 1e-12);
        if !milestone && self.last.elapsed() < POLL {
            return true;
        }
        self.last = Instant::now();
        let r = Python::attach(|py| {
            py.check_signals()?;
            if milestone {
                while self.next <= x * (1.0 + 1e-12) {
                    self.next += self.step;
                }
                if let Some(h) = self.hook {
                    h.call1(py, (x,))?;
                }
            }
            Ok::<(), PyErr>(())
        });
        match r {
            Ok(()) => true,
            Err(e) => {
                self.failure = Some(e);
                false
            }
        }
    }
}
