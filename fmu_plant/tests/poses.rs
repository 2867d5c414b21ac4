//! The plants' exported geometry (calculated parameters) and pose outputs describe the bodies
//! they simulate: what a replay draws from them alone must be where the physics put the bodies.

use fmu_plant::hand::{HandGeometry, HandParams, HandSim, N_JOINTS};
use fmu_plant::wheeled::{WheeledParams, WheeledSim};

/// `q` (w, x, y, z) applied to `v`.
fn rotate(q: [f64; 4], v: [f64; 3]) -> [f64; 3] {
    let [w, x, y, z] = q;
    let u = [x, y, z];
    let cross = |a: [f64; 3], b: [f64; 3]| {
        [
            a[1] * b[2] - a[2] * b[1],
            a[2] * b[0] - a[0] * b[2],
            a[0] * b[1] - a[1] * b[0],
        ]
    };
    let t = cross(u, v).map(|c| 2.0 * c);
    let ut = cross(u, t);
    [0, 1, 2].map(|k| v[k] + w * t[k] + ut[k])
}

/// Each segment's origin is its parent's origin plus the parent's turned length along the
/// digit's axis (the capsules a replay draws join up), the first at the digit's base; curled
/// digits rise above the palm. Straight, then with every joint commanded to different angles.
#[test]
fn the_hands_segments_chain_from_the_exported_bases_along_the_exported_axes() {
    let g = HandGeometry::of_hand();
    let p = HandParams {
        noise: 0.0,
        drops_enabled: false,
        ..HandParams::default()
    };
    let mut sim = HandSim::new(p, 0.0).unwrap();
    let targets: [f64; N_JOINTS] = std::array::from_fn(|i| -1.0 + 0.13 * i as f64);
    for (case, motors) in [("straight", [-1.0; N_JOINTS]), ("curled", targets)] {
        sim.set_motors(&motors);
        sim.advance(1.0).unwrap();
        let poses = sim.segment_poses();
        for d in 0..5 {
            let axis = [g.digit_axis_x[d], g.digit_axis_y[d], g.digit_axis_z[d]];
            let mut expect = [g.digit_base_x[d], g.digit_base_y[d], g.digit_base_z[d]];
            for s in 0..3 {
                let i = 3 * d + s;
                let pose = poses[i];
                let err = (0..3).map(|k| (pose.position[k] - expect[k]).abs());
                assert!(
                    err.fold(0.0, f64::max) < 2e-3,
                    "{case}: segment {} at {:?}, its parent's end at {expect:?}",
                    i + 1,
                    pose.position
                );
                let len = g.segment_length[i];
                let d = rotate(pose.rotation, axis.map(|a| a * len));
                expect = [0, 1, 2].map(|k| pose.position[k] + d[k]);
            }
            let tip_height = expect[1];
            if case == "curled" && d > 0 {
                assert!(tip_height > 0.3, "{case}: digit {d}'s tip at {tip_height}");
            } else if case == "straight" {
                assert!(
                    tip_height.abs() < 0.01,
                    "{case}: digit {d}'s tip at {tip_height}"
                );
            }
        }
    }
}

/// The body's quaternion gives the heading output, and a wheel rolling forward turns by the
/// distance over the exported wheel radius (within the tyre's slip).
#[test]
fn the_wheeled_orientation_and_wheel_angles_follow_the_motion() {
    let p = WheeledParams {
        noise: 0.0,
        start_heading: 30.0,
        ..WheeledParams::default()
    };
    let radius = p.arena().wheel_radius;
    let mut sim = WheeledSim::new(p).unwrap();
    sim.set_motors([0.5; 4]).unwrap();
    let mut turned = [0.0; 4];
    let mut last = sim.outputs().wheel_angle;
    let (x0, y0) = (sim.outputs().x, sim.outputs().y);
    for _ in 0..30 {
        sim.step(0.1).unwrap();
        let o = sim.outputs();
        let q = o.orientation;
        let heading = 2.0 * q[3].atan2(q[0]).to_degrees();
        let diff = fmu_plant::wheeled::wrap_deg(heading - o.heading);
        assert!(diff.abs() < 0.5, "quaternion {q:?}, heading {}", o.heading);
        for i in 0..4 {
            turned[i] += fmu_plant::wheeled::wrap_deg(o.wheel_angle[i] - last[i]);
        }
        last = o.wheel_angle;
    }
    let o = sim.outputs();
    let dist = ((o.x - x0).powi(2) + (o.y - y0).powi(2)).sqrt();
    assert!(dist > 1.0, "drove only {dist}");
    for (i, t) in turned.iter().enumerate() {
        let rolled = t.to_radians() * radius;
        assert!(
            (rolled - dist).abs() < 0.15 * dist,
            "wheel {}: turned {t} deg = {rolled} m, drove {dist} m",
            i + 1
        );
    }
}
