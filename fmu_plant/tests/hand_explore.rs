use fmu_plant::hand::*;

#[test]
fn explore() {
    let mut p = HandParams::default();
    p.noise = 0.0;
    p.drop_start = 1.0;
    p.objects_per_trial = 3;
    for m in [-1.0, 1.0, 0.0] {
        let mut sim = HandSim::new(p.clone(), 0.0).unwrap();
        sim.set_motors(&[m; N_JOINTS]);
        let t0 = std::time::Instant::now();
        for k in 0..400 {
            sim.advance(0.1).unwrap();
            let a = sim.normalized_angles();
            if k < 10 || k % 10 == 0 {
                println!("m {m} t {:.1} a0 {:.3} a3 {:.3} a5 {:.3} a14 {:.3} ball {:?} present {} d {} p {}", sim.time(), a[0], a[3], a[5], a[14],
                    sim.ball_position().map(|c| c.map(|x| (x * 100.0).round() / 100.0)), sim.object_present(), sim.objects_dropped(), sim.objects_placed());
            }
            for e in sim.take_events() { println!("  event {e:?}"); }
        }
        println!("wall {:?} per step {:?}", t0.elapsed(), t0.elapsed() / 4000);
    }
}
