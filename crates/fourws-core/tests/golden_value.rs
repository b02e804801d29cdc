pub const GOLDEN_DIGEST: u64 = 0x99f4_540a_059c_9d88;
