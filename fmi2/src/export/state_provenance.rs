//! Provenance of serialized FMU states: a keyed BLAKE3 tag that only this process can make.
//!
//! A serialized state may come from anywhere (a file, another process, edited bytes). The
//! models check what they can (`Model::check_restored`), but a physics engine's internal
//! bookkeeping (solver and island indices) cannot be validated from outside, and a forged index
//! there aborts the host. The tag lets the export layer tell "serialized by this process" (the
//! bytes are exactly what one of our FMUs wrote: restored as they are, bit-identical) from
//! "anything else" (the model rebuilds such data from validated quantities,
//! `Model::adopt_foreign`).
//!
//! The key is derived from the kernel's per-process random bytes (`AT_RANDOM`) on Linux, so
//! every copy of every FMU of this project loaded into one process shares it and states move
//! freely between copies (fmpy extracts each FMU into its own folder). Elsewhere the key is
//! random per loaded library.

use std::sync::OnceLock;

/// Length of the tag in the serialized header.
pub(crate) const TAG_LEN: usize = 32;

const CONTEXT: &str = "gos-fmu 2026-12 serialized FMU state tag v1";

fn process_secret() -> [u8; 32] {
    #[cfg(target_os = "linux")]
    {
        // SAFETY: getauxval has no preconditions; AT_RANDOM, when present, points at 16 bytes
        // the kernel placed on the initial stack, readable for the whole process lifetime.
        let p = unsafe { libc::getauxval(libc::AT_RANDOM) } as *const u8;
        if !p.is_null() {
            let mut s = [0u8; 32];
            // SAFETY: see above; 16 readable bytes.
            s[..16].copy_from_slice(unsafe { std::slice::from_raw_parts(p, 16) });
            return s;
        }
    }
    random_per_library()
}

/// 256 bits from std's randomly keyed hasher (seeded from the OS once per thread).
fn random_per_library() -> [u8; 32] {
    use std::hash::{BuildHasher, RandomState};
    let mut s = [0u8; 32];
    for (i, chunk) in s.chunks_mut(8).enumerate() {
        chunk.copy_from_slice(&RandomState::new().hash_one(i).to_le_bytes());
    }
    s
}

fn key() -> &'static [u8; 32] {
    static KEY: OnceLock<[u8; 32]> = OnceLock::new();
    // Derived, so that the tag reveals nothing about AT_RANDOM (glibc's stack-guard source).
    KEY.get_or_init(|| blake3::derive_key(CONTEXT, &process_secret()))
}

/// The tag of a state's GUID and payload.
pub(crate) fn tag(guid: &[u8], payload: &[u8]) -> [u8; TAG_LEN] {
    let mut h = blake3::Hasher::new_keyed(key());
    h.update(&(guid.len() as u64).to_le_bytes());
    h.update(guid);
    h.update(payload);
    *h.finalize().as_bytes()
}

/// Whether `tag` was made by this process for exactly this GUID and payload (constant time).
pub(crate) fn verify(guid: &[u8], payload: &[u8], tag_bytes: &[u8]) -> bool {
    let Ok(t) = <[u8; TAG_LEN]>::try_from(tag_bytes) else {
        return false;
    };
    blake3::Hash::from(tag(guid, payload)) == blake3::Hash::from(t)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_tag_verifies_only_its_own_guid_and_payload() {
        let t = tag(b"guid", b"payload");
        assert!(verify(b"guid", b"payload", &t));
        assert!(!verify(b"guid", b"payloaD", &t));
        assert!(!verify(b"guiD", b"payload", &t));
        // The GUID length is framed: moving a byte between GUID and payload changes the tag.
        assert!(!verify(b"gui", b"dpayload", &t));
        let mut bad = t;
        bad[31] ^= 1;
        assert!(!verify(b"guid", b"payload", &bad));
        assert!(!verify(b"guid", b"payload", &t[..31]));
    }

    #[test]
    fn the_key_is_secret_material_not_a_constant() {
        // AT_RANDOM is present on every Linux kernel this runs on; the fallback differs per
        // call, so two keys of the fallback never agree.
        #[cfg(target_os = "linux")]
        assert_ne!(
            unsafe { libc::getauxval(libc::AT_RANDOM) },
            0,
            "AT_RANDOM missing"
        );
        assert_ne!(random_per_library(), random_per_library());
        assert_ne!(key(), &[0u8; 32]);
    }
}
