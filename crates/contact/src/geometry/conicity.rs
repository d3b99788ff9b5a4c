//! Equivalent conicity, EN 15302.
