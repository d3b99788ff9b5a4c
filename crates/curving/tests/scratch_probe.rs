use curving::*;
#[test]
fn probe() {
    let v = builtin::vehicle("wheelset").unwrap();
    let mut t = Track::new(3000.0, Direction::Left, 0.0).unwrap();
    t.cant = 0.0;
    let mut o = SolveOptions::default();
    o.creep = CreepModel::Linear;
    let s = solve(&v, &t, 20.0, &o).unwrap();
    println!("{:#?}", s.wheelsets);
    println!("iters {} steps {} res {}", s.iterations, s.continuation_steps, s.residual);
    for p in &s.patches { println!("{:?} N={:.1} xi={:.3e} eta={:.3e} phi={:.3e} a={:.4} b={:.4}", p.side, p.patch.normal_force, p.patch.xi, p.patch.eta, p.patch.phi, p.patch.a, p.patch.b); }
    let b = builtin::vehicle("bogie").unwrap();
    let s = solve(&b, &t, 20.0, &o).unwrap();
    println!("{:#?}", s.wheelsets);
    println!("iters {} steps {} res {}", s.iterations, s.continuation_steps, s.residual);
}
