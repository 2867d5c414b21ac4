//! Fuzz target: FMU state deserialization through the C ABI (`fmi2DeSerializeFMUstate`).
//!
//! Seeds are real serialized states of an FMU (after 0, 1 and 7 steps). Mutations are either
//! raw byte mutations of the whole buffer (the header checks must reject them) or mutations of
//! the bincode payload with the length and FNV-1a checksum of the header fixed up, so that the
//! payload decoder of the export layer and of the model are really exercised. A buffer that is
//! still accepted is restored into a fresh initialized instance and stepped: that must not
//! panic (`fmi2Fatal`) or crash either.

use crate::mutate::{Mutator, Rng};
use crate::{Fmu, Instance};
use fmi2::abi::Fmi2Status;

/// Length of the provenance tag in the header.
const TAG_LEN: usize = 32;

/// Where the payload starts. Header layout of the export layer: magic (8) | version u32 |
/// GUID len u32 | GUID | payload len u64 | FNV-1a u64 | provenance tag (32) | payload.
pub fn payload_offset(bytes: &[u8]) -> Option<usize> {
    let glen = u32::from_le_bytes(bytes.get(12..16)?.try_into().ok()?) as usize;
    let off = 16 + glen + 16 + TAG_LEN;
    (off <= bytes.len()).then_some(off)
}

fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, &b| {
        (h ^ b as u64).wrapping_mul(0x0100_0000_01b3)
    })
}

/// Rewrites the payload length and checksum of `bytes` to match its payload (what a forger
/// can do; the provenance tag needs the process's key, so it stays as it was).
pub fn fix_header(bytes: &mut [u8]) {
    if let Some(off) = payload_offset(bytes) {
        let plen = (bytes.len() - off) as u64;
        let sum = fnv1a(&bytes[off..]);
        let at = off - TAG_LEN;
        bytes[at - 16..at - 8].copy_from_slice(&plen.to_le_bytes());
        bytes[at - 8..at].copy_from_slice(&sum.to_le_bytes());
    }
}

/// What one input did.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum Outcome {
    /// `fmi2Error` (the expected answer to garbage).
    Rejected,
    /// Accepted (the mutation kept the state valid) and the restored instance behaved.
    Accepted,
    /// Accepted as a state from elsewhere (its provenance tag does not verify: the payload
    /// was changed and the checksum recomputed): the model rebuilt what it cannot validate,
    /// `fmi2DeSerializeFMUstate` returned fmi2Warning with a log line, and the restored
    /// instance behaved.
    Adopted,
    /// A bug: the message says what happened.
    Finding(String),
}

/// The state fuzzer of one FMU: seeds and a long-lived instance for the deserialize calls.
pub struct StateFuzz<'f> {
    fmu: &'f Fmu,
    inst: Instance<'f>,
    /// Communication step of the FMU's default experiment.
    h: f64,
    /// Serialized states used as seeds.
    pub mutator: Mutator,
}

fn step_size(fmu: &Fmu) -> f64 {
    fmu.xml
        .split("stepSize=\"")
        .nth(1)
        .and_then(|r| r.split('"').next()?.parse().ok())
        .unwrap_or(0.1)
}

impl<'f> StateFuzz<'f> {
    /// Seeds from real states of `fmu` after 0, 1 and 7 steps.
    pub fn new(fmu: &'f Fmu) -> StateFuzz<'f> {
        let h = step_size(fmu);
        let mut i = fmu.instantiate("seed");
        i.init(0.0);
        let mut seeds = Vec::new();
        let mut t = 0.0;
        for n in 0..8 {
            if n == 0 || n == 1 || n == 7 {
                let mut s = i.get_state();
                seeds.push(i.serialize_state(s));
                i.free_state(&mut s);
            }
            assert_eq!(i.do_step(t, h), Fmi2Status::Ok, "{:?}", i.log());
            t += h;
        }
        // The seeds must round-trip, or every mutation result would be meaningless.
        for s in &seeds {
            let (st, mut p) = i.deserialize_state(s);
            assert_eq!(st, Fmi2Status::Ok, "seed state rejected: {:?}", i.log());
            i.free_state(&mut p);
        }
        drop(i);
        StateFuzz {
            fmu,
            inst: fmu.instantiate("fuzz"),
            h,
            mutator: Mutator::new(seeds),
        }
    }

    /// Input of iteration `i` of a campaign with `seed`.
    pub fn generate(&self, seed: u64, i: u64) -> Vec<u8> {
        generate(&self.mutator, seed, i)
    }

    /// Runs one input.
    pub fn run(&mut self, bytes: &[u8]) -> Outcome {
        self.inst.clear_log();
        let (st, mut s) = self.inst.deserialize_state(bytes);
        match st {
            Fmi2Status::Error => {
                let named = self
                    .inst
                    .log()
                    .iter()
                    .any(|m| m.message.contains("fmi2DeSerializeFMUstate"));
                if !s.is_null() {
                    return Outcome::Finding("fmi2Error but a state was returned".into());
                }
                if !named {
                    return Outcome::Finding(format!(
                        "fmi2Error without a log line naming the call: {:?}",
                        self.inst.log()
                    ));
                }
                Outcome::Rejected
            }
            Fmi2Status::Ok | Fmi2Status::Warning => {
                let warned = st == Fmi2Status::Warning;
                if warned
                    && !self
                        .inst
                        .logged(Fmi2Status::Warning, "fmi2DeSerializeFMUstate")
                {
                    self.inst.free_state(&mut s);
                    return Outcome::Finding(format!(
                        "fmi2Warning without a log line naming the call: {:?}",
                        self.inst.log()
                    ));
                }
                let out = match self.exercise(s) {
                    Outcome::Accepted if warned => Outcome::Adopted,
                    o => o,
                };
                self.inst.free_state(&mut s);
                out
            }
            other => {
                let log = self.inst.log();
                // A fatal instance can not be used further: start a new one.
                self.inst = self.fmu.instantiate("fuzz");
                Outcome::Finding(format!(
                    "fmi2DeSerializeFMUstate returned {other:?}: {log:?}"
                ))
            }
        }
    }

    /// Restores an accepted state into a fresh instance and steps it a few times from each
    /// communication point a seed had (0, h, 7h: the restored clock decides which is legal;
    /// an illegal one is an fmi2Error, which is fine).
    fn exercise(&mut self, s: fmi2::abi::Fmi2FmuState) -> Outcome {
        let mut fresh = self.fmu.instantiate("restored");
        fresh.init(0.0);
        for t0 in [0.0, self.h, 7.0 * self.h] {
            // States are portable between instances of one model.
            if fresh.set_state(s) != Fmi2Status::Ok {
                return Outcome::Finding(format!("accepted state not settable: {:?}", fresh.log()));
            }
            let mut t = t0;
            for _ in 0..3 {
                let st = fresh.do_step(t, self.h);
                match st {
                    Fmi2Status::Ok | Fmi2Status::Warning => t += self.h,
                    Fmi2Status::Error | Fmi2Status::Discard => break,
                    Fmi2Status::Fatal | Fmi2Status::Pending => {
                        return Outcome::Finding(format!(
                            "doStep({t}) after restoring an accepted state returned {st:?}: {:?}",
                            fresh.log()
                        ))
                    }
                }
            }
        }
        Outcome::Accepted
    }
}

/// Input of iteration `i` of a campaign with `seed`, from the seed states in `m`.
pub fn generate(m: &Mutator, seed: u64, i: u64) -> Vec<u8> {
    let mut rng = Rng::for_iteration(seed, i);
    let mut data = rng.pick(&m.corpus).clone();
    let n = 1 + rng.below(4);
    if rng.one_in(4) {
        // Raw: the header checks (magic, version, GUID, length, checksum) must catch it.
        for _ in 0..n {
            m.byte_mutation(&mut rng, &mut data, None);
        }
    } else if let Some(off) = payload_offset(&data) {
        // Payload mutations with a consistent header: the decoders see them.
        let mut payload = data.split_off(off);
        for _ in 0..n {
            m.byte_mutation(&mut rng, &mut payload, None);
        }
        if rng.one_in(8) {
            payload.truncate(rng.below(payload.len() + 1));
        }
        data.extend_from_slice(&payload);
        fix_header(&mut data);
    }
    data
}
