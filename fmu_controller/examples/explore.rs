const N: usize = 4000;
use fmu_controller::*;
use rand::{Rng, SeedableRng};
use rand_pcg::Pcg64;
fn main() {
    for w in [0.05, 0.1] {
        for seed in 0..3u64 {
            let mut c = Homeokinetic::new(1, HomeokineticParams::default()).unwrap();
            let mut rng = Pcg64::seed_from_u64(seed);
            let mut x = 0.0;
            let mut y = [0.0];
            let mut s = String::new();
            let mut sy = 0.0;
            for k in 0..N {
                c.step(&[x], &mut y);
                if k % 500 == 499 { s += &format!(" [{k}: c {:.2} a {:.2} h {:.2} y {:.2}]", c.c()[0], c.a()[0], c.h()[0], y[0]); }
                if k >= N - 200 { sy += y[0].abs(); }
                x = 0.8 * y[0] + rng.random_range(-w..w);
            }
            println!("w {w} seed {seed} mean|y| {:.3}{s}", sy / 200.0);
        }
    }
}
