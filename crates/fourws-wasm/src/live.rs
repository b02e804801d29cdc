//! The live simulator: up to four vehicles under the same driver inputs, each with its own
//! Kl, advanced once per animation frame into a preallocated sample buffer.

use crate::params_js::params_from_js;
use fourws_core::channels::{self, N_CHANNELS};
use fourws_core::inputs::{KL_MAX, SPEED_MAX_M_S, STEER_MAX_RAD};
use fourws_core::run::{outputs_at, step_with};
use fourws_core::scenario::Drive;
use fourws_core::stability::rk4_step_bound_s;
use fourws_core::state::spun;
use fourws_core::tyre::wheel_past_peak;
use fourws_core::{Inputs, Longitudinal, Outputs, Params, RearSteer, Scenario, ScenarioKind, State};
use wasm_bindgen::prelude::*;

/// Most vehicles at once.
pub const MAX_VEHICLES: usize = 4;
/// Internal fixed step (MODEL.md §7), s.
pub const DT_S: f64 = 1.0e-3;
/// Longest frame advanced in one call, s: a background tab cannot explode the step count.
pub const FRAME_DT_MAX_S: f64 = 0.25;
const MAX_SUBSTEPS: usize = (FRAME_DT_MAX_S / DT_S) as usize + 1;
/// Longest prediction horizon, s.
pub const PREDICT_MAX_S: f64 = 20.0;
const PREDICT_MAX_POINTS: usize = 2001;
/// Longest prediction step, s.
pub const PREDICT_DT_MAX_S: f64 = 0.1;
/// Most RK4 substeps between two prediction points (a 100 ms point at the 1 ms the live run
/// steps at; only cars far stiffer than any road car's need as many).
const PREDICT_SUBSTEPS_MAX: f64 = 100.0;
/// A prediction seed (writePredictionSeed / predictFromSeed): the vehicle count, the steering as
/// frozen for the prediction, the target speed and the time, then per vehicle slot its state
/// (t, X, Y, ψ, u, v, r, φ, p, θ, q), Kl and status code.
const SEED_HEAD: usize = 4;
const SEED_PER_VEHICLE: usize = 13;
const SEED_LEN: usize = SEED_HEAD + MAX_VEHICLES * SEED_PER_VEHICLE;

/// Vehicle status codes (see `statusMessage`).
const OK: u8 = 0;
const PAST_PEAK: u8 = 1;
const SPUN: u8 = 2;
const STOPPED: u8 = 3;

/// What the driver does now: manual steer or a scenario started at `t0`, shared by all vehicles.
#[derive(Clone, Copy)]
struct LiveDrive {
    steer_rad: f64,
    preset: Option<(Scenario<'static>, f64)>,
    kl: f64,
    target_m_s: f64,
}

impl Drive for LiveDrive {
    fn inputs_at(&self, t_s: f64) -> Inputs {
        let steer = match self.preset {
            Some((sc, t0)) => sc.steer_rad(t_s - t0),
            None => self.steer_rad,
        };
        Inputs {
            steer_front_rad: steer,
            rear_steer: RearSteer::Ratio(self.kl),
            longitudinal: Longitudinal::Track { target_m_s: self.target_m_s },
        }
    }
}

/// The live simulation behind the page. Call `free()` when discarding it.
#[wasm_bindgen]
pub struct Simulator {
    params: Params,
    vehicles: usize,
    kl: [f64; MAX_VEHICLES],
    states: [State; MAX_VEHICLES],
    status: [u8; MAX_VEHICLES],
    messages: [String; MAX_VEHICLES],
    steer_rad: f64,
    preset: Option<(Scenario<'static>, f64)>,
    target_m_s: f64,
    start_speed_m_s: f64,
    sample_every: u32,
    substep: u64,
    carry_s: f64,
    time_s: f64,
    samples: Vec<f64>,
    latest: Vec<f64>,
    prediction: Vec<f64>,
    seed: [f64; SEED_LEN],
    status_codes: Vec<f64>,
}

/// `t` with three decimals, as `{:.3}` writes it for a time ≥ 0, without pulling in the
/// formatter's exact-precision float code (several KB of wasm) for this one message.
fn millis(t: f64) -> String {
    if !(t.is_finite() && (0.0..1e12).contains(&t)) {
        return crate::num::display(t);
    }
    let ms = (t * 1000.0).round() as u64;
    format!("{}.{:03}", ms / 1000, ms % 1000)
}

fn check(name: &str, value: f64, min: f64, max: f64, unit: &str) -> Result<(), JsError> {
    if value.is_finite() && value >= min && value <= max {
        Ok(())
    } else {
        let n = crate::num::Disp;
        Err(JsError::new(&format!("{name} = {} is outside its allowed range [{}, {}]{unit}", n(value), n(min), n(max))))
    }
}

#[wasm_bindgen]
impl Simulator {
    /// A simulator with `params` (paper defaults for missing fields) and 1–4 vehicles, at rest
    /// at the origin moving at 20 m/s, target speed 20 m/s.
    #[wasm_bindgen(constructor)]
    pub fn new(params: JsValue, vehicles: Option<usize>) -> Result<Simulator, JsError> {
        let params = params_from_js(&params)?;
        let n = vehicles.unwrap_or(1);
        check("vehicles", n as f64, 1.0, MAX_VEHICLES as f64, "")?;
        let mut sim = Simulator {
            params,
            vehicles: n,
            kl: [0.0; MAX_VEHICLES],
            states: [State::straight(20.0); MAX_VEHICLES],
            status: [OK; MAX_VEHICLES],
            messages: Default::default(),
            steer_rad: 0.0,
            preset: None,
            target_m_s: 20.0,
            start_speed_m_s: 20.0,
            sample_every: 10,
            substep: 0,
            carry_s: 0.0,
            time_s: 0.0,
            samples: vec![0.0; MAX_SUBSTEPS * MAX_VEHICLES * N_CHANNELS],
            latest: vec![0.0; MAX_VEHICLES * N_CHANNELS],
            prediction: vec![0.0; MAX_VEHICLES * PREDICT_MAX_POINTS * 2],
            seed: [0.0; SEED_LEN],
            status_codes: vec![0.0; 2 * MAX_VEHICLES],
        };
        sim.refresh_latest();
        Ok(sim)
    }

    /// Number of vehicles.
    #[wasm_bindgen(getter)]
    pub fn vehicles(&self) -> usize {
        self.vehicles
    }

    /// Channels per sample.
    #[wasm_bindgen(getter)]
    pub fn channels(&self) -> usize {
        N_CHANNELS
    }

    /// Simulated time, s.
    #[wasm_bindgen(getter)]
    pub fn time(&self) -> f64 {
        self.time_s
    }

    /// Substeps per recorded sample.
    #[wasm_bindgen(getter, js_name = sampleEvery)]
    pub fn sample_every(&self) -> u32 {
        self.sample_every
    }

    /// Sets the substeps per recorded sample (1–1000).
    #[wasm_bindgen(setter, js_name = sampleEvery)]
    pub fn set_sample_every(&mut self, n: u32) {
        self.sample_every = n.clamp(1, 1000);
    }

    /// Sets the number of vehicles (1–4); all restart from the start state.
    #[wasm_bindgen(js_name = setVehicles)]
    pub fn set_vehicles(&mut self, n: usize) -> Result<(), JsError> {
        check("vehicles", n as f64, 1.0, MAX_VEHICLES as f64, "")?;
        self.vehicles = n;
        self.reset(self.start_speed_m_s)
    }

    /// Sets vehicle `i`'s ratio Kl (−1…1).
    #[wasm_bindgen(js_name = setKl)]
    pub fn set_kl(&mut self, i: usize, kl: f64) -> Result<(), JsError> {
        check("vehicle", i as f64, 0.0, (MAX_VEHICLES - 1) as f64, "")?;
        check("kl", kl, -KL_MAX, KL_MAX, "")?;
        self.kl[i] = kl;
        self.refresh_latest();
        Ok(())
    }

    /// Sets the manual front road-wheel angle, degrees.
    #[wasm_bindgen(js_name = setSteerDeg)]
    pub fn set_steer_deg(&mut self, deg: f64) -> Result<(), JsError> {
        let lim = STEER_MAX_RAD.to_degrees();
        check("steer_deg", deg, -lim, lim, " degrees")?;
        self.steer_rad = deg.to_radians();
        self.refresh_latest();
        Ok(())
    }

    /// Sets the target speed of the speed tracker, m/s (0–60).
    #[wasm_bindgen(js_name = setSpeedTarget)]
    pub fn set_speed_target(&mut self, mps: f64) -> Result<(), JsError> {
        check("speed_target_m_s", mps, 0.0, SPEED_MAX_M_S, " m/s")?;
        self.target_m_s = mps;
        self.refresh_latest();
        Ok(())
    }

    /// `'manual'`, or a scenario that drives the steering from now on with amplitude `amplitude_deg`.
    #[wasm_bindgen(js_name = setPreset)]
    pub fn set_preset(&mut self, name: &str, amplitude_deg: f64) -> Result<(), JsError> {
        if name == "manual" {
            self.preset = None;
            self.refresh_latest();
            return Ok(());
        }
        let kind = ScenarioKind::from_name(name).filter(|k| *k != ScenarioKind::Table).ok_or_else(|| {
            JsError::new(&format!("preset '{name}' is not one of: manual, ramp, saw, halfsaw, step, sine, constant, none"))
        })?;
        let sc = Scenario::new(kind).with_amplitude_deg(amplitude_deg);
        sc.validate().map_err(crate::js_err)?;
        self.preset = Some((sc, self.time_s));
        self.refresh_latest();
        Ok(())
    }

    /// Replaces the parameters (validated); the state is kept.
    #[wasm_bindgen(js_name = setParams)]
    pub fn set_params(&mut self, params: JsValue) -> Result<(), JsError> {
        self.params = params_from_js(&params)?;
        self.refresh_latest();
        Ok(())
    }

    /// Back to t = 0: every vehicle at the origin heading +X at `speed_mps`.
    pub fn reset(&mut self, speed_mps: f64) -> Result<(), JsError> {
        check("speed", speed_mps, 0.0, SPEED_MAX_M_S, " m/s")?;
        self.start_speed_m_s = speed_mps;
        self.time_s = 0.0;
        self.carry_s = 0.0;
        self.substep = 0;
        self.states = [State::straight(speed_mps); MAX_VEHICLES];
        self.status = [OK; MAX_VEHICLES];
        for m in self.messages.iter_mut() {
            m.clear();
        }
        if let Some((_, t0)) = self.preset.as_mut() {
            *t0 = 0.0;
        }
        self.refresh_latest();
        Ok(())
    }

    /// Advances by `frame_dt_s` (clamped to [0, 0.25] s) in 1 ms substeps; returns the number
    /// of samples written per vehicle (readable at `samplesPtr()` until the next call).
    ///
    /// Stops early, after the substep in which a vehicle spins or stops (its status rises to 2
    /// or 3), and drops the rest of the frame's time: the page pauses there, where it happened,
    /// not up to a frame later (a long frame is up to 0.25 s of simulated time, in which a spun
    /// car turns on by tens of degrees).
    pub fn advance(&mut self, frame_dt_s: f64) -> usize {
        let dt = if frame_dt_s.is_finite() { frame_dt_s.clamp(0.0, FRAME_DT_MAX_S) } else { 0.0 };
        self.carry_s += dt;
        let n = ((self.carry_s + 1e-9) / DT_S).floor() as usize;
        let n = n.min(MAX_SUBSTEPS);
        self.carry_s = (self.carry_s - n as f64 * DT_S).max(0.0);
        let mut written = 0;
        let stride = self.vehicles * N_CHANNELS;
        let was = self.status;
        for _ in 0..n {
            let record = self.substep % self.sample_every as u64 == 0;
            let t_next = self.time_s + DT_S;
            for v in 0..self.vehicles {
                let drive = self.drive(v);
                let before = self.states[v];
                let base = written * stride + v * N_CHANNELS;
                if self.status[v] == STOPPED {
                    // A stopped vehicle repeats its last finite sample: never a NaN on screen.
                    if record {
                        self.copy_latest_into_samples(v, base);
                    }
                    continue;
                }
                match step_with(&self.params, &mut self.states[v], &drive, DT_S) {
                    Ok(out) => {
                        let sample = channels::sample(&before, &out);
                        if let Some(name) = channels::first_non_finite(&sample) {
                            self.states[v] = before;
                            self.stop(v, &format!("{name} became non-finite at t = {} s", millis(before.t_s)));
                            if record {
                                self.copy_latest_into_samples(v, base);
                            }
                            continue;
                        }
                        self.update_status(v, &out);
                        if record {
                            self.samples[base..base + N_CHANNELS].copy_from_slice(&sample);
                        }
                        // Keep every vehicle on the same clock, whatever rounding did.
                        self.states[v].t_s = t_next;
                    }
                    Err(e) => {
                        self.stop(v, &crate::num::error_text(&e));
                        if record {
                            self.copy_latest_into_samples(v, base);
                        }
                    }
                }
            }
            if record {
                written += 1;
            }
            self.substep += 1;
            self.time_s = t_next;
            if (0..self.vehicles).any(|v| self.status[v] >= SPUN && self.status[v] > was[v]) {
                self.carry_s = 0.0;
                break;
            }
        }
        self.refresh_latest();
        written
    }

    /// Byte offset of the samples of the last `advance`: `[sample][vehicle][channel]` f64.
    #[wasm_bindgen(js_name = samplesPtr)]
    pub fn samples_ptr(&self) -> usize {
        self.samples.as_ptr() as usize
    }

    /// Byte offset of each vehicle's sample at the current state: `[vehicle][channel]` f64.
    #[wasm_bindgen(js_name = latestPtr)]
    pub fn latest_ptr(&self) -> usize {
        self.latest.as_ptr() as usize
    }

    /// Byte offset of the vehicles' status codes (f64 each, as `status(i)`), then as many full-throttle
    /// flags (1 when `atFullThrottle(i)`), refreshed with `latestPtr()`.
    #[wasm_bindgen(js_name = statusPtr)]
    pub fn status_ptr(&self) -> usize {
        self.status_codes.as_ptr() as usize
    }

    /// Status of vehicle `i`: 0 ok, 1 tyre slip past its peak, 2 spun, 3 stopped (non-finite).
    pub fn status(&self, i: usize) -> u8 {
        self.status.get(i).copied().unwrap_or(OK)
    }

    /// Plain-language text of vehicle `i`'s status ('' when ok).
    #[wasm_bindgen(js_name = statusMessage)]
    pub fn status_message(&self, i: usize) -> String {
        match self.status(i) {
            PAST_PEAK => "outside the model's range: tyre slip past its peak — the paper's cubic tyre loses grip here".into(),
            SPUN => "vehicle spun: sideslip beyond 30° — press reset".into(),
            STOPPED => format!("stopped: {} — press reset", self.messages[i]),
            _ => String::new(),
        }
    }

    /// Predicts each vehicle's path over `horizon_s` (≤ 20 s) at step `dt_s` (5–100 ms) with the
    /// inputs held as they are now; returns points per vehicle (at `predictionPtr()`, x then y).
    /// RK4 at 100 ms follows the 1 ms path within a millimetre over 5 s from 5 m/s up for the
    /// paper's car; between two points a vehicle is stepped in substeps no longer than
    /// `fourws_core::stability::rk4_step_bound_s` (its fastest modes: slow speeds, stiff tyres or
    /// springs), where longer RK4 steps would be unstable.
    pub fn predict(&mut self, horizon_s: f64, dt_s: f64) -> usize {
        self.predict_paths(horizon_s, dt_s)
    }

    /// Writes what `predict` starts from into the seed buffer at `predictionSeedPtr()` (no
    /// allocation) and returns its length in f64s: a worker's Simulator with the same parameters
    /// predicts the same paths from it with `predictFromSeed`, off the page's main thread.
    #[wasm_bindgen(js_name = writePredictionSeed)]
    pub fn write_prediction_seed(&mut self) -> usize {
        let head = [self.vehicles as f64, self.frozen_steer(), self.target_m_s, self.time_s];
        self.seed[..SEED_HEAD].copy_from_slice(&head);
        for v in 0..self.vehicles {
            let s = &self.states[v];
            let d = &mut self.seed[SEED_HEAD + v * SEED_PER_VEHICLE..][..SEED_PER_VEHICLE];
            (d[0], d[1], d[2], d[3], d[4], d[5]) = (s.t_s, s.x_m, s.y_m, s.psi_rad, s.u_m_s, s.v_m_s);
            (d[6], d[7], d[8], d[9], d[10]) = (s.r_rad_s, s.phi_rad, s.p_rad_s, s.theta_rad, s.q_rad_s);
            (d[11], d[12]) = (self.kl[v], self.status[v] as f64);
        }
        SEED_LEN
    }

    /// Byte offset of the seed written by `writePredictionSeed` (fixed for the Simulator's life).
    #[wasm_bindgen(js_name = predictionSeedPtr)]
    pub fn prediction_seed_ptr(&self) -> usize {
        self.seed.as_ptr() as usize
    }

    /// Takes the vehicles, their states, Kl and status, the steering and the target speed from the
    /// seed at `predictionSeedPtr()`, put there by the caller (copied from the buffer of another
    /// Simulator with the same parameters after its `writePredictionSeed`), then predicts as
    /// `predict` does; the same seed gives the same points bit for bit, and nothing is allocated.
    /// Throws, and changes nothing, if the seed is not one: the vehicle count (1–4), a non-finite
    /// number, a status code.
    #[wasm_bindgen(js_name = predictFromSeed)]
    pub fn predict_from_seed(&mut self, horizon_s: f64, dt_s: f64) -> Result<usize, JsError> {
        let seed = &self.seed;
        let n = seed[0];
        let slots = &seed[SEED_HEAD..SEED_HEAD + (n.clamp(0.0, MAX_VEHICLES as f64) as usize) * SEED_PER_VEHICLE];
        let ok = (1.0..=MAX_VEHICLES as f64).contains(&n)
            && n.fract() == 0.0
            && seed[..SEED_HEAD].iter().chain(slots).all(|x| x.is_finite())
            && slots.chunks_exact(SEED_PER_VEHICLE).all(|f| (0.0..=3.0).contains(&f[12]) && f[12].fract() == 0.0);
        if !ok {
            return Err(JsError::new("prediction seed: needs 1-4 vehicles, finite numbers, status codes 0-3"));
        }
        let n = n as usize;
        (self.vehicles, self.steer_rad, self.preset, self.target_m_s, self.time_s) = (n, seed[1], None, seed[2], seed[3]);
        for v in 0..n {
            let f = &seed[SEED_HEAD + v * SEED_PER_VEHICLE..][..SEED_PER_VEHICLE];
            let s = &mut self.states[v];
            (s.t_s, s.x_m, s.y_m, s.psi_rad, s.u_m_s, s.v_m_s) = (f[0], f[1], f[2], f[3], f[4], f[5]);
            (s.r_rad_s, s.phi_rad, s.p_rad_s, s.theta_rad, s.q_rad_s) = (f[6], f[7], f[8], f[9], f[10]);
            self.kl[v] = f[11];
            self.status[v] = f[12] as u8;
        }
        Ok(self.predict_paths(horizon_s, dt_s))
    }

    /// Byte offset of the prediction: `[vehicle][point][x, y]` f64, 2001 points per vehicle slot.
    #[wasm_bindgen(js_name = predictionPtr)]
    pub fn prediction_ptr(&self) -> usize {
        self.prediction.as_ptr() as usize
    }

    /// Stride between vehicles in the prediction buffer, in points.
    #[wasm_bindgen(getter, js_name = predictionStride)]
    pub fn prediction_stride(&self) -> usize {
        PREDICT_MAX_POINTS
    }
}

impl Simulator {
    /// "If the inputs stay as they are": the steering now, a preset's frozen at its current value.
    #[inline(never)]
    fn frozen_steer(&self) -> f64 {
        self.drive(0).inputs_at(self.time_s).steer_front_rad
    }

    /// `predict`'s work, one copy of it for both exports (inlining it twice grew the wasm).
    #[inline(never)]
    fn predict_paths(&mut self, horizon_s: f64, dt_s: f64) -> usize {
        let horizon = if horizon_s.is_finite() { horizon_s.clamp(0.0, PREDICT_MAX_S) } else { 0.0 };
        let dt = if dt_s.is_finite() { dt_s.clamp(0.005, PREDICT_DT_MAX_S) } else { 0.02 };
        let points = ((horizon / dt + 1e-9) as usize + 1).min(PREDICT_MAX_POINTS);
        let steer = self.frozen_steer();
        for v in 0..self.vehicles {
            let mut drive = self.drive(v);
            drive.steer_rad = steer;
            drive.preset = None;
            let mut s = self.states[v];
            let base = v * PREDICT_MAX_POINTS * 2;
            let mut ok = self.status[v] != STOPPED;
            for k in 0..points {
                self.prediction[base + 2 * k] = s.x_m;
                self.prediction[base + 2 * k + 1] = s.y_m;
                if !ok || k + 1 == points {
                    continue;
                }
                // Substeps where the car's fastest modes make the point's step unstable for RK4
                // (slow, stiff tyres, stiff springs): the bound is a few flops.
                let sub = (dt / rk4_step_bound_s(&self.params, s.u_m_s)).ceil().clamp(1.0, PREDICT_SUBSTEPS_MAX) as usize;
                let h = dt / sub as f64;
                for _ in 0..sub {
                    if step_with(&self.params, &mut s, &drive, h).is_err() {
                        ok = false;
                        break;
                    }
                }
            }
        }
        points
    }

    fn drive(&self, v: usize) -> LiveDrive {
        LiveDrive { steer_rad: self.steer_rad, preset: self.preset, kl: self.kl[v], target_m_s: self.target_m_s }
    }

    fn copy_latest_into_samples(&mut self, v: usize, base: usize) {
        let (samples, latest) = (&mut self.samples, &self.latest);
        samples[base..base + N_CHANNELS].copy_from_slice(&latest[v * N_CHANNELS..(v + 1) * N_CHANNELS]);
    }

    fn stop(&mut self, v: usize, why: &str) {
        self.status[v] = STOPPED;
        self.messages[v] = why.to_string();
    }

    fn update_status(&mut self, v: usize, out: &Outputs) {
        if self.status[v] == SPUN || self.status[v] == STOPPED {
            return;
        }
        let past = wheel_past_peak(&self.params, &out.slip_rad).is_some();
        self.status[v] = if spun(out.sideslip_rad, self.states[v].speed_m_s()) {
            SPUN
        } else if past {
            PAST_PEAK
        } else {
            OK
        };
    }

    fn refresh_latest(&mut self) {
        // The full-throttle flags: set below for each car that runs and is at full throttle.
        self.status_codes[MAX_VEHICLES..].fill(0.0);
        for v in 0..self.vehicles {
            if self.status[v] == STOPPED {
                continue;
            }
            let drive = self.drive(v);
            let mut s = self.states[v];
            s.t_s = self.time_s;
            match outputs_at(&self.params, &s, &drive) {
                Ok(out) => {
                    let sample = channels::sample(&s, &out);
                    match channels::first_non_finite(&sample) {
                        None => {
                            self.latest[v * N_CHANNELS..(v + 1) * N_CHANNELS].copy_from_slice(&sample);
                            if out.drive_at_full_throttle(&self.params) {
                                self.status_codes[MAX_VEHICLES + v] = 1.0;
                            }
                        }
                        Some(name) => self.stop(v, &format!("{name} became non-finite at t = {} s", millis(s.t_s))),
                    }
                }
                Err(e) => self.stop(v, &crate::num::error_text(&e)),
            }
        }
        for v in 0..MAX_VEHICLES {
            self.status_codes[v] = self.status[v] as f64;
        }
    }
}

/// Rust-side reads of what the page reads from memory (for the adapter's tests).
impl Simulator {
    /// Whether vehicle `i`'s drive line gives all the torque it can (the speed tracker asks for
    /// more): in a hard turn the car then cannot hold the target speed, and the page says why. Not exported:
    /// the page reads the flags from `statusPtr()`'s block, with no call.
    pub fn at_full_throttle(&self, i: usize) -> bool {
        self.status_codes.get(MAX_VEHICLES + i).is_some_and(|&f| f == 1.0)
    }

}
