//! Profile readers on the Manchester benchmark files and on bad input.

use contact::Error;
use contact::profiles::readers::{self, Format};
use contact::profiles::{Kind, Profile};
use std::path::{Path, PathBuf};

/// The reference data (`squeal_core::reference`, as the pytest fixture). Missing data fails
/// the test: validation must run.
fn reference(name: &str) -> PathBuf {
    squeal_core::reference::file("contact-benchmarks", name)
}

/// Largest |height difference| over a grid inside `[lo, hi]`.
fn max_diff(a: &Profile, b: &Profile, lo: f64, hi: f64) -> (f64, f64) {
    (0..=2000)
        .map(|i| lo + (hi - lo) * i as f64 / 2000.0)
        .map(|y| ((a.height(y) - b.height(y)).abs(), y))
        .fold((0.0, 0.0), |m, v| if v.0 > m.0 { v } else { m })
}

#[test]
fn prw_is_the_analytic_s1002() {
    let p = Profile::read(&reference("MBench_S1002_v3.prw"), None, 0.0, 0.0).unwrap();
    assert_eq!(p.kind(), Kind::Wheel);
    let s = Profile::s1002();
    // The file samples S1002 with 8 digits: every stored point lies on the analytic curve
    // to the rounding of the file (< 1e-7 mm relative to 70 mm, i.e. ~1e-8 m).
    let (y, z) = p.points();
    for (&yi, &zi) in y.iter().zip(z) {
        assert!(
            (zi - s.height(yi)).abs() < 2e-8,
            "point ({yi}, {zi}) vs {}",
            s.height(yi)
        );
    }
    // Between the points the spline follows the function: on the tread and flank the
    // interpolation error of a cubic spline at 0.4-2 mm spacing stays below 1 µm.
    let (d, at) = max_diff(&p, &s, -0.065, 0.059);
    assert!(
        d < 1e-6,
        "spline off the analytic S1002 by {d} m at y = {at}"
    );
    // Only at the flange back, where the analytic tangent turns vertical, does it reach 10 µm.
    assert!(max_diff(&p, &s, -0.069, -0.065).0 < 10e-6);
    // Slopes agree too (the contact angle comes from them): within 1e-3 on the tread.
    for yi in [-0.03, -0.01, 0.0, 0.01, 0.03] {
        assert!((p.eval(yi).unwrap().dz - s.eval(yi).unwrap().dz).abs() < 1e-3);
    }
}

#[test]
fn prr_and_ban_uncanted_are_the_analytic_60e1() {
    let cant = (1.0_f64 / 40.0).atan();
    let r = Profile::rail_60e1();
    for name in ["MBench_UIC60_v3.prr", "MBench_UIC60_v3.ban"] {
        let p = Profile::read(&reference(name), None, cant, 0.0).unwrap();
        assert_eq!(p.kind(), Kind::Rail);
        // The files are canted 1:40 with the origin at the highest point; un-canted and
        // re-referenced to the crown top they must give the 60E1 head. On the R300 crown
        // they do to 0.1 µm. Beyond it the benchmark's "UIC60 v3" has its R300/R80 tangent
        // point at |y| = 10.5 mm where EN 13674-1 has 20.456/2 = 10.228 mm (a circle fit of
        // the file gives the R80 centre at (±7.70, -80.135) mm): the R80 and R13 parts sit
        // up to 41 µm higher. That is a property of the data, so the bound is 45 µm there.
        let (d, at) = max_diff(&p, &r, -0.0102, 0.0102);
        assert!(d < 1e-7, "{name}: crown off 60E1 by {d} m at y = {at}");
        let (d, at) = max_diff(&p, &r, -0.0355, 0.0355);
        assert!(d < 45e-6, "{name}: off 60E1 by {d} m at y = {at}");
        // The file is symmetric about the recovered centreline (the cant was removed right).
        let (lo, hi) = p.domain();
        assert!((lo + hi).abs() < 0.6e-3, "asymmetric domain {lo} {hi}");
        for y in [0.005, 0.015, 0.025, 0.033] {
            assert!((p.height(y) - p.height(-y)).abs() < 1e-6);
        }
    }
}

fn parse_err(text: &str, format: Format, kind: Option<Kind>) -> (usize, String) {
    match Profile::parse(Path::new("bad.file"), text, format, kind, 0.0) {
        Err(Error::Parse { file, line, reason }) => {
            assert_eq!(file, Path::new("bad.file"));
            (line, reason)
        }
        other => panic!("expected a parse error, got {other:?}"),
    }
}

#[test]
fn bad_input_names_file_and_line() {
    let w = Some(Kind::Wheel);
    assert_eq!(parse_err("", Format::Csv, w).0, 0);
    assert_eq!(parse_err("y,z\n0,0\n1,x\n", Format::Csv, w).0, 3);
    assert_eq!(parse_err("0,0\n1,nan\n", Format::Csv, w).0, 2);
    assert_eq!(parse_err("0,0\n1,1\n2,2\n", Format::Csv, w).0, 3);
    assert_eq!(parse_err("0,0\n1,1\n0.5,2\n3,3\n", Format::Csv, w).0, 3);
    let (line, why) = parse_err("0,0\n1,1\n1,1\n3,3\n4,4\n", Format::Csv, w);
    assert_eq!(line, 3);
    assert!(why.contains("duplicated"));
    assert!(
        parse_err("0,0\n1,1\n2,2\n3,3\n", Format::Csv, None)
            .1
            .contains("kind")
    );
    let prr = "point.begin\n0 0\n1 1\n2 x\n";
    assert_eq!(parse_err(prr, Format::Simpack, None).0, 4);
    assert!(
        parse_err("point.begin\n0 0\n1 1\n2 2\n3 3\n", Format::Simpack, None)
            .1
            .contains("point.end")
    );
    assert_eq!(
        parse_err("Key=1\n1 2\n\"2 3\n\"abc\n", Format::MiniProf, None).0,
        4
    );
    // A good CSV, with header and comments, reads.
    let p = Profile::parse(
        Path::new("ok.csv"),
        "# c\ny;z\n0;0\n0.001;1e-5\n0.002;2e-5\n0.003;3e-5\n",
        Format::Csv,
        w,
        0.0,
    )
    .unwrap();
    // A straight line is reproduced exactly by the natural spline.
    assert!((p.height(0.0015) - 1.5e-5).abs() < 1e-15);
}

#[test]
fn missing_file_is_an_io_error_naming_it() {
    // An unreadable file is `Io` (malformed content is `Parse`, with its line).
    let e = Profile::read(Path::new("/nonexistent/x.prw"), None, 0.0, 0.0).unwrap_err();
    assert!(
        matches!(&e, Error::Io { file, .. } if file.ends_with("x.prw")),
        "{e}"
    );
    let e = Profile::read(Path::new("x.unknown"), None, 0.0, 0.0).unwrap_err();
    assert!(e.to_string().contains("x.unknown"));
}

mod fuzz {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        #![proptest_config(ProptestConfig { cases: 400, .. ProptestConfig::default() })]
        /// No byte string makes any reader panic: it parses or returns an error.
        #[test]
        fn readers_never_panic(bytes in proptest::collection::vec(any::<u8>(), 0..400)) {
            let text = String::from_utf8_lossy(&bytes);
            for f in [Format::Simpack, Format::MiniProf, Format::Csv] {
                let _ = readers::parse(Path::new("f"), &text, f, Some(Kind::Rail));
                let _ = Profile::parse(Path::new("f"), &text, f, Some(Kind::Wheel), 0.0);
            }
        }

        /// Number-like text (the dangerous kind: passes tokenising, reaches the spline).
        #[test]
        fn numeric_text_never_panics(v in proptest::collection::vec((-1e3f64..1e3, -1e3f64..1e3), 0..30),
                                     sep in prop::sample::select(vec![",", " ", ";", "\t"])) {
            let mut text = String::from("point.begin\n");
            for (a, b) in &v { text += &format!("{a}{sep}{b}\n"); }
            let csv = text.replacen("point.begin\n", "", 1);
            text += "point.end\n";
            let _ = Profile::parse(Path::new("f"), &text, Format::Simpack, None, 0.0);
            let _ = Profile::parse(Path::new("f"), &csv, Format::Csv, Some(Kind::Rail), 1e-9);
            let _ = Profile::parse(Path::new("f"), &csv, Format::MiniProf, None, 0.0);
        }
    }
}
