//! The built-in x60 at tight radii with cant excess (issue 25, item 5): R 100–120 m, cant
//! 0.13–0.15 m, 20–40 km/h. It used to stop with "wheel lift at axle 7 (inner wheel
//! unloaded)": every car and bogie frame was held at its nominal arc (no `x` dof), so the
//! chain of rigid cars could not open by the chord defect `L³/(24R²)` per car, the 100 MN/m
//! articulations carried 1.5 MN and their lateral resultant pushed the Jacobs bogies onto
//! the outer rail (~100 kN flange force per axle), whose roll moment lifted the inner
//! wheels. Statics says the opposite: at cant excess the inner rail carries more.

use curving::*;

const G: f64 = 9.81;

/// Static load transfer to the inner rail over the whole train (N, per rail):
/// `Σ m (a h + g_n e)/(2 b0)`, with `a = g sin φ − V²/R cos φ` the inward acceleration in the
/// canted plane, `h` each body's height, `e` its centre of gravity's lateral offset from
/// the chord of the bodies it stands on (the suspension's roll, from the solve; without it
/// the transfer is 131 kN instead of 197 at R 110 m), `2 b0 = 1.5 m`.
fn hand_transfer(v: &Vehicle, s: &solve::Solution, track: &Track, speed: f64) -> f64 {
    let phi = track.cant_angle().abs();
    let r = track.radius;
    let a = G * phi.sin() - speed * speed / r * phi.cos();
    let gn = G * phi.cos() + speed * speed / r * phi.sin();
    let mut moment = 0.0;
    for (b, body) in v.bodies.iter().enumerate() {
        // The bodies this one stands on: the lower ends of its suspension elements.
        let below: Vec<f64> = v
            .elements
            .iter()
            .filter(|e| e.b == b && v.bodies[e.a].height < body.height)
            .map(|e| v.bodies[e.a].x)
            .collect();
        let mut e = s.bodies[b].displacement[1];
        if let (Some(lo), Some(hi)) = (
            below.iter().copied().reduce(f64::min),
            below.iter().copied().reduce(f64::max),
        ) {
            // its versine relative to that chord (a straight body on a circle)
            let (half, off) = (0.5 * (hi - lo), body.x - 0.5 * (hi + lo));
            e -= (half * half - off * off) / (2.0 * r);
        }
        moment += body.mass * (a * body.height + gn * e);
    }
    moment / track.rail_distance
}

#[test]
fn x60_takes_tight_curves_with_cant_excess() {
    let v = builtin::vehicle("x60").unwrap();
    for radius in [100.0, 110.0, 120.0] {
        for cant in [0.13, 0.15] {
            for kmh in [20.0, 40.0] {
                let speed: f64 = kmh / 3.6;
                let track = Track::new(radius, Direction::Left, cant).unwrap();
                let tag = format!("R {radius} m, cant {cant} m, {kmh} km/h");
                let s = solve(&v, &track, speed, &SolveOptions::default())
                    .unwrap_or_else(|e| panic!("{tag}: {e}"));
                // Global lateral balance (`validation::global_lateral_balance`): it failed
                // by a factor of 5 with the cars held at their arcs. The bodies' own track
                // frames turn by up to ±0.53 rad over the train at R 100 m, so the few kN
                // of curving resistance and towing show in the sum, an absolute error:
                // measured up to 0.61 kN (0.52 % of 117 kN), 1.2 kN allowed.
                let (c, i) = (s.lateral_contact_force, s.lateral_inertial_force);
                assert!((c + i).abs() < 1.2e3, "{tag}: contact {c} vs inertial {i}");
                let q = |inner: bool| -> f64 {
                    s.wheels
                        .iter()
                        .filter(|w| w.inner == inner)
                        .map(|w| w.q_force)
                        .sum()
                };
                let min_q = s.wheels.iter().map(|w| w.q_force).fold(f64::MAX, f64::min);
                let measured = 0.5 * (q(true) - q(false));
                let hand = hand_transfer(&v, &s, &track, speed);
                eprintln!(
                    "{tag}: balance {:.2} %, transfer to the inner rail {:.1} kN, hand {:.1} kN; min Q {:.1} kN",
                    100.0 * (c + i) / i,
                    measured / 1e3,
                    hand / 1e3,
                    min_q / 1e3
                );
                // Static wheel load 75 kN; the lowest wheel keeps over half of it.
                assert!(min_q > 35e3, "{tag}: min Q {min_q}");
                if track.cant_deficiency_acceleration(speed) < -0.5 {
                    // Cant excess of 0.5 m/s² and more (the 20 km/h points): the inner
                    // rail carries more. Measured 7–15 % below the hand transfer (the
                    // rest: contact positions off ±b0 on flange and tread, the wheelsets'
                    // creep moments); 25 % allowed.
                    assert!(measured > 0.0, "{tag}: {measured}");
                    assert!(
                        (measured / hand - 1.0).abs() < 0.25,
                        "{tag}: {measured} vs hand {hand}"
                    );
                }
            }
        }
    }
}
