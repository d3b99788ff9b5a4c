//! `curving`: quasi-static steady-state curving of whole trains (filled in by its issue).
