//! The native Monte Carlo pieces: the cached transfer functions give the mobility bit for
//! bit, the coupled-block eigenvalues are the full open loop's nonzero ones, the μ draw leaves
//! the other draws alone, and the native linearisation is `contact::mechanics::linearise`.
use stability::montecarlo::ContactDynamicsChoice;

use contact::mechanics::{CreepModel, Fastsim, FrictionLaw, Patch, linearise};
use stability::coupling::{Contact, Directions, Model};
use stability::eig::ComplexEig;
use stability::linearisation::FallingContact;
use stability::montecarlo::{MonteCarlo, Nominal, Ranges, WheelSource};
use stability::nyquist::NyquistOptions;
use stability::rail::Rail;
use stability::wheel::WheelModes;
use stability::{C64, LinearContact};

fn wheel() -> WheelModes {
    // Ten modes with shapes in every direction (a deterministic pseudo-random pattern).
    let n = 10;
    let shapes = (0..4 * n)
        .map(|k| ((k * 37 % 11) as f64 - 5.0) * 0.02)
        .collect();
    let freq = (0..n).map(|r| 300.0 + 611.0 * r as f64).collect();
    WheelModes::new(freq, vec![2e-3; n], 1, shapes).unwrap()
}

#[test]
fn cached_transfer_gives_the_mobility_bit_for_bit() {
    let w = wheel();
    let mut h = vec![[0.0; 2]; w.n_modes()];
    let (mut a, mut b) = (vec![C64::new(0.0, 0.0); 16], vec![C64::new(0.0, 0.0); 16]);
    for f in [55.0, 299.7, 1234.5, 9000.0] {
        w.mobility_into(f, &mut a);
        w.transfer_into(f, &mut h);
        w.mobility_with_transfer(f, &h, &mut b);
        assert_eq!(a, b, "at {f} Hz");
    }
}

#[test]
fn coupled_block_holds_every_nonzero_eigenvalue() {
    // G = A Y with the longitudinal direction uncoupled: its eigenvalues are those of the
    // coupled 3×3 block plus an exact zero (block-triangular), to round-off of the 4×4 solve.
    let j = [[-40.0, 5.0, 0.1], [3.0, -60.0, 0.2], [0.0, 1.0, -0.3]];
    let c = Contact {
        linear: LinearContact::new(7e4, 16.7, 1.2e9, j, [0.3, 0.1, 0.0]).unwrap(),
        angle: 0.02,
        dynamics: None,
    };
    let m = Model::new(wheel(), Rail::Rigid, vec![c])
        .unwrap()
        .with_directions(Directions::WITHOUT_LONGITUDINAL);
    let (mut y, mut g) = (vec![C64::new(0.0, 0.0); 16], vec![C64::new(0.0, 0.0); 16]);
    m.open_loop_into(1111.0, &mut y, &mut g);
    let mut full = vec![C64::new(0.0, 0.0); 4];
    ComplexEig::new(4).eigenvalues(&g, &mut full).unwrap();
    let block: Vec<C64> = (1..4)
        .flat_map(|i| (1..4).map(move |j| (i, j)))
        .map(|(i, j)| g[i * 4 + j])
        .collect();
    let mut part = vec![C64::new(0.0, 0.0); 3];
    ComplexEig::new(3).eigenvalues(&block, &mut part).unwrap();
    assert!(
        g[..4].iter().all(|x| *x == C64::new(0.0, 0.0)),
        "row x of G is zero"
    );
    let scale = full.iter().map(|l| l.norm()).fold(0.0, f64::max);
    // each block eigenvalue is one of the full ones; the remaining full one is zero
    let mut rest = full.clone();
    for p in &part {
        let k = (0..rest.len())
            .min_by(|&a, &b| (rest[a] - p).norm().total_cmp(&(rest[b] - p).norm()))
            .unwrap();
        assert!((rest[k] - p).norm() <= 1e-12 * scale, "{p} vs {:?}", rest);
        rest.remove(k);
    }
    assert!(rest[0].norm() <= 1e-12 * scale);
}

fn study(ranges: Ranges) -> MonteCarlo {
    MonteCarlo {
        contact_dynamics: ContactDynamicsChoice::Steady,
        nominal: Nominal {
            normal_load: 69.7e3,
            speed: 60.0 / 3.6,
            kappa: 0.0113,
            lambda: 0.65,
            contact_angle: (-1.0f64).to_radians(),
            creepage: [0.0045, 0.0087, -0.0355],
            lateral_position: 0.0,
            mu: 0.35,
            semi_axes: [6.196e-3, 4.875e-3],
        },
        ranges,
        seed: 9,
        wheel: WheelSource::Modes(wheel()),
        rail: Rail::Rigid,
        options: NyquistOptions::default(),
        directions: Directions::ALL,
        rotation: false,
        others: Vec::new(),
    }
}

#[test]
fn mu_is_drawn_last_and_semi_axes_follow_the_load() {
    let a = study(Ranges::default());
    let b = study(Ranges {
        mu: 0.2,
        ..Ranges::default()
    });
    for run in 0..20 {
        let (x, y) = (a.sample(run), b.sample(run));
        assert_eq!(x.mu, 0.35);
        assert!((y.mu / 0.35 - 1.0).abs() <= 0.2 && y.mu != 0.35);
        assert_eq!(
            (x.normal_load, x.speed, x.kappa, x.creepage, x.contact_angle),
            (y.normal_load, y.speed, y.kappa, y.creepage, y.contact_angle)
        );
        let k = (x.normal_load / 69.7e3).powf(1.0 / 3.0);
        assert_eq!(x.semi_axes, [6.196e-3 * k, 4.875e-3 * k]);
    }
}

#[test]
fn native_linearisation_is_the_falling_friction_linearise() {
    let grid =
        CreepModel::Fastsim(Fastsim::new(40, 40, contact::mechanics::Bound::Parabolic).unwrap());
    let native = FallingContact::new(grid.clone(), 8.1e10, 0.28).unwrap();
    let x = study(Ranges::default()).sample(3);
    let law = FrictionLaw::Falling {
        mu0: x.mu,
        lambda: x.lambda,
        kappa: x.kappa,
        include_spin: false,
    };
    let patch = Patch::new(x.normal_load, x.semi_axes[0], x.semi_axes[1], 8.1e10, 0.28).unwrap();
    let direct = linearise(&grid, &patch, x.speed, x.creepage, &law).unwrap();
    assert_eq!(native.linearise(&x).unwrap(), direct);
    assert!(FallingContact::new(grid, 8.1e10, 0.7).is_err());
}
