//! The byte layout of a serialized FMU state (`fmi2SerializeFMUstate`) and its decoding, which
//! treats every buffer as untrusted: magic, version, GUID, length, checksum, provenance tag,
//! then the model's own checks.

use super::bincode_options::bincode_opts;
use super::instance::{panic_message, Instance};
use super::machine::{Clock, MachineState};
use super::saved_state::{SavedState, STATE_MAGIC};
use super::state_provenance;
use crate::model::Values;
use crate::spec::VarType;
use serde::{Deserialize, Serialize};
use std::panic::{catch_unwind, AssertUnwindSafe};

/// First bytes of a serialized FMU state.
const SERIAL_MAGIC: &[u8; 8] = b"GOSFMUST";
/// Version of the serialized layout below; bump when it changes.
const SERIAL_VERSION: u32 = 2;

/// The serialized form of everything but the model (the model's bytes follow as a blob).
#[derive(Serialize, Deserialize)]
struct SerialState {
    clock: Clock,
    values: Values,
    model: Vec<u8>,
}

/// FNV-1a, to detect corrupted serialized states.
fn checksum(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325u64, |h, &b| {
        (h ^ b as u64).wrapping_mul(0x0100_0000_01b3)
    })
}

/// Layout: magic (8) | version u32 | GUID length u32 | GUID | payload length u64 |
/// FNV-1a of the payload u64 | provenance tag (32, [`state_provenance`]) | payload (bincode of
/// [`SerialState`]). Little endian. The checksum tells corruption; the tag tells whether this
/// process wrote the bytes.
pub(super) fn serialize_state(s: &SavedState) -> Result<Vec<u8>, String> {
    use bincode::Options;
    let payload = bincode_opts(u64::MAX)
        .serialize(&SerialState {
            clock: s.clock,
            values: s.values.clone(),
            model: s.model.serialize()?,
        })
        .map_err(|e| e.to_string())?;
    let mut out = Vec::with_capacity(payload.len() + 64);
    out.extend_from_slice(SERIAL_MAGIC);
    out.extend_from_slice(&SERIAL_VERSION.to_le_bytes());
    out.extend_from_slice(&(s.guid.len() as u32).to_le_bytes());
    out.extend_from_slice(s.guid.as_bytes());
    out.extend_from_slice(&(payload.len() as u64).to_le_bytes());
    out.extend_from_slice(&checksum(&payload).to_le_bytes());
    out.extend_from_slice(&state_provenance::tag(s.guid.as_bytes(), &payload));
    out.extend_from_slice(&payload);
    Ok(out)
}

/// A decoded state, and the note of [`crate::Model::adopt_foreign`] if it came from elsewhere
/// and its continuation is not bit-identical.
pub(super) fn deserialize_state(
    inst: &Instance,
    bytes: &[u8],
) -> Result<(SavedState, Option<String>), String> {
    use bincode::Options;
    let mut rest = bytes;
    let mut take = |n: usize, what: &str| -> Result<&[u8], String> {
        if rest.len() < n {
            return Err(format!(
                "truncated ({} bytes) while reading the {what}",
                bytes.len()
            ));
        }
        let (a, b) = rest.split_at(n);
        rest = b;
        Ok(a)
    };
    if take(8, "magic")? != SERIAL_MAGIC {
        return Err("not a serialized FMU state of this FMU family (bad magic)".into());
    }
    let version = u32::from_le_bytes(take(4, "version")?.try_into().unwrap());
    if version != SERIAL_VERSION {
        return Err(format!(
            "format version {version}, expected {SERIAL_VERSION}"
        ));
    }
    let glen = u32::from_le_bytes(take(4, "GUID length")?.try_into().unwrap()) as usize;
    let guid = take(glen, "GUID")?;
    if guid != inst.spec.guid.as_bytes() {
        return Err(format!(
            "state of another model (GUID {}), this is {} {}",
            String::from_utf8_lossy(guid),
            inst.spec.model_identifier,
            inst.spec.guid
        ));
    }
    let plen = u64::from_le_bytes(take(8, "payload length")?.try_into().unwrap());
    let sum = u64::from_le_bytes(take(8, "checksum")?.try_into().unwrap());
    let tag = take(state_provenance::TAG_LEN, "provenance tag")?;
    if plen != rest.len() as u64 {
        return Err(format!(
            "payload length {plen} but {} bytes follow (truncated?)",
            rest.len()
        ));
    }
    let payload = rest;
    if checksum(payload) != sum {
        return Err("checksum mismatch (corrupted)".into());
    }
    let s: SerialState = bincode_opts(payload.len() as u64)
        .deserialize(payload)
        .map_err(|e| e.to_string())?;
    let spec = inst.spec;
    let counts = [
        (s.values.reals.len(), spec.count(VarType::Real)),
        (s.values.integers.len(), spec.count(VarType::Integer)),
        (s.values.booleans.len(), spec.count(VarType::Boolean)),
        (s.values.strings.len(), spec.count(VarType::String)),
    ];
    if counts.iter().any(|(a, b)| a != b) {
        return Err("value counts do not match the model".into());
    }
    // fmi2GetFMUstate is refused in state fatal and all clock times are finite, so a state
    // claiming otherwise is forged or corrupted; restoring it would lock the instance in
    // fatal (found by fuzzing: tests/tests/runtime_forged_state.rs).
    let c = &s.clock;
    if c.state == MachineState::Fatal {
        return Err("the state claims machine state fatal (never saved)".into());
    }
    if !(c.time.is_finite()
        && c.start_time.is_finite()
        && c.last_successful_time.is_finite()
        && c.stop_time.is_none_or(f64::is_finite))
    {
        return Err("the state holds a non-finite time".into());
    }
    let trusted = state_provenance::verify(guid, payload, tag);
    // The model-side decoding reads untrusted bytes: a panic there rejects the state instead of
    // making the instance fatal (nothing of the instance has been touched yet).
    let decoded = catch_unwind(AssertUnwindSafe(|| {
        let mut model = inst.model.deserialize(&s.model)?;
        model
            .check_restored(&s.values)
            .map_err(|e| format!("inconsistent state: {e}"))?;
        let note = if trusted {
            None
        } else {
            model.adopt_foreign(&s.values).map_err(|e| {
                format!("state from elsewhere (not written by this process) not adoptable: {e}")
            })?
        };
        Ok::<_, String>((model, note))
    }));
    let (model, note) = decoded.map_err(|p| {
        format!(
            "state rejected, checking it panicked: {}",
            panic_message(&*p)
        )
    })??;
    let saved = SavedState {
        magic: STATE_MAGIC,
        guid: spec.guid.as_str(),
        clock: s.clock,
        values: s.values,
        model,
    };
    Ok((saved, note))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn checksum_sees_every_byte() {
        let a = checksum(b"hello world");
        for i in 0..11 {
            let mut b = *b"hello world";
            b[i] ^= 1;
            assert_ne!(checksum(&b), a);
        }
    }
}
