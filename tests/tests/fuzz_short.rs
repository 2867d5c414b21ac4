//! Short, seeded version of the FMU state deserialization fuzz target (the long one:
//! `gos_fuzz run state:<FMU>` in tests/fuzz): mutated serialized states of Homeokinesis1,
//! Postprocessing4 and WheeledRobot through `fmi2DeSerializeFMUstate` must be rejected with
//! fmi2Error and a log line naming the call; states that stay decodable must restore and step
//! without crashing.
//!
//! Forged states (payload changed AND the header's length and checksum recomputed) that make
//! a model panic later are counted as "contained": the export layer's panic guard turns the
//! panic into fmi2Fatal with a log line. They are printed, not failed (see tests/fuzz/README.md).

use system_tests::fuzz_state::{generate, Outcome, StateFuzz};
use system_tests::Fmu;

fn short(id: &str, n: u64) {
    let fmu = Fmu::load(id);
    let mut f = StateFuzz::new(&fmu);
    let (mut acc, mut rej, mut contained, mut findings) = (0, 0, 0, Vec::new());
    for i in 0..n {
        let input = generate(&f.mutator, 1, i);
        match f.run(&input) {
            Outcome::Accepted => acc += 1,
            Outcome::Rejected => rej += 1,
            Outcome::Contained(_) => contained += 1,
            Outcome::Finding(m) => findings.push((i, m)),
        }
    }
    eprintln!("{id}: {n} states, {acc} accepted, {rej} rejected, {contained} contained panics, {} findings", findings.len());
    assert!(findings.is_empty(), "{id} (seed 1): {findings:?}");
    // Most mutations must reach a check and be rejected; a few stay valid.
    assert!(rej > n / 2, "{id}: only {rej} of {n} rejected");
}

#[test]
fn fuzz_short_state_homeokinesis1() {
    short("Homeokinesis1", 2000);
}

#[test]
fn fuzz_short_state_postprocessing4() {
    short("Postprocessing4", 2000);
}

#[test]
fn fuzz_short_state_wheeled_robot() {
    short("WheeledRobot", 1000);
}

/// The raw (header-checked) path alone: no mutation of a whole buffer may ever be accepted
/// unless it left the bytes identical to a seed; all must be fmi2Error.
#[test]
fn raw_corruption_is_always_rejected() {
    let fmu = Fmu::load("Homeokinesis1");
    let mut f = StateFuzz::new(&fmu);
    let m = f.mutator.clone();
    let mut rng = system_tests::mutate::Rng::new(5);
    let mut rejected = 0;
    for _ in 0..1000 {
        let mut data = rng.pick(&m.corpus).clone();
        m.byte_mutation(&mut rng, &mut data, None);
        if m.corpus.contains(&data) {
            continue;
        }
        assert_eq!(
            f.run(&data),
            Outcome::Rejected,
            "accepted corrupted state {data:?}"
        );
        rejected += 1;
    }
    assert!(rejected > 900);
}
