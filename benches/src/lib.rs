//! Benchmarks live in `benches/benches/*.rs`; run them with `cargo bench` at the workspace root.
