//! The bincode options of every byte form of this layer: the FMU state's envelope
//! (`state_codec`) and the model's own bytes (`erased_model`).

/// bincode options used for every (de)serialization: fixed-width integers, and a byte limit
/// on reading so that a garbage length prefix can not make us allocate without bound.
pub(super) fn bincode_opts(limit: u64) -> impl bincode::Options {
    use bincode::Options;
    bincode::DefaultOptions::new()
        .with_fixint_encoding()
        .with_little_endian()
        .with_limit(limit)
        .reject_trailing_bytes()
}
