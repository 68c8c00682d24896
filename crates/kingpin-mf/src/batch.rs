//! The batch kernels: points in blocks through [`solver::evaluate_lanes`], compiled for the best
//! vector instruction set the CPU offers, chosen at run time: AVX2 with FMA ([`AVX2_LANES`]
//! points per block), AVX-512 (sixteen points, with the `avx512` cargo feature only), or,
//! without either, one point at a time.
//!
//! All paths run the same equations in the same order; they differ only in the elementary
//! functions (`kingpin_num::math` in lanes, libm one point at a time), by a few ulp (tested).
//! The only `unsafe` in the crate is the call of a kernel or a stage compiled for an
//! instruction set after the CPU has been asked whether it has it, and the cache prefetch of
//! [`prefetch`].
//!
//! ## Stages and build time
//! A vector kernel is its stages ([`solver::Stages`]): the solver's four stage functions, each
//! compiled once per instruction set as its own out-of-line function (`Avx2::run`): inlined
//! into one function the kernels took many times longer to build for a few percent of speed
//! (figures in BENCHMARKS.md).
//!
//! ## Lane counts
//! The kernels are bound by the latency of long dependency chains (atan of atan of sin ...), so
//! more independent lanes per operation help until the registers run out: eight lanes for AVX2
//! (two registers per value), sixteen for AVX-512 (BENCHMARKS.md). The sixteen-lane kernel is
//! behind the off-by-default `avx512` feature: it runs only on CPUs with AVX-512.
//!
//! ## Memory
//! Each point writes 240 bytes of outputs; written to memory rather than cache that costs a
//! noticeable share of a point's time, so the stores prefetch the next block's output lines
//! ([`prefetch`]; BENCHMARKS.md).

#![allow(unsafe_code)]

use crate::params::MfParams;
use crate::solver::{self, Inline, Inputs, Stages};
use crate::{MfOptions, MfVersion};
use kingpin_num::lanes::Lanes;

/// Points per block of the AVX2 kernel (two 256-bit registers per value).
pub(crate) const AVX2_LANES: usize = 8;
/// Points per block of the AVX-512 kernel (two 512-bit registers per value).
#[cfg(feature = "avx512")]
pub(crate) const AVX512_LANES: usize = 16;

/// An instruction set a kernel can be compiled for.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Isa {
    /// The compilation target's baseline (SSE2 on x86-64): one point at a time.
    Baseline,
    /// AVX2 with FMA (x86-64).
    Avx2,
    /// AVX-512 F, DQ and VL with AVX2 and FMA (x86-64).
    Avx512,
}

impl Isa {
    /// The best this CPU has.
    pub(crate) fn detect() -> Isa {
        [Isa::Avx512, Isa::Avx2]
            .into_iter()
            .find(|i| i.available())
            .unwrap_or(Isa::Baseline)
    }

    /// [`Isa::detect`], asked once per process.
    pub(crate) fn detect_cached() -> Isa {
        use std::sync::OnceLock;
        static BEST: OnceLock<Isa> = OnceLock::new();
        *BEST.get_or_init(Isa::detect)
    }

    /// Whether this CPU can run kernels compiled for `self`.
    pub(crate) fn available(self) -> bool {
        #[cfg(target_arch = "x86_64")]
        {
            use std::arch::is_x86_feature_detected as has;
            let avx2 = has!("avx2") && has!("fma");
            match self {
                Isa::Baseline => true,
                Isa::Avx2 => avx2,
                // compiled only with the `avx512` feature
                Isa::Avx512 => cfg!(feature = "avx512") && avx2 && has!("avx512f") && has!("avx512dq") && has!("avx512vl"),
            }
        }
        #[cfg(not(target_arch = "x86_64"))]
        {
            self == Isa::Baseline
        }
    }
}

/// `load(i, len, stride, cols)`: the inputs of points `i .. i + len` into `cols[f * stride + j]`,
/// `f` = Fz, kappa, alpha, gamma, phit, Vx, P (checked finite by the kernels).
pub(crate) type Load<'a> = &'a dyn Fn(usize, usize, usize, &mut [f64]);
/// `store(i, len, stride, cols)`: the 30 outputs of points `i .. i + len`, output `f` of point
/// `i + j` at `cols[f * stride + j]`.
pub(crate) type Store<'a> = &'a mut dyn FnMut(usize, usize, usize, &[f64]);

/// A non-finite input met by [`evaluate_with`]: the point's index and the input's (0 = Fz ..
/// 6 = P).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) struct NonFinite {
    pub(crate) point: usize,
    pub(crate) input: usize,
}

/// The first non-finite value of the first `k` points of a block loaded with stride `stride`.
/// Cold: the kernels call it only after a test over the whole block has failed.
#[cold]
#[inline(never)]
fn first_non_finite(cols: &[f64], k: usize, stride: usize) -> Option<(usize, usize)> {
    (0..k).find_map(|j| (0..7).find(|f| !cols[f * stride + j].is_finite()).map(|f| (j, f)))
}

/// Whether every value of `cols` is finite: one pass without branches (vectorised in the
/// kernels: about 30 instructions a block), so that checking the inputs costs next to nothing
/// (a separate pass before the kernel cost several percent: BENCHMARKS.md).
#[inline(always)]
fn all_finite(cols: &[f64]) -> bool {
    cols.iter().fold(0u64, |acc, v| acc | u64::from(!v.is_finite())) == 0
}

/// The block of points `i .. i + k`, loaded with stride `stride`, checked finite: the vector
/// test, then the cold search for the first bad input if it fails. Both kernels' paths (blocks,
/// and one point at a time) call it.
#[inline(always)]
fn check_block(cols: &[f64], i: usize, k: usize, stride: usize) -> Result<(), NonFinite> {
    if !all_finite(cols) {
        if let Some((j, f)) = first_non_finite(cols, k, stride) {
            return Err(NonFinite { point: i + j, input: f });
        }
    }
    Ok(())
}

/// What a kernel evaluates: points `0..n` of a tyre (parameters, version, options), read by
/// `load` and written by `store`.
pub(crate) struct Job<'a> {
    pub(crate) m: &'a MfParams,
    pub(crate) ver: MfVersion,
    pub(crate) o: &'a MfOptions,
    pub(crate) n: usize,
    pub(crate) load: Load<'a>,
    pub(crate) store: Store<'a>,
}

/// Evaluate the job's points in blocks of `N` through `load` and `store` (one call of each per
/// block), the solver's stages compiled as `st` says. A short last block is padded with its
/// last point. A block with a non-finite input stops the run before it is evaluated, with the
/// first such input.
#[inline(always)]
fn run<const N: usize, K: Stages>(job: Job, st: K) -> Result<(), NonFinite> {
    let Job { m, ver, o, n, load, store } = job;
    let mut i = 0;
    while i < n {
        let k = (n - i).min(N);
        let mut cols = [[0.0; N]; 7];
        load(i, k, N, cols.as_flattened_mut());
        for col in cols.iter_mut() {
            let last = col[k - 1];
            col[k..].fill(last);
        }
        check_block(cols.as_flattened(), i, k, N)?;
        let inputs = Inputs::from_array(cols.map(Lanes));
        solver::evaluate_lanes(m, ver, o, &inputs, st, |out| store(i, k, N, out.v.map(|l| l.0).as_flattened()));
        i += N;
    }
    Ok(())
}

/// A token whose [`Stages`] compile each stage as an out-of-line function for an instruction
/// set: `$name(())`, made only by [`evaluate_with`] after the CPU has said it has `$features`,
/// and `$kernel`, [`run`] with `$lanes` lanes compiled for them.
macro_rules! isa_stages {
    ($(#[$cfg:meta])* $name:ident, $kernel:ident, $lanes:expr, $features:literal, $what:literal) => {
        #[doc = concat!("The stages of the ", $what, " kernel: each an out-of-line function compiled for it.")]
        $(#[$cfg])*
        #[derive(Debug, Clone, Copy)]
        struct $name(());

        $(#[$cfg])*
        impl Stages for $name {
            #[inline(always)]
            fn run<T>(self, f: impl FnOnce() -> T) -> T {
                #[target_feature(enable = $features)]
                #[inline(never)]
                fn stage<T>(f: impl FnOnce() -> T) -> T {
                    f()
                }
                // SAFETY: a token exists only where the CPU has these features (made by
                // evaluate_with after Isa::available).
                unsafe { stage(f) }
            }
        }

        #[doc = concat!("[`run`] compiled for ", $what, ", its stages through `k`.")]
        $(#[$cfg])*
        #[target_feature(enable = $features)]
        fn $kernel(job: Job, k: $name) -> Result<(), NonFinite> {
            run::<$lanes, _>(job, k)
        }
    };
}

isa_stages!(
    #[cfg(target_arch = "x86_64")]
    Avx2,
    run_avx2,
    AVX2_LANES,
    "avx2,avx,fma,sse4.2",
    "AVX2 (with FMA)"
);
isa_stages!(
    #[cfg(all(target_arch = "x86_64", feature = "avx512"))]
    Avx512,
    run_avx512,
    AVX512_LANES,
    "avx512f,avx512dq,avx512vl,avx2,avx,fma,sse4.2",
    "AVX-512 (F, DQ, VL, with AVX2 and FMA)"
);

/// Ask the CPU to bring the memory of `data` into its caches, one request per 64-byte line: a
/// hint that changes no result. The batch stores call it on the next block's outputs, so that
/// those lines arrive while the kernel computes instead of when it writes.
#[inline]
pub(crate) fn prefetch<T>(data: &[T]) {
    #[cfg(target_arch = "x86_64")]
    {
        use std::arch::x86_64::{_mm_prefetch, _MM_HINT_T0};
        let p = data.as_ptr().cast::<i8>();
        for offset in (0..std::mem::size_of_val(data)).step_by(64) {
            // SAFETY: SSE is part of x86-64; a prefetch reads nothing the program sees and never
            // faults, and the address is inside `data`.
            unsafe { _mm_prefetch::<_MM_HINT_T0>(p.wrapping_add(offset)) };
        }
    }
    #[cfg(not(target_arch = "x86_64"))]
    let _ = data;
}

/// [`prefetch`] of `data[from .. from + len]`, or of the part of it inside `data`: the block of
/// outputs after the one a store has just written.
#[inline]
pub(crate) fn prefetch_next<T>(data: &[T], from: usize, len: usize) {
    if let Some(rest) = data.get(from..) {
        prefetch(&rest[..rest.len().min(len)]);
    }
}

/// [`run`] compiled for `isa`, which the caller has checked with [`Isa::available`] (the
/// baseline otherwise): the job's points evaluated and stored, up to the first block with a
/// non-finite input, which is returned.
pub(crate) fn evaluate_with(isa: Isa, job: Job) -> Result<(), NonFinite> {
    #[cfg(target_arch = "x86_64")]
    {
        #[cfg(feature = "avx512")]
        if isa == Isa::Avx512 && isa.available() {
            // SAFETY: the CPU has AVX-512 F/DQ/VL, AVX2 and FMA (and so AVX, SSE4.2), checked
            // just above.
            return unsafe { run_avx512(job, Avx512(())) };
        }
        if isa == Isa::Avx2 && isa.available() {
            // SAFETY: the CPU has AVX2 and FMA (and so AVX, SSE4.2), checked just above.
            return unsafe { run_avx2(job, Avx2(())) };
        }
    }
    let _ = isa;
    let Job { m, ver, o, n, load, store } = job;
    // Baseline: one point at a time (the same equations; an eight-lane kernel for SSE2 without
    // FMA has not been written or measured)
    for i in 0..n {
        let mut p = [0.0; 7];
        load(i, 1, 1, &mut p);
        check_block(&p, i, 1, 1)?;
        solver::evaluate_lanes(m, ver, o, &Inputs::from_array(p), Inline, |out| store(i, 1, 1, &out.v));
    }
    Ok(())
}
