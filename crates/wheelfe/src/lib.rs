//! `wheelfe`: axisymmetric Fourier finite elements for wheel modes (filled in by its issue).
