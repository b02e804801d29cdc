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

/// Digest of the golden run: `saw` (A = 2°, MODEL.md §6 defaults), Kl = +0.3, 20 m/s, hold,
/// 3 s of RK4 at 1 ms, `paper` preset; [`state_digest`] of the final state.
///
/// The same number must come out natively and on wasm (`tests/golden.rs` and the wasm
/// crate's tests compare it with `tests/golden_value.rs`): a change means the results changed
/// bit for bit.
pub fn golden_run_digest() -> u64 {
    use crate::inputs::{Inputs, Longitudinal, RearSteer};
    use crate::integrate::Method;
    use crate::params::Params;
    use crate::run::{run_scenario, RunConfig};
    use crate::scenario::{Scenario, ScenarioKind};

    let params = Params::paper();
    let base = Inputs { steer_front_rad: 0.0, rear_steer: RearSteer::Ratio(0.3), longitudinal: Longitudinal::Hold };
    let drive = Scenario::new(ScenarioKind::Saw).with_amplitude_deg(2.0).drive(base);
    let cfg = RunConfig { duration_s: 3.0, dt_s: 1.0e-3, method: Method::Rk4, every: 1 };
    // Through the non-generic `run_scenario`: the same RK4 run, one compiled copy in the wasm.
    match run_scenario(&params, &State::straight(20.0), &drive, &cfg, None, &mut |_| {}) {
        Ok(summary) => state_digest(&summary.final_state),
        // The golden run is inside every range; an error here is itself a change of results.
        Err(_) => 0,
    }
}
