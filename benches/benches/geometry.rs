//! Rigid contact geometry: the 2001-shift table (-10..+10 mm) of S1002 on 60E1 1:40, and
//! the low-level gap-minima primitive alone (the kernel of an elastic Newton solve).
use contact::geometry::{ContactGeometry, GapScratch, Pose, Side, Track, Wheelset, rigid};
use contact::profiles::Profile;
use criterion::{Criterion, criterion_group, criterion_main};
use std::hint::black_box;

fn geometry() -> ContactGeometry {
    ContactGeometry::new(
        &Profile::s1002(),
        &Profile::rail_60e1(),
        Track::default(),
        Wheelset::default(),
    )
    .unwrap()
}

fn table(c: &mut Criterion) {
    let g = geometry();
    let shifts: Vec<f64> = (0..2001).map(|i| -0.010 + i as f64 * 1e-5).collect();
    c.bench_function("geometry/table_2001_shifts_s1002_60e1", |b| {
        b.iter(|| rigid::table(black_box(&g), black_box(&shifts), |_| 0.0).unwrap())
    });
    c.bench_function("geometry/table_2001_shifts_yawed", |b| {
        b.iter(|| rigid::table(black_box(&g), black_box(&shifts), |s| -2.4 * s).unwrap())
    });
}

fn minima(c: &mut Criterion) {
    let g = geometry();
    let mut scratch = GapScratch::new();
    let mut out = Vec::new();
    let pose = Pose {
        lateral: -0.004,
        vertical: -1e-5,
        roll: -2.6e-4,
        yaw: 0.005,
    };
    c.bench_function("geometry/gap_minima_one_wheel", |b| {
        b.iter(|| {
            g.gap_minima(black_box(&pose), Side::Right, &mut scratch, &mut out)
                .unwrap();
            black_box(out.len())
        })
    });
}

criterion_group!(benches, table, minima);
criterion_main!(benches);
