//! Short, seeded version of the FMU state deserialization fuzz target (the long one:
//! `gos_fuzz run state:<FMU>` in tests/fuzz): mutated serialized states of Homeokinesis1,
//! Preprocessing4, Postprocessing4, Primitives4, WheeledRobot and Hand through `fmi2DeSerializeFMUstate` must be rejected with
//! fmi2Error and a log line naming the call; states that stay decodable must restore and step
//! without crashing.
//!
//! Forged states (payload changed AND the header's length and checksum recomputed) carry a
//! provenance tag that no longer verifies: they are either rejected by the model's checks or
//! adopted as states from elsewhere (the plants rebuild their physics world; fmi2Warning).

use system_tests::fuzz_state::{generate, payload_offset, Outcome, StateFuzz};
use system_tests::Fmu;

fn short(id: &str, n: u64) {
    let fmu = Fmu::load(id);
    let mut f = StateFuzz::new(&fmu);
    let (mut acc, mut rej, mut adopted, mut findings) = (0, 0, 0, Vec::new());
    for i in 0..n {
        let input = generate(&f.mutator, 1, i);
        match f.run(&input) {
            Outcome::Accepted => acc += 1,
            Outcome::Rejected => rej += 1,
            Outcome::Adopted => adopted += 1,
            Outcome::Finding(m) => findings.push((i, m)),
        }
    }
    eprintln!("{id}: {n} states, {acc} accepted, {rej} rejected, {adopted} adopted as foreign, {} findings", findings.len());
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
fn fuzz_short_state_preprocessing4() {
    short("Preprocessing4", 2000);
}

#[test]
fn fuzz_short_state_primitives4() {
    short("Primitives4", 2000);
}

#[test]
fn fuzz_short_state_wheeled_robot() {
    short("WheeledRobot", 1000);
}

#[test]
fn fuzz_short_state_hand() {
    short("Hand", 500);
}

/// The raw (header-checked) path alone: no mutation of a whole buffer may ever be accepted
/// unless it left the bytes identical to a seed, or changed only the provenance tag (then the
/// intact, checksummed payload is a state from elsewhere: Homeokinesis1 is plain data, fully
/// checked, and restores without a warning); all others must be fmi2Error.
#[test]
fn raw_corruption_is_always_rejected() {
    let fmu = Fmu::load("Homeokinesis1");
    let mut f = StateFuzz::new(&fmu);
    let m = f.mutator.clone();
    let mut rng = system_tests::mutate::Rng::new(5);
    let (mut rejected, mut tag_only) = (0, 0);
    for _ in 0..1000 {
        let seed = rng.pick(&m.corpus).clone();
        let mut data = seed.clone();
        m.byte_mutation(&mut rng, &mut data, None);
        if m.corpus.contains(&data) {
            continue;
        }
        let off = payload_offset(&seed).unwrap();
        let only_tag = data.len() == seed.len()
            && data[..off - 32] == seed[..off - 32]
            && data[off..] == seed[off..];
        let expected = if only_tag {
            tag_only += 1;
            Outcome::Accepted
        } else {
            rejected += 1;
            Outcome::Rejected
        };
        assert_eq!(f.run(&data), expected, "corrupted state {data:?}");
    }
    assert!(rejected > 900, "{rejected}");
    assert!(tag_only > 0, "no mutation hit the tag");
}
