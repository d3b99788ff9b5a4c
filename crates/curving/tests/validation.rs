//! Validation of the steady curving solver against closed forms and exact balances.

use contact::mechanics::CreepStiffness;
use curving::cone::TwoConeParams;
use curving::*;

const G: f64 = contact::frames::GRAVITY;

fn flangeless(conicity: f64) -> TwoConeParams {
    TwoConeParams {
        conicity,
        flange_clearance: f64::INFINITY,
        ..TwoConeParams::default()
    }
}

/// A canted curve whose balance speed is `speed`.
fn balanced(radius: f64, speed: f64) -> Track {
    let alpha = (speed * speed / (G * radius)).atan();
    Track::new(radius, Direction::Left, 1.5 * alpha.sin()).unwrap()
}

fn options(geometry: TwoConeParams, creep: CreepModel) -> SolveOptions {
    SolveOptions {
        creep,
        geometry: GeometryModel::TwoCone(geometry),
        ..SolveOptions::default()
    }
}

/// Single free wheelset, conical wheels (λ = 0.05) on knife-edge rails, R = 3000 m at the
/// balance speed, Kalker's linear creep.
///
/// Pure rolling of both wheels, `ω r_L = V(1 - κ l0)`, `ω r_R = V(1 + κ l0)`, gives
/// `(r_L - r_R)/(2 r0) = -κ l0`. The linear theory takes `r_{L,R} = r0 ± λy` and gets the
/// classical line `|y0| = r0 l0/(λR)`. On knife-edge rails the rolled wheelset (roll
/// `φ = λy/(l0 - λr0)`) also moves its contact points by `r0 φ` along the axle, so
/// `r_{L,R} = r0 ± λ(y + r0 φ)` and the exact first-order line is
/// `|y0| = r0 l0/(λR) · (1 - λ r0/l0)` (3.1 % closer in here). Tolerance 0.5 %: the terms
/// left out are `O(y0/l0) = 0.3 %` (the centre's own path radius) and `O(λ²)`.
///
/// The yaw is not exactly zero: with equal loads the lateral force balance is
/// `2 f22 ψ ≈ f23 (φ_L + φ_R) + k_g y` with `φ_L + φ_R = 2κ` (the yaw rate of the curve) and
/// `k_g = Wλ/l0`, so `|ψ| <≈ f23 κ/f22 + k_g |y|/(2 f22)`: asserted within twice that bound,
/// three orders below the bogie angles of attack of the same curve.
#[test]
fn free_wheelset_settles_on_the_pure_rolling_line() {
    let v = builtin::vehicle("wheelset").unwrap();
    let (radius, speed, lambda) = (3000.0, 20.0, 0.05);
    let track = balanced(radius, speed);
    let s = solve(
        &v,
        &track,
        speed,
        &options(flangeless(lambda), CreepModel::LINEAR),
    )
    .unwrap();
    let (r0, l0) = (0.46, 0.75);
    let classical = r0 * l0 / (lambda * radius);
    let exact = classical * (1.0 - lambda * r0 / l0);
    let w = &s.wheelsets[0];
    assert!(
        w.lateral < 0.0,
        "a left curve pushes the wheelset outwards (right)"
    );
    assert!(
        (-w.lateral / exact - 1.0).abs() < 5e-3,
        "y = {} vs {}",
        w.lateral,
        exact
    );
    assert!(
        (-w.lateral / classical - 1.0).abs() > 0.02,
        "the knife-edge correction is real"
    );
    let p = &s.patches[0].patch;
    let k = CreepStiffness::new(p.a, p.b, 2.1e11 / 2.56, 0.28).unwrap();
    let (f22, f23) = (k.f22, k.f23);
    let weight = v.mass() * G;
    let bound = f23 / (radius * f22) + weight * lambda / l0 * w.lateral.abs() / (2.0 * f22);
    assert!(
        w.yaw.abs() < 2.0 * bound,
        "yaw {} vs bound {}",
        w.yaw,
        bound
    );
    for p in &s.patches {
        assert!(p.patch.xi.abs() < 1e-6, "pure rolling: ξ = {}", p.patch.xi);
    }
}

/// Two-axle bogie with fixed linear creep coefficients (`f11 = f22 = f`, no spin), conical
/// flangeless wheels (λ = 0.01) on R = 3000 m at the balance speed, against the classical
/// steady-curving solution of a bogie with elastic wheelset guidance (Boocock 1969,
/// Newland 1969).
///
/// Wheelsets `i = 1, 2` at `x_i = ±a`, lateral `y_i` and yaw `ψ_i` relative to the local
/// track centreline; frame `y_b, ψ_b` at `x = 0`. The primary suspension per wheelset has
/// lateral stiffness `k_y` and yaw stiffness `k_ψ = 2 k_x b²`. Relative to the frame, the
/// curve adds the versine and the tangent rotation: `Δy_i = y_i - y_b - x_i ψ_b + κ a²/2`,
/// `Δψ_i = ψ_i + κ x_i - ψ_b`. Linear creep: `ξ_{L,R} = ∓(λ y_i/r0 + κ l0)` and `η = -ψ_i`
/// give per wheelset the lateral force `2 f ψ_i` and the yaw moment
/// `-2 f l0² (λ y_i/(r0 l0) + κ)`. Equilibrium (balance speed, gravitational stiffness
/// `Wλ/l0` neglected):
/// `2fψ_i - k_y Δy_i = 0`, `-2f l0 (λy_i/r0 + κl0) - k_ψ Δψ_i = 0`,
/// `Σ k_y Δy_i = 0`, `Σ (k_y x_i Δy_i + k_ψ Δψ_i) = 0`.
/// This 6×6 linear system is solved below. For `k_g = 0` it has the explicit solution
/// (sums and differences `S = (·_1 + ·_2)/2`, `D = (·_1 - ·_2)/2`): `S_ψ = 0`,
/// `ψ_b = -k_ψ κ a / [2 f l0 λ (a + k_ψ/(k_y a))/r0 + k_ψ²/(2 f a)]`,
/// `D_y = ψ_b (a + k_ψ/(k_y a))`, `D_ψ = k_ψ ψ_b/(2 f a)`,
/// `S_y = (r0/λ)(k_ψ ψ_b/(2 f l0) - κ l0)`, `y_b = S_y + κa²/2`,
/// so `ψ_1 = -ψ_2 = D_ψ`, `y_{1,2} = S_y ± D_y`, which the test also checks against the
/// system (an algebra check). `k_g` is kept: it shifts `ψ_b` by 1 % here, amplified by
/// `k_ψ/(2fa)` in the frame yaw balance.
/// λ is replaced by the knife-edge effective conicity `λ l0/(l0 - λ r0)` (see the free
/// wheelset test). Primary springs are attached at rail level so that the lateral creep
/// forces cause no roll moment (no load transfer, which the closed form ignores).
/// Tolerance: 1 % on each quantity, a priori from the terms the linear theory drops: the
/// wheelset roll `φ = λ_e y/l0` moves the spring attachments by `r0 φ` (relative size
/// `λ r0/l0 = 0.6 %` on the spring deflections), `O(λ²)`, second-order yaw kinematics.
#[test]
fn bogie_matches_boocock_newland() {
    let text = builtin::text("bogie").unwrap().replace(", 0.46]", ", 0.0]");
    let v = Vehicle::from_toml_str(&text, "bogie-at-rail-level").unwrap();
    let (radius, speed, lambda, f) = (3000.0, 20.0, 0.01, 1.0e7);
    let track = balanced(radius, speed);
    let s = solve(
        &v,
        &track,
        speed,
        &options(flangeless(lambda), CreepModel::Fixed([f, f, 0.0, 0.0])),
    )
    .unwrap();
    let (r0, l0, a, kappa) = (0.46, 0.75, 1.28, 1.0 / radius);
    let (ky, kpsi) = (2.0 * 3.884e6, 2.0 * 31.391e6 * 1.0f64.powi(2));
    let le = lambda * l0 / (l0 - lambda * r0);
    let weight = (1813.0 + 2615.0 / 2.0) * G;
    let closed = |kg: f64| {
        // Unknowns [y1, ψ1, y2, ψ2, y_b, ψ_b]; rows: wheelset lateral and yaw, frame lateral and yaw.
        let mut m = nalgebra::SMatrix::<f64, 6, 6>::zeros();
        let mut rhs = nalgebra::SVector::<f64, 6>::zeros();
        for (i, x) in [(0usize, a), (1, -a)] {
            let (y, p) = (2 * i, 2 * i + 1);
            // Δy = y_i - y_b - x ψ_b + κa²/2, Δψ = ψ_i + κx - ψ_b.
            m[(y, p)] = 2.0 * f;
            m[(y, y)] = -kg - ky;
            m[(y, 4)] = ky;
            m[(y, 5)] = ky * x;
            rhs[y] = ky * kappa * a * a / 2.0;
            m[(p, y)] = -2.0 * f * l0 * le / r0;
            m[(p, p)] = -kpsi;
            m[(p, 5)] = kpsi;
            rhs[p] = 2.0 * f * l0 * l0 * kappa + kpsi * kappa * x;
            m[(4, y)] += ky;
            m[(4, 4)] -= ky;
            m[(4, 5)] -= ky * x;
            rhs[4] -= ky * kappa * a * a / 2.0;
            m[(5, y)] += ky * x;
            m[(5, 4)] -= ky * x;
            m[(5, 5)] -= ky * x * x + kpsi;
            m[(5, p)] += kpsi;
            rhs[5] -= ky * x * kappa * a * a / 2.0 + kpsi * kappa * x;
        }
        m.lu().solve(&rhs).unwrap()
    };
    // Explicit k_g = 0 solution = the system with k_g = 0.
    let psi_b = -kpsi * kappa * a
        / (2.0 * f * l0 * le * (a + kpsi / (ky * a)) / r0 + kpsi * kpsi / (2.0 * f * a));
    let dy = psi_b * (a + kpsi / (ky * a));
    let dpsi = kpsi * psi_b / (2.0 * f * a);
    let sy = r0 / le * (kpsi * psi_b / (2.0 * f * l0) - kappa * l0);
    let z = closed(0.0);
    for (got, want) in z.iter().zip([
        sy + dy,
        dpsi,
        sy - dy,
        -dpsi,
        sy + kappa * a * a / 2.0,
        psi_b,
    ]) {
        assert!(
            (got / want - 1.0).abs() < 1e-9,
            "explicit form: {got} vs {want}"
        );
    }
    let c = closed(weight * le / l0);
    let frame = &s.bodies[0];
    let w = &s.wheelsets;
    let got = [
        w[0].lateral,
        w[0].yaw,
        w[1].lateral,
        w[1].yaw,
        frame.displacement[1],
        frame.displacement[5],
    ];
    for (k, what) in ["y1", "ψ1", "y2", "ψ2", "y_b", "ψ_b"].iter().enumerate() {
        assert!(
            (got[k] / c[k] - 1.0).abs() < 1e-2,
            "{what}: {} vs closed form {}",
            got[k],
            c[k]
        );
    }
}

/// Sum of the lateral contact forces = minus the gravity + centrifugal resultant in the
/// track plane, for a bogie and a whole car with cant deficiency and flange contact.
/// Tolerance 0.5 % of the inertial resultant: the bodies' equations are written in their
/// own local track frames, which differ by `κΔx` (< 0.07 rad over the Manchester car at
/// R = 300 m); the longitudinal forces they rotate (creep forces, towing) are an order
/// below the lateral ones, and the sum of internal suspension forces vanishes only to that
/// order.
#[test]
fn global_lateral_balance() {
    for (name, radius) in [("bogie", 600.0), ("manchester-v1", 300.0)] {
        let v = builtin::vehicle(name).unwrap();
        let track = Track::new(radius, Direction::Left, 0.05).unwrap();
        let s = solve(&v, &track, 20.0, &SolveOptions::default()).unwrap();
        let (c, i) = (s.lateral_contact_force, s.lateral_inertial_force);
        assert!(i.abs() > 1e3, "{name}: the case must have cant deficiency");
        assert!(
            ((c + i) / i).abs() < 5e-3,
            "{name}: contact {c} vs inertial {i}"
        );
    }
}

/// A right-hand curve is the mirror image of the left-hand one: lateral shifts and yaws
/// change sign, angles of attack, loads and creepages of the inner/outer wheels agree.
/// Tolerance 1e-6 relative: both solves converge to 1e-9 of the wheel load.
#[test]
fn left_right_mirror_symmetry() {
    let v = builtin::vehicle("manchester-v1").unwrap();
    let left = Track::new(300.0, Direction::Left, 0.1).unwrap();
    let right = Track::new(300.0, Direction::Right, 0.1).unwrap();
    let o = SolveOptions::default();
    let (l, r) = (
        solve(&v, &left, 18.0, &o).unwrap(),
        solve(&v, &right, 18.0, &o).unwrap(),
    );
    let close = |a: f64, b: f64, scale: f64| (a - b).abs() <= 1e-6 * scale;
    for (a, b) in l.wheelsets.iter().zip(&r.wheelsets) {
        assert!(close(a.lateral, -b.lateral, 1e-2));
        assert!(close(a.yaw, -b.yaw, 1e-2));
        assert!(close(a.angle_of_attack, b.angle_of_attack, 1e-2));
    }
    assert_eq!(l.patches.len(), r.patches.len());
    for a in &l.patches {
        let b = r
            .patches
            .iter()
            .find(|b| b.axle == a.axle && b.inner == a.inner && b.contact == a.contact)
            .expect("mirrored patch");
        assert_ne!(a.side, b.side);
        assert!(close(a.patch.normal_force, b.patch.normal_force, 1e5));
        assert!(close(
            a.patch.point.contact_angle,
            -b.patch.point.contact_angle,
            1.0
        ));
        assert!(close(a.patch.xi, b.patch.xi, 1e-2));
        assert!(close(a.patch.eta, -b.patch.eta, 1e-2));
        assert!(close(a.patch.phi, -b.patch.phi, 1.0));
        assert!(close(a.patch.fy, -b.patch.fy, 1e5));
    }
}

/// Balance speed of R = 300 m, h = 0.14 m, 1.5 m between rail centres.
/// The engineering formula `V = sqrt(g R h/s)` (tan α ≈ sin α) gives 59.66 km/h, the
/// quoted 59.7 km/h (tolerance: its rounding, 0.05 km/h). The exact zero of the in-plane
/// resultant, `V² = g R tan(asin(h/s))`, is higher by `(1 - (h/s)²)^(-1/4)` (+0.22 %),
/// and at that speed the solver's inertial resultant vanishes up to the effect of the
/// centres of gravity sitting `h sin α` off the centreline (radius change `h sin α`):
/// bounded by `2 W sin α κ h_max`.
#[test]
fn balance_speed() {
    let track = Track::new(300.0, Direction::Left, 0.14).unwrap();
    let exact = track.balance_speed();
    let closed = (G * 300.0 * (0.14f64 / 1.5).asin().tan()).sqrt();
    assert!((exact / closed - 1.0).abs() < 1e-12, "{exact} vs {closed}");
    // back to the engineering formula: the quoted 59.7 km/h
    let ratio = (1.0 - (0.14f64 / 1.5).powi(2)).powf(-0.25);
    let engineering = exact * 3.6 / ratio;
    assert!((engineering - 59.7).abs() < 0.05, "{engineering}");
    let v = builtin::vehicle("bogie").unwrap();
    let s = solve(&v, &track, exact, &SolveOptions::default()).unwrap();
    let alpha = track.cant_angle().abs();
    let bound = 2.0 * v.mass() * G * alpha.sin() * track.curvature().abs() * 0.6;
    assert!(
        s.lateral_inertial_force.abs() < bound,
        "{} vs {bound}",
        s.lateral_inertial_force
    );
}

/// Bad input names the field.
#[test]
fn bad_input_names_the_field() {
    let v = builtin::vehicle("bogie").unwrap();
    let o = SolveOptions::default();
    let name = |e: Error| match e {
        Error::Input { name, .. } => name,
        Error::Parse { reason, .. } => reason,
        other => panic!("unexpected {other}"),
    };
    for r in [0.0, -5.0, f64::NAN] {
        assert_eq!(
            name(Track::new(r, Direction::Left, 0.1).unwrap_err()),
            "radius"
        );
    }
    assert_eq!(
        name(Track::new(300.0, Direction::Left, f64::NAN).unwrap_err()),
        "cant"
    );
    let t = Track::new(300.0, Direction::Left, 0.1).unwrap();
    assert_eq!(name(solve(&v, &t, -1.0, &o).unwrap_err()), "speed");
    assert_eq!(name(solve(&v, &t, f64::NAN, &o).unwrap_err()), "speed");
    let typo = builtin::text("bogie")
        .unwrap()
        .replacen("cog_height", "cog_hieght", 1);
    let e = Vehicle::from_toml_str(&typo, "typo.toml").unwrap_err();
    assert!(matches!(&e, Error::Parse { line, .. } if *line > 0), "{e}");
    assert!(name(e).contains("cog_hieght"));
    let missing = builtin::text("bogie").unwrap().replacen(
        "between = [\"ws1\", \"frame\"]",
        "between = [\"ws1\", \"frme\"]",
        1,
    );
    let e = Vehicle::from_toml_str(&missing, "missing.toml").unwrap_err();
    assert_eq!(name(e.clone()), "suspension[0].between", "{e}");
    assert!(e.to_string().contains("frme"));
    let neg = builtin::text("bogie")
        .unwrap()
        .replacen("mass = 2615.0", "mass = -1.0", 1);
    assert_eq!(
        name(Vehicle::from_toml_str(&neg, "neg.toml").unwrap_err()),
        "bodies[0].mass"
    );
    let none = "name = \"empty\"\nwheelsets = []\n";
    assert_eq!(
        name(Vehicle::from_toml_str(none, "none.toml").unwrap_err()),
        "wheelsets"
    );
    assert!(builtin::vehicle("x61").is_err());
}

/// A solve that cannot converge reports the residual, iterations and worst equation.
#[test]
fn non_convergence_is_reported() {
    let v = builtin::vehicle("bogie").unwrap();
    let t = Track::new(300.0, Direction::Left, 0.1).unwrap();
    let mut o = SolveOptions::default();
    o.newton.max_iterations = 1;
    match solve(&v, &t, 20.0, &o).unwrap_err() {
        Error::Continuation {
            iterations,
            residual,
            detail,
            fraction,
            state,
            ..
        } => {
            assert!(iterations >= 1 && residual > 0.0);
            assert!(detail.contains("worst equation"), "{detail}");
            // One iteration is not enough on tangent track already: nothing reached, and
            // the last state names every unknown.
            assert_eq!(fraction, 0.0);
            assert!(state.iter().any(|(n, _)| n == "ws1.y"), "{state:?}");
        }
        other => panic!("{other}"),
    }
}

/// Built-ins parse and have the documented sizes (x60: 6 + 7 + 14 bodies, 105.7 m,
/// 150 kN mean axle load).
#[test]
fn builtins() {
    for n in builtin::names() {
        builtin::vehicle(n).unwrap();
    }
    let x60 = builtin::vehicle("x60").unwrap();
    assert_eq!(x60.bodies.len(), 27);
    assert_eq!(x60.wheelset_count(), 14);
    let axle_load = x60.mass() * G / 14.0;
    assert!((axle_load / 150e3 - 1.0).abs() < 0.01, "{axle_load}");
}

/// The plug-in path: a custom geometry provider and a custom creep law give, when they
/// wrap the built-in ones (S1002/60E1 profiles, SHE of `contact::mechanics`), the same
/// solution to the last bit.
#[test]
fn pluggable_geometry_and_creep_law() {
    use curving::laws::MechanicsCreep;
    use curving::profile_geometry::{ProfileGeometry, rail_profile, wheel_profile};
    use curving::vehicle::WheelsetData;
    use curving::wheelrail::{ContactGeometry, CreepInput, CreepLaw};
    use std::sync::Arc;
    struct Provider;
    impl GeometryProvider for Provider {
        fn geometry(&self, ws: &WheelsetData, track: &Track) -> Result<Arc<dyn ContactGeometry>> {
            assert_eq!(ws.profile, "S1002");
            assert_eq!(track.rail, "60E1");
            Ok(Arc::new(ProfileGeometry::new(
                &wheel_profile(&ws.profile)?,
                &rail_profile(&track.rail)?,
                track,
                ws.back_to_back,
                ws.nominal_radius,
            )?))
        }
    }
    struct Law(MechanicsCreep);
    impl CreepLaw for Law {
        fn forces(&self, c: &CreepInput) -> Result<[f64; 3]> {
            self.0.forces(c)
        }
    }
    let v = builtin::vehicle("bogie").unwrap();
    let t = Track::new(300.0, Direction::Left, 0.1).unwrap();
    // A provided geometry takes the point-contact path (zones at gap minima): the reference
    // is the built-in geometry on that path.
    let zones = SolveOptions {
        contact: ContactModel::MultiHertz,
        ..SolveOptions::default()
    };
    let reference = solve(&v, &t, 18.0, &zones).unwrap();
    let o = SolveOptions {
        geometry: GeometryModel::Provider(Arc::new(Provider)),
        // The shear modulus the solver derives from the material, G = E/(2(1+ν)).
        creep: CreepModel::Custom(Arc::new(Law(MechanicsCreep {
            model: contact::mechanics::CreepModel::ShenHedrickElkins,
            shear_modulus: 2.1e11 / 2.56,
            poisson: 0.28,
        }))),
        ..SolveOptions::default()
    };
    let plugged = solve(&v, &t, 18.0, &o).unwrap();
    assert_eq!(reference.patches, plugged.patches);
}

/// Suspension forces: the secondary lateral forces carry the car body's in-plane load
/// `m (κV² cos α - g sin α)` (to 1 %: the body's own yaw and the frames' rotation κΔx over
/// the bogie spacing change the projection by < 0.1 %, the body's centre of gravity
/// radius by h sin α κ); the lateral bump stops (25 mm) engage at 1.3 m/s² cant deficiency
/// and make the suspension stiffer (smaller deflection than without them).
#[test]
fn secondary_forces_and_bump_stops() {
    let track = Track::new(300.0, Direction::Left, 0.0).unwrap();
    let speed = 20.0;
    let with = builtin::text("manchester-v1").unwrap();
    let without: String = with
        .lines()
        .filter(|l| !l.starts_with("bump_stops"))
        .map(|l| format!("{l}\n"))
        .collect();
    assert!(without.len() < with.len());
    let lateral = |text: &str| {
        let v = Vehicle::from_toml_str(text, "m").unwrap();
        let s = solve(&v, &track, speed, &SolveOptions::default()).unwrap();
        let sec: Vec<_> = s
            .elements
            .iter()
            .filter(|e| e.name.starts_with("secondary"))
            .cloned()
            .collect();
        assert_eq!(sec.len(), 4);
        // Force on the bogie (a); the body (b) gets the opposite.
        let on_body: f64 = sec.iter().map(|e| -e.force[1]).sum();
        let max_defl = sec
            .iter()
            .map(|e| e.deflection[1].abs())
            .fold(0.0, f64::max);
        (on_body, max_defl)
    };
    let load = 32000.0 * speed * speed / 300.0;
    let (f_with, d_with) = lateral(with);
    let (f_without, d_without) = lateral(&without);
    for f in [f_with, f_without] {
        assert!(
            (f / load - 1.0).abs() < 0.01,
            "secondary lateral force {f} vs body load {load}"
        );
    }
    assert!(
        d_without > 0.025,
        "the case must reach the bump stops ({d_without})"
    );
    assert!(
        d_with < d_without && d_with > 0.025,
        "{d_with} vs {d_without}"
    );
}

/// The S1002/60E1 profiles (the default geometry) on the two-axle bogie, R = 300 m, cant
/// 0.14 m, 60 km/h (cant deficiency 0.01 m/s², near balance), and on a tight uncanted
/// curve (R = 300 m, 15 m/s, 0.75 m/s²): the solve converges, the lateral contact forces
/// balance the inertial ones (0.5 %, as `global_lateral_balance`), and on the tight curve
/// the leading outer (right) wheel touches its flange (its steepest loaded strip at
/// |δ| > 1 rad, the S1002 flange is at 70°) while the leading inner wheel rolls on its
/// tread (|δ| < 0.1 rad).
#[test]
fn real_profiles_bogie_in_a_curve() {
    let v = builtin::vehicle("bogie").unwrap();
    for (cant, speed) in [(0.14, 60.0 / 3.6), (0.0, 15.0)] {
        let t = Track::new(300.0, Direction::Left, cant).unwrap();
        let s = solve(&v, &t, speed, &SolveOptions::default()).unwrap();
        let (c, i) = (s.lateral_contact_force, s.lateral_inertial_force);
        assert!((c + i).abs() < 5e-3 * i.abs().max(1e3), "{c} vs {i}");
        if cant == 0.0 {
            let lead = |inner: bool| {
                s.patches
                    .iter()
                    .filter(|p| p.axle == 1 && p.inner == inner && p.patch.normal_force > 1e3)
                    .map(|p| p.patch.flank_angle.abs())
                    .fold(0.0f64, f64::max)
            };
            assert!(lead(false) > 1.0, "outer flange: {}", lead(false));
            assert!(lead(true) < 0.1, "inner tread: {}", lead(true));
        }
    }
}
