//! Where the tests find the read-only reference data (CONTACT's outputs): one rule for every
//! Rust test, the same as the pytest fixture's (`tests/conftest.py`).
//!
//! `$SQUEAL_REFERENCE` is the reference root, the folder holding `contact-benchmarks/`,
//! `contact-squeal/` and `contact-transient/`; unset, it is `../shared/reference` beside the
//! repository. Missing data is the caller's failure, never a skip: validation must run.

use std::path::PathBuf;

/// The environment variable naming the reference root.
pub const VARIABLE: &str = "SQUEAL_REFERENCE";

/// The reference root: `$SQUEAL_REFERENCE`, or `../shared/reference` beside the repository.
pub fn root() -> PathBuf {
    std::env::var_os(VARIABLE).map_or_else(
        || {
            PathBuf::from(concat!(
                env!("CARGO_MANIFEST_DIR"),
                "/../../../shared/reference"
            ))
        },
        PathBuf::from,
    )
}

/// One data set of the root, e.g. `"contact-benchmarks"` or `"contact-squeal"`.
pub fn dir(set: &str) -> PathBuf {
    root().join(set)
}

/// A file of a data set; panics naming the path and the variable if it is missing (tests only).
pub fn file(set: &str, name: &str) -> PathBuf {
    let p = dir(set).join(name);
    assert!(
        p.is_file(),
        "reference file missing: {} (set ${VARIABLE} to the reference root)",
        p.display()
    );
    p
}
