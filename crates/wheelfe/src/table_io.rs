//! Modal-table cache files: a self-describing CSV, one row per (mode, point).
//!
//! ```text
//! # squeal wheel modal table v1
//! mode,n,family,type,nodal_circles,frequency_hz,damping,point,y_m,r_m,u_x,u_y,u_z,rot_x,rot_y,rot_z
//! 0,0,axisymmetric,axial,0,316.25,0.001,0,-0.04,0.4392,0,-0.0123,...
//! ```
//! * `family`: `axisymmetric` (n = 0), `cos`, `sin`; `type`: `axial`, `radial`,
//!   `circumferential`.
//! * Shapes in 1/√kg and rad/(m·√kg), frame and normalisation of `stability::modal`.
//! * Modes are numbered 0.. in file order; each mode lists every point 0.. in the same order
//!   with the same `(y, r)`. Lines starting with `#` are comments.
//!
//! Numbers are written in Rust's shortest round-trip form, so a read gives back exactly
//! the table that was written.

use crate::{Error, Result};
use stability::modal::{ModalTable, Mode, ModeFamily, ModeType, TreadPoint};
use std::fmt::Write as _;
use std::path::Path;

pub const MAGIC: &str = "# squeal wheel modal table v1";
pub const HEADER: &str = "mode,n,family,type,nodal_circles,frequency_hz,damping,point,y_m,r_m,u_x,u_y,u_z,rot_x,rot_y,rot_z";

fn family_name(f: ModeFamily) -> &'static str {
    match f {
        ModeFamily::Axisymmetric => "axisymmetric",
        ModeFamily::Cos => "cos",
        ModeFamily::Sin => "sin",
    }
}

fn type_name(t: ModeType) -> &'static str {
    match t {
        ModeType::Axial => "axial",
        ModeType::Radial => "radial",
        ModeType::Circumferential => "circumferential",
    }
}

/// The table as CSV text.
pub fn to_csv(table: &ModalTable) -> String {
    let mut s = String::new();
    let _ = writeln!(s, "{MAGIC}");
    let _ = writeln!(s, "{HEADER}");
    for (i, (m, shapes)) in table.modes.iter().zip(&table.shapes).enumerate() {
        for (j, (p, sh)) in table.points.iter().zip(shapes).enumerate() {
            let _ = write!(
                s,
                "{i},{},{},{},{},{},{},{j},{},{}",
                m.nodal_diameters,
                family_name(m.family),
                type_name(m.kind),
                m.nodal_circles,
                m.frequency,
                m.damping,
                p.y,
                p.r
            );
            for v in sh {
                let _ = write!(s, ",{v}");
            }
            s.push('\n');
        }
    }
    s
}

/// Write the table to `path`.
pub fn write_csv(table: &ModalTable, path: &Path) -> Result<()> {
    std::fs::write(path, to_csv(table))
        .map_err(|e| Error::input("path", format!("cannot write {}: {e}", path.display())))
}

/// Read a table written by [`write_csv`].
pub fn read_csv(path: &Path) -> Result<ModalTable> {
    let text = std::fs::read_to_string(path).map_err(|e| Error::Parse {
        file: path.to_path_buf(),
        line: 0,
        reason: format!("cannot read: {e}"),
    })?;
    from_csv(&text, path)
}

/// Parse CSV text; `file` names the source in errors.
pub fn from_csv(text: &str, file: &Path) -> Result<ModalTable> {
    let err = |line: usize, reason: String| Error::Parse {
        file: file.to_path_buf(),
        line,
        reason,
    };
    let mut lines = text.lines().enumerate().map(|(i, l)| (i + 1, l.trim()));
    match lines.next() {
        Some((_, l)) if l == MAGIC => {}
        _ => {
            return Err(err(
                1,
                format!("not a modal table: first line must be `{MAGIC}`"),
            ));
        }
    }
    let mut header_seen = false;
    let mut modes: Vec<Mode> = Vec::new();
    let mut shapes: Vec<Vec<[f64; 6]>> = Vec::new();
    let mut points: Vec<TreadPoint> = Vec::new();
    for (ln, line) in lines {
        if line.is_empty() || line.starts_with('#') {
            continue;
        }
        if !header_seen {
            if line != HEADER {
                return Err(err(ln, format!("expected the header `{HEADER}`")));
            }
            header_seen = true;
            continue;
        }
        let f: Vec<&str> = line.split(',').map(str::trim).collect();
        if f.len() != 16 {
            return Err(err(ln, format!("expected 16 fields, found {}", f.len())));
        }
        let int = |k: usize, what: &str| -> Result<u32> {
            f[k].parse::<u32>().map_err(|_| {
                err(
                    ln,
                    format!("{what} `{}` is not a non-negative integer", f[k]),
                )
            })
        };
        let num = |k: usize, what: &str| -> Result<f64> {
            match f[k].parse::<f64>() {
                Ok(v) if v.is_finite() => Ok(v),
                _ => Err(err(ln, format!("{what} `{}` is not a finite number", f[k]))),
            }
        };
        let (mode_idx, point_idx) = (int(0, "mode")? as usize, int(7, "point")? as usize);
        let family = match f[2] {
            "axisymmetric" => ModeFamily::Axisymmetric,
            "cos" => ModeFamily::Cos,
            "sin" => ModeFamily::Sin,
            other => return Err(err(ln, format!("unknown family `{other}`"))),
        };
        let kind = match f[3] {
            "axial" => ModeType::Axial,
            "radial" => ModeType::Radial,
            "circumferential" => ModeType::Circumferential,
            other => return Err(err(ln, format!("unknown type `{other}`"))),
        };
        let mode = Mode {
            frequency: num(5, "frequency_hz")?,
            damping: num(6, "damping")?,
            nodal_diameters: int(1, "n")?,
            nodal_circles: int(4, "nodal_circles")?,
            family,
            kind,
        };
        if mode.frequency < 0.0 || mode.damping < 0.0 {
            return Err(err(ln, "frequency and damping must be >= 0".into()));
        }
        if (mode.nodal_diameters == 0) != (family == ModeFamily::Axisymmetric) {
            return Err(err(
                ln,
                "family `axisymmetric` goes with n = 0 and only with it".into(),
            ));
        }
        let point = TreadPoint {
            y: num(8, "y_m")?,
            r: num(9, "r_m")?,
        };
        let mut sh = [0.0; 6];
        for (c, v) in sh.iter_mut().enumerate() {
            *v = num(10 + c, "shape value")?;
        }
        if point_idx == 0 {
            if mode_idx != modes.len() {
                return Err(err(
                    ln,
                    format!("expected mode {}, found {mode_idx}", modes.len()),
                ));
            }
            if let Some(prev) = shapes.last()
                && prev.len() != points.len()
            {
                return Err(err(
                    ln,
                    format!(
                        "mode {} lists {} points, not {}",
                        modes.len() - 1,
                        prev.len(),
                        points.len()
                    ),
                ));
            }
            modes.push(mode);
            shapes.push(Vec::new());
        } else if modes.is_empty()
            || mode_idx + 1 != modes.len()
            || mode != *modes.last().unwrap_or(&mode)
        {
            return Err(err(
                ln,
                format!("row of mode {mode_idx} does not continue the previous mode"),
            ));
        }
        let row = shapes.last_mut().expect("pushed above");
        if point_idx != row.len() {
            return Err(err(
                ln,
                format!("expected point {}, found {point_idx}", row.len()),
            ));
        }
        if modes.len() == 1 {
            points.push(point);
        } else if points.get(point_idx) != Some(&point) {
            return Err(err(
                ln,
                format!("point {point_idx} differs from the first mode's"),
            ));
        }
        row.push(sh);
    }
    let last_line = text.lines().count();
    if !header_seen || modes.is_empty() {
        return Err(err(last_line, "no modes".into()));
    }
    if shapes.last().is_some_and(|s| s.len() != points.len()) {
        return Err(err(
            last_line,
            "the last mode lists fewer points than the first".into(),
        ));
    }
    Ok(ModalTable {
        modes,
        points,
        shapes,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> ModalTable {
        let mode = |n, family, f: f64| Mode {
            frequency: f,
            damping: 1e-4,
            nodal_diameters: n,
            nodal_circles: 0,
            family,
            kind: ModeType::Axial,
        };
        ModalTable {
            modes: vec![
                mode(0, ModeFamily::Axisymmetric, 316.25),
                mode(2, ModeFamily::Cos, 1234.5678901234),
            ],
            points: vec![
                TreadPoint { y: -0.01, r: 0.43 },
                TreadPoint { y: 0.0, r: 0.43 },
            ],
            shapes: vec![
                vec![[0.1, -0.2, 0.3, 1.0 / 3.0, 0.0, -1e-300]; 2],
                vec![[1.0, 2.0, 3.0, 4.0, 5.0, 6.0], [0.0; 6]],
            ],
        }
    }

    #[test]
    fn round_trip_is_exact() {
        let t = sample();
        let back = from_csv(&to_csv(&t), Path::new("mem.csv")).unwrap();
        assert_eq!(back, t);
    }

    #[test]
    fn bad_files_name_file_and_line() {
        let text = to_csv(&sample());
        let broken = text.replacen("axial", "sideways", 1);
        match from_csv(&broken, Path::new("t.csv")) {
            Err(Error::Parse { file, line, .. }) => {
                assert_eq!(file, Path::new("t.csv"));
                assert_eq!(line, 3);
            }
            other => panic!("{other:?}"),
        }
        let truncated: String = text.lines().take(5).map(|l| format!("{l}\n")).collect();
        assert!(matches!(
            from_csv(&truncated, Path::new("t.csv")),
            Err(Error::Parse { .. })
        ));
        assert!(matches!(
            from_csv("hello", Path::new("t.csv")),
            Err(Error::Parse { line: 1, .. })
        ));
        assert!(matches!(
            read_csv(Path::new("/nonexistent/x.csv")),
            Err(Error::Parse { line: 0, .. })
        ));
    }
}
