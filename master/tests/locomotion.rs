//! Locomotion as in the paper's Fig. 3 (left): four Homeokinesis1 controllers wired directly to
//! the WheeledRobot (the shipped `wheeled_direct` system, through this master) drive, turn and
//! reverse at walls; they neither stand still nor collapse into spinning in place.

mod common;

use common::ssp_path;
use master::{ssp, Value};

struct Run {
    mean_speed: f64,
    spin_fraction: f64,
    reversals: usize,
    reversals_after_contact: usize,
    contacts: usize,
}

fn run(seed: i32) -> Run {
    let mut b = ssp::load(&ssp_path("wheeled_direct")).unwrap().builder;
    b.set("plant", "seed", Value::Integer(seed.into()));
    b.set("plant", "goal_timeout", Value::Real(0.0));
    b.record(master::RecordSelection::Names(
        [
            "plant.speed",
            "plant.yaw_rate",
            "plant.forward_speed",
            "plant.collision",
        ]
        .map(String::from)
        .to_vec(),
    ));
    let mut sys = b.build().unwrap();
    let speed = sys.var("plant.speed").unwrap();
    let yaw = sys.var("plant.yaw_rate").unwrap();
    let fwd = sys.var("plant.forward_speed").unwrap();
    let col = sys.var("plant.collision").unwrap();
    let h = sys.step_size();
    let n = (600.0 / h).round() as usize;
    let (mut speed_sum, mut spinning) = (0.0, 0usize);
    let (mut direction, mut reversals, mut after_contact, mut contacts) = (0.0f64, 0, 0, 0);
    let (mut last_contact, mut was_touching) = (f64::NEG_INFINITY, false);
    for _ in 0..n {
        sys.step().unwrap();
        let t = sys.time();
        let s = sys.buffered(speed).unwrap();
        speed_sum += s;
        if sys.buffered(yaw).unwrap().abs() > 30.0 && s < 0.3 {
            spinning += 1;
        }
        let touching = sys.buffered(col).unwrap() != 0.0;
        if touching && !was_touching {
            contacts += 1;
            last_contact = t;
        }
        was_touching = touching;
        // A reversal: the signed speed passes ±0.3 with the other sign than the last time.
        let v = sys.buffered(fwd).unwrap();
        if v.abs() > 0.3 && v.signum() != direction {
            if direction != 0.0 {
                reversals += 1;
                if t - last_contact < 5.0 {
                    after_contact += 1;
                }
            }
            direction = v.signum();
        }
    }
    Run {
        mean_speed: speed_sum / n as f64,
        spin_fraction: spinning as f64 / n as f64,
        reversals,
        reversals_after_contact: after_contact,
        contacts,
    }
}

#[test]
fn four_homeokinetic_controllers_drive_turn_and_reverse_at_walls() {
    let runs: Vec<Run> = (1..=5).map(run).collect();
    for (k, r) in runs.iter().enumerate() {
        eprintln!(
            "seed {}: mean speed {:.2}, spinning {:.0} %, {} reversals ({} within 5 s of a contact), {} contacts",
            k + 1,
            r.mean_speed,
            100.0 * r.spin_fraction,
            r.reversals,
            r.reversals_after_contact,
            r.contacts
        );
    }
    let mean = |f: &dyn Fn(&Run) -> f64| runs.iter().map(f).sum::<f64>() / runs.len() as f64;
    let speed = mean(&|r| r.mean_speed);
    let spin = mean(&|r| r.spin_fraction);
    assert!(speed >= 0.5, "mean speed {speed:.2} units/s");
    assert!(
        spin < 0.2,
        "spinning in place {:.0} % of the time",
        100.0 * spin
    );
    let after_contact = mean(&|r| r.reversals_after_contact as f64);
    assert!(
        after_contact >= 3.0,
        "only {after_contact:.1} reversals after wall contacts per run"
    );
}
