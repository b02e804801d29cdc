//! Determinism guard: FNV-1a (64-bit) over the IEEE-754 bits of a state.

use crate::state::State;

const OFFSET: u64 = 0xcbf2_9ce4_8422_2325;
const PRIME: u64 = 0x0000_0100_0000_01b3;

/// FNV-1a of a byte stream, continuing from `hash`.
pub fn fnv1a(mut hash: u64, bytes: &[u8]) -> u64 {
    for &b in bytes {
        hash ^= b as u64;
        hash = hash.wrapping_mul(PRIME);
    }
    hash
}

/// FNV-1a over the little-endian bits of t and the ten states.
pub fn state_digest(state: &State) -> u64 {
    let mut h = fnv1a(OFFSET, &state.t_s.to_bits().to_le_bytes());
    for x in state.vector() {
        h = fnv1a(h, &x.to_bits().to_le_bytes());
    }
    h
}

/// FNV-1a over the little-endian bits of a sequence of f64 values.
pub fn values_digest(values: impl IntoIterator<Item = f64>) -> u64 {
    values.into_iter().fold(OFFSET, |h, x| fnv1a(h, &x.to_bits().to_le_bytes()))
}
