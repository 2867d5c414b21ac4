//! FMU states taken and freed in a loop do not grow the resident set: 10,000 get/free (and
//! serialize/deserialize/free) cycles per FMU, RSS from /proc/self/statm after a warm-up and at
//! the end, within a margin far below what one leaked state per cycle would cost.

use system_tests::Fmu;

fn rss_bytes() -> u64 {
    let s = std::fs::read_to_string("/proc/self/statm").unwrap();
    let pages: u64 = s.split_whitespace().nth(1).unwrap().parse().unwrap();
    pages * 4096
}

fn states_loop(id: &str, n: usize, serialize: bool) -> (u64, u64, usize) {
    let f = Fmu::load(id);
    let mut i = f.instantiate("rss");
    i.init(0.0);
    assert_eq!(i.do_step(0.0, 0.1), fmi2::abi::Fmi2Status::Ok);
    let mut size = 0;
    let mut one = |i: &mut system_tests::Instance| {
        let mut s = i.get_state();
        if serialize {
            let b = i.serialize_state(s);
            size = b.len();
            let (_, mut t) = i.deserialize_state(&b);
            i.free_state(&mut t);
        }
        i.free_state(&mut s);
    };
    for _ in 0..200 {
        one(&mut i);
    }
    let before = rss_bytes();
    for _ in 0..n {
        one(&mut i);
    }
    (before, rss_bytes(), size)
}

#[test]
fn ten_thousand_states_do_not_grow_the_resident_set() {
    for (id, ser) in [
        ("WheeledRobot", false),
        ("WheeledRobot", true),
        ("Homeokinesis15", true),
        ("Postprocessing4", true),
    ] {
        let (before, after, size) = states_loop(id, 10_000, ser);
        let growth = after as i64 - before as i64;
        eprintln!(
            "{id} (serialize {ser}, {size} B serialized): RSS {:.1} MB -> {:.1} MB ({:+.2} MB) over 10,000 states",
            before as f64 / 1e6,
            after as f64 / 1e6,
            growth as f64 / 1e6
        );
        // One leaked state per cycle would be >= 10,000 x (size, or a few KB): tens of MB.
        assert!(growth < 4 << 20, "{id}: RSS grew by {growth} bytes");
    }
}
