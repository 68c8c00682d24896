//! The batch kernel: points in blocks of eight through [`solver::evaluate_lanes`], compiled for the
//! best vector instruction set the CPU offers (AVX-512 or AVX2 with FMA), chosen at run time;
//! without either, one point at a time through [`solver::evaluate`].
//!
//! Both paths run the same equations in the same order; they differ only in the elementary
//! functions (`kingpin_tire::math` in lanes, libm one point at a time), by a few ulp (tested).
//! The only `unsafe` in the crate is the call of the kernel compiled for AVX2 after the CPU has
//! been asked whether it has AVX2 and FMA.

#![allow(unsafe_code)]

use crate::params::MfParams;
use crate::solver::{self, Inputs};
use crate::{MfOptions, MfVersion};
use kingpin_tire::lanes::Lanes;

/// Lanes of the AVX2 kernel: one register each (eight lanes, two registers each, spilled more
/// and measured slower).
const N: usize = 8;

/// An instruction set a kernel can be compiled for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Isa {
    /// The compilation target's baseline (SSE2 on x86-64): one point at a time.
    Baseline,
    /// AVX2 with FMA (x86-64).
    Avx2,
}

impl Isa {
    /// The best this CPU has.
    pub(crate) fn detect() -> Isa {
        #[cfg(target_arch = "x86_64")]
        {
            if std::arch::is_x86_feature_detected!("avx2") && std::arch::is_x86_feature_detected!("fma") {
                return Isa::Avx2;
            }
        }
        Isa::Baseline
    }

    /// [`Isa::detect`], asked once per process.
    pub(crate) fn detect_cached() -> Isa {
        use std::sync::OnceLock;
        static BEST: OnceLock<Isa> = OnceLock::new();
        *BEST.get_or_init(Isa::detect)
    }

    /// Whether this CPU can run kernels compiled for `self`.
    pub(crate) fn available(self) -> bool {
        match self {
            Isa::Baseline => true,
            Isa::Avx2 => Isa::detect() == Isa::Avx2,
        }
    }
}

/// Point i's inputs (Fz, kappa, alpha, gamma, phit, Vx, P; assumed finite).
pub(crate) type Load<'a> = &'a dyn Fn(usize) -> [f64; 7];
/// `store(i, j, outputs)`: the 30 outputs of point i + j.
pub(crate) type Store<'a> = &'a mut dyn FnMut(usize, usize, &[f64; 30]);

/// Evaluate points `0..n` in blocks of eight: `load(i)` gives point i's inputs (Fz, kappa, alpha,
/// gamma, phit, Vx, P; assumed finite), `store(i, j, outputs)` receives the 30 outputs of point
/// i + j for j < the block's length. A short last block is padded with its last point.
#[inline(always)]
fn run(m: &MfParams, ver: MfVersion, o: &MfOptions, n: usize, load: Load, store: Store) {
    let mut i = 0;
    while i < n {
        let k = (n - i).min(N);
        let mut cols = [[0.0; N]; 7];
        for j in 0..N {
            let p = load(i + j.min(k - 1));
            for (col, v) in cols.iter_mut().zip(p) {
                col[j] = v;
            }
        }
        let out = solver::evaluate_lanes::<Lanes<N>>(m, ver, o, &Inputs::from_array(cols.map(Lanes)));
        for j in 0..k {
            let mut row = [0.0; 30];
            for (r, v) in row.iter_mut().zip(out.v.iter()) {
                *r = v.0[j];
            }
            store(i, j, &row);
        }
        i += N;
    }
}

#[cfg(target_arch = "x86_64")]
#[target_feature(enable = "avx2,avx,fma,sse4.2")]
fn run_avx2(m: &MfParams, ver: MfVersion, o: &MfOptions, n: usize, load: Load, store: Store) {
    run(m, ver, o, n, load, store)
}

/// [`run`] compiled for `isa`, which the caller has checked with [`Isa::available`] (the
/// baseline otherwise).
pub(crate) fn evaluate_with(isa: Isa, m: &MfParams, ver: MfVersion, o: &MfOptions, n: usize, load: Load, store: Store) {
    #[cfg(target_arch = "x86_64")]
    {
        // No AVX-512 kernel: one measured no faster than AVX2 here (274 against 277 ns per
        // point) and doubled the build time.
        if isa == Isa::Avx2 && isa.available() {
            // SAFETY: the CPU has AVX2 and FMA (and so AVX, SSE4.2), checked just above.
            return unsafe { run_avx2(m, ver, o, n, load, store) };
        }
    }
    let _ = isa;
    // Baseline: one point at a time (the same equations; an eight-lane kernel compiled for the
    // baseline would add minutes of build time for little gain over SSE2)
    for i in 0..n {
        store(i, 0, &solver::evaluate_lanes::<f64>(m, ver, o, &Inputs::from_array(load(i))).v);
    }
}
